#!/usr/bin/python3
# Draws docs/img/scale.png from docs/results/scale.json (scripts/bench_scale.sh:
# hex edge equal to the tet size, medians) and docs/results/scale_large.json
# (scripts/bench_large.sh: the default hex edge, one run per size), and prints
# each stage's growth: the log-log slope of its time against the input's tets
# between the first and the last size (1 is linear).
#   scripts/plot_scale.py ROOT
import json, math, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

root = sys.argv[1]
curve = json.load(open(f"{root}/docs/results/scale.json"))
large_path = f"{root}/docs/results/scale_large.json"
large = json.load(open(large_path))["rows"] if os.path.exists(large_path) else []
large.sort(key=lambda r: r["tets"])


def slope(xs, ys):
    pts = [(x, y) for x, y in zip(xs, ys) if y > 0]
    if len(pts) < 2 or pts[-1][0] == pts[0][0]:
        return None
    return math.log(pts[-1][1] / pts[0][1]) / math.log(pts[-1][0] / pts[0][0])


def print_growth(label, tets, walls, peaks, stages, min_seconds):
    """Slopes of the wall time, the peak and each stage lasting min_seconds at the largest size."""
    fmt = lambda v: "-" if v is None else "%.2f" % v
    print(f"{label}:")
    print("  end to end: slope %s; memory %s" % (fmt(slope(tets, walls)), fmt(slope(tets, peaks))))
    for name, seconds in stages[-1].items():
        s = slope(tets, [st.get(name, 0) for st in stages])
        if s is not None and seconds >= min_seconds:
            print("  %-60s slope %.2f" % (name[:60], s))


fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
rows = curve["rows"]
t = [r["tets"] for r in rows]
ax[0].loglog(t, [r["wall_median_s"] for r in rows], "o-", color="C0", label="end to end, hex edge = tet size")
top = sorted(rows[-1]["stages_median_s"].items(), key=lambda kv: -kv[1])[:3]
for i, (name, _) in enumerate(top):
    ax[0].loglog(t, [max(r["stages_median_s"].get(name, 0), 1e-3) for r in rows], ".--", color=f"C{i + 2}",
                 label=name[:40])
ax[1].loglog(t, [r["peak_mib_median"] for r in rows], "o-", color="C0", label="hex edge = tet size (median of %d)" % rows[0]["runs"])
print_growth("hex edge = tet size (%s, %s)" % (curve["commit"], curve["date"]), t,
             [r["wall_median_s"] for r in rows], [r["peak_mib_median"] for r in rows],
             [r["stages_median_s"] for r in rows], 1)
if large:
    tl = [r["tets"] for r in large]
    ax[0].loglog(tl, [r["wall_s"] for r in large], "s-", color="C1", label="end to end, default hex edge (one run)")
    ax[1].loglog(tl, [r["peak_mib"] for r in large], "s-", color="C1", label="default hex edge (one run)")
    for r in large:
        ax[0].annotate(f"{r['tets'] / 1e6:.1f}M: {r['wall_s'] / 60:.0f} min", (r["tets"], r["wall_s"]), fontsize=7,
                       textcoords="offset points", xytext=(-60, 6))
        ax[1].annotate(f"{r['peak_mib'] / 1024:.1f} GiB", (r["tets"], r["peak_mib"]), fontsize=7,
                       textcoords="offset points", xytext=(-40, 6))
    print_growth("default hex edge", tl, [r["wall_s"] for r in large], [r["peak_mib"] for r in large],
                 [r["stages_s"] for r in large], 10)
ax[0].set_xlabel("input tets")
ax[0].set_ylabel("seconds")
ax[0].legend(fontsize=7)
ax[1].set_xlabel("input tets")
ax[1].set_ylabel("peak MiB")
ax[1].legend(fontsize=7)
sub = f"hex edge = tet size: {curve['commit']}, {curve['date']}"
if large:
    sub += "; default hex edge: " + ", ".join(sorted({f"{r['commit']} {r['date']}" for r in large}))
fig.suptitle("the built-in part, every default (" + sub + ")", fontsize=8)
fig.tight_layout()
fig.savefig(f"{root}/docs/img/scale.png", dpi=110)
