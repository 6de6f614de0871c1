#!/usr/bin/python3
"""Does the hex-dominant mesh solve better than tets? A CalculiX check.

    fem_check.py HEXGAP MODEL|builtin [--size S] [--out DIR] [--json FILE] [--fine-factor F]

One linear-elastic load case on MODEL (a closed surface), along the longest
axis of its bounding box. The end cap at the low end (the boundary faces
within 5% of it whose outward normal lies within 45 degrees of the axis) is
clamped; the end cap at the high end is pulled by a unit traction normal to
it (CalculiX *DSLOAD, P = -1). Solved by CalculiX (`ccx`) on:

  * hexgap's default output (hexes C3D8 and C3D8I, incompatible modes);
  * the same with --conforming (pyramids on every hex face of the void);
  * tets (C3D4) from `hexgap mesh --param none`, sized to about the same
    node count;
  * the reference: a tet mesh F times finer (F^3 times the cells; F = 1.5
    by default) with quadratic tets (C3D10, mid-edge nodes added here),
    about 25 times the nodes of the tets above.

The hex-dominant meshes' boundary lies within hexgap's certified Hausdorff
bound of the input, not on it: their volume against the reference's is shown
too, since a thinner or thicker part is softer or stiffer whatever its cells.
Measures, each against the reference: the strain energy (sum of ELSE), the
largest displacement magnitude at a node, and the volume-weighted mean von
Mises stress over the elements whose centroid lies in the middle tenth of
the axis (away from the clamp's and the load's singular edges). Prints a
Markdown table and writes JSON. Needs Debian's python3-numpy and calculix-ccx.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

# Abaqus face tables (0-based nodes): S1.. per element type.
FACES = {
    "C3D4": [(0, 1, 2), (0, 3, 1), (1, 3, 2), (2, 3, 0)],
    "C3D10": [(0, 1, 2), (0, 3, 1), (1, 3, 2), (2, 3, 0)],
    "C3D6": [(0, 1, 2), (3, 4, 5), (0, 1, 4, 3), (1, 2, 5, 4), (2, 0, 3, 5)],
    "C3D8": [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)],
}


def read_inp(path):
    """Nodes, elements {id: (type, [nodes])} and the S_BOUNDARY faces of a hexgap .inp."""
    nodes, elements, boundary = {}, {}, []
    mode, etype = None, None
    for line in open(path):
        line = line.strip()
        if not line:
            continue
        if line.startswith("*"):
            head = line.upper()
            mode = None
            if head.startswith("*NODE") and "PRINT" not in head:
                mode = "node"
            elif head.startswith("*ELEMENT"):
                mode, etype = "element", head.split("TYPE=")[1].split(",")[0].strip()
            elif head.startswith("*SURFACE") and "NAME=S_BOUNDARY" in head:
                mode = "surface"
            continue
        fields = [f.strip() for f in line.split(",")]
        if mode == "node":
            nodes[int(fields[0])] = [float(x) for x in fields[1:4]]
        elif mode == "element":
            elements[int(fields[0])] = (etype, [int(x) for x in fields[1:]])
        elif mode == "surface":
            boundary.append((int(fields[0]), int(fields[1][1:])))
    return nodes, elements, boundary


def quadratic_tets(nodes, elements):
    """C3D4 -> C3D10: a node at the middle of every edge; the boundary faces."""
    nodes = dict(nodes)
    middle = {}
    next_id = max(nodes) + 1
    out = {}
    face_count = {}
    for eid, (etype, v) in elements.items():
        assert etype == "C3D4", etype
        mids = []
        for a, b in [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)]:
            key = (min(v[a], v[b]), max(v[a], v[b]))
            if key not in middle:
                middle[key] = next_id
                nodes[next_id] = list(0.5 * (np.array(nodes[v[a]]) + np.array(nodes[v[b]])))
                next_id += 1
            mids.append(middle[key])
        out[eid] = ("C3D10", v + mids)
        for f, face in enumerate(FACES["C3D4"]):
            key = frozenset(v[k] for k in face)
            face_count.setdefault(key, []).append((eid, f + 1))
    boundary = [refs[0] for refs in face_count.values() if len(refs) == 1]
    return nodes, out, boundary


def write_mesh(path, nodes, elements, element_type_override=None):
    """An .inp of nodes and elements, one *ELEMENT block per type, set E_ALL."""
    with open(path, "w") as f:
        f.write("*NODE, NSET=N_ALL\n")
        for nid, x in nodes.items():
            f.write(f"{nid}, {x[0]:.12g}, {x[1]:.12g}, {x[2]:.12g}\n")
        by_type = {}
        for eid, (etype, v) in elements.items():
            by_type.setdefault(etype, []).append((eid, v))
        # Collapsed bricks (pyramids) keep C3D8 whatever the override.
        blocks = {}
        for etype, items in by_type.items():
            for eid, v in items:
                name = etype
                if element_type_override and len(set(v)) == len(v):
                    name = element_type_override.get(etype, etype)
                blocks.setdefault(name, []).append((eid, v))
        for k, (name, items) in enumerate(blocks.items()):
            f.write(f"*ELEMENT, TYPE={name}, ELSET=E_{k}\n")
            for eid, v in items:
                # C3D10 lines hold at most 16 entries: continue on a second line.
                entries = [str(eid)] + [str(n) for n in v]
                f.write(", ".join(entries[:16]) + (",\n" + ", ".join(entries[16:]) if len(entries) > 16 else "") + "\n")
        f.write("*ELSET, ELSET=E_ALL\n" + ", ".join(f"E_{k}" for k in range(len(blocks))) + "\n")


def end_cap(nodes, elements, boundary, axis, level, direction):
    """Boundary faces with every node beyond `level` along `direction` (+1 or -1
    on the axis) whose outward normal lies within 45 degrees of it."""
    faces = []
    for eid, face in boundary:
        etype, v = elements[eid]
        table = FACES["C3D8" if etype.startswith("C3D8") else etype]
        corners = [np.array(nodes[v[k]]) for k in table[face - 1]]
        if not all(direction * (c[axis] - level) >= 0 for c in corners):
            continue
        normal = (np.cross(corners[1] - corners[0], corners[2] - corners[0]) if len(corners) == 3 else
                  np.cross(corners[2] - corners[0], corners[3] - corners[1]))
        centre = np.mean([nodes[n] for n in set(v)], axis=0)
        if np.dot(normal, np.mean(corners, axis=0) - centre) < 0:
            normal = -normal
        if direction * normal[axis] >= np.cos(np.pi / 4) * np.linalg.norm(normal):
            faces.append((eid, face, [v[k] for k in table[face - 1]]))
    return faces


def load_case(nodes, elements, boundary, axis, lo, hi):
    """The clamped nodes and the pulled faces: the end caps within 5% of the
    low and the high end (end_cap). Only boundary nodes are clamped, so the
    clamp does not depend on where a mesh puts its inner nodes."""
    length = hi - lo
    low = end_cap(nodes, elements, boundary, axis, lo + 0.05 * length, -1)
    high = end_cap(nodes, elements, boundary, axis, hi - 0.05 * length, +1)
    fixed = sorted({n for _, _, face_nodes in low for n in face_nodes})
    return fixed, [(eid, face) for eid, face, _ in high]


def write_deck(path, mesh_file, fixed, loaded, solver):
    with open(path, "w") as f:
        f.write(f"*INCLUDE, INPUT={mesh_file}\n*NSET, NSET=FIX\n")
        for i in range(0, len(fixed), 16):
            f.write(", ".join(map(str, fixed[i:i + 16])) + "\n")
        f.write("*SURFACE, NAME=PULLED, TYPE=ELEMENT\n")
        for eid, face in loaded:
            f.write(f"{eid}, S{face}\n")
        f.write("*MATERIAL, NAME=STEEL\n*ELASTIC\n210000., 0.3\n"
                f"*SOLID SECTION, ELSET=E_ALL, MATERIAL=STEEL\n*STEP\n*STATIC, SOLVER={solver}\n"
                "*BOUNDARY\nFIX, 1, 3\n*DSLOAD\nPULLED, P, -1.\n"
                "*NODE PRINT, NSET=N_ALL\nU\n*EL PRINT, ELSET=E_ALL\nS\n*EL PRINT, ELSET=E_ALL\nELSE, EVOL\n"
                "*END STEP\n")


def read_dat(path):
    """Displacements per node, stresses per element (integration points), ELSE and EVOL per element."""
    u, stress, energy, volume = {}, {}, {}, {}
    section = None
    for line in open(path):
        low = line.lower()
        if "displacements" in low:
            section = "u"
            continue
        if "stresses" in low:
            section = "s"
            continue
        if "internal energy" in low:
            section = "e"
            continue
        if "volume" in low:
            section = "v"
            continue
        fields = line.split()
        if not fields:
            continue
        try:
            numbers = [float(x) for x in fields]
        except ValueError:
            section = None
            continue
        if section == "u" and len(numbers) == 4:
            u[int(numbers[0])] = numbers[1:]
        elif section == "s" and len(numbers) == 8:
            stress.setdefault(int(numbers[0]), []).append(numbers[2:])
        elif section == "e" and len(numbers) == 2:
            energy[int(numbers[0])] = numbers[1]
        elif section == "v" and len(numbers) == 2:
            volume[int(numbers[0])] = numbers[1]
    return u, stress, energy, volume


def von_mises(s):
    sxx, syy, szz, sxy, sxz, syz = s
    return np.sqrt(0.5 * ((sxx - syy) ** 2 + (syy - szz) ** 2 + (szz - sxx) ** 2) + 3 * (sxy ** 2 + sxz ** 2 + syz ** 2))


def solve(work, name, nodes, elements, boundary, axis, lo, hi, override=None, solver="SPOOLES"):
    mesh_file = name + "_mesh.inp"
    write_mesh(os.path.join(work, mesh_file), nodes, elements, override)
    fixed, loaded = load_case(nodes, elements, boundary, axis, lo, hi)
    if not fixed or not loaded:
        raise SystemExit(f"fem_check: {name}: no clamped nodes or no loaded faces")
    write_deck(os.path.join(work, name + ".inp"), mesh_file, fixed, loaded, solver)
    t0 = time.monotonic()
    run = subprocess.run(["ccx", "-i", name], cwd=work, capture_output=True, text=True)
    seconds = time.monotonic() - t0
    if run.returncode != 0 or "*ERROR" in run.stdout:
        # A mesh CalculiX refuses is a result too (e.g. tets too flat for its
        # floating-point Jacobian): the row says so.
        errors = [line.strip() for line in run.stdout.splitlines() if "*ERROR" in line]
        bad = sum("nonpositive jacobian" in line for line in errors)
        return {"failed": f"CalculiX refused it: {bad} elements with a nonpositive Jacobian" if bad else
                          f"CalculiX failed: {errors[0] if errors else run.returncode}",
                "nodes": len({n for _, v in elements.values() for n in v}), "cells": len(elements),
                "ccx_seconds": seconds}
    u, stress, energy, volume = read_dat(os.path.join(work, name + ".dat"))
    middle = lo + 0.45 * (hi - lo), lo + 0.55 * (hi - lo)
    weighted, total = 0.0, 0.0
    for eid, (etype, v) in elements.items():
        c = np.mean([nodes[n][axis] for n in set(v)])
        if middle[0] <= c <= middle[1] and eid in stress:
            w = volume.get(eid, 0.0)
            weighted += w * np.mean([von_mises(s) for s in stress[eid]])
            total += w
    return {
        "nodes": len({n for _, v in elements.values() for n in v}),
        "cells": len(elements),
        "clamped_nodes": len(fixed),
        "loaded_faces": len(loaded),
        "energy": sum(energy.values()),
        "volume": sum(volume.values()),
        "max_displacement": max(np.linalg.norm(d) for d in u.values()),
        "mid_von_mises": weighted / total if total > 0 else float("nan"),
        "ccx_seconds": seconds,
    }


def hexgap_mesh(hexgap, model, out, *args):
    source = [] if model == "builtin" else [model]
    subprocess.run([hexgap, "mesh", "-q", *source, "-o", out, *args], check=True)
    return read_inp(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("hexgap")
    ap.add_argument("model")
    ap.add_argument("--out", help="keep the work files here")
    ap.add_argument("--json", help="write the figures here")
    ap.add_argument("--fine-factor", type=float, default=1.5)
    ap.add_argument("--size", help="hexgap mesh --size (default: hexgap's)")
    a = ap.parse_args()
    work = a.out or tempfile.mkdtemp(prefix="fem_check_")
    os.makedirs(work, exist_ok=True)
    report = os.path.join(work, "hexdominant.json")
    extra = ["--size", a.size] if a.size else []
    hd = hexgap_mesh(a.hexgap, a.model, os.path.join(work, "hexdominant_out.inp"), "--report", report, *extra)
    tet_size = json.load(open(report))["options"]["tet_size_used"]
    hdc = hexgap_mesh(a.hexgap, a.model, os.path.join(work, "conforming_out.inp"), "--conforming", *extra)
    coords = np.array(list(hd[0].values()))
    axis = int(np.argmax(coords.max(0) - coords.min(0)))
    lo, hi = coords[:, axis].min(), coords[:, axis].max()
    # Tets at about the hex-dominant node count: three sizes, each corrected
    # by the cube root of the count's ratio; the nearest is kept.
    target = len(hd[0])
    size, tets, tets_size = tet_size, None, None
    for _ in range(3):
        trial = hexgap_mesh(a.hexgap, a.model, os.path.join(work, "tets_out.inp"), "--param", "none", "--tet-size",
                            repr(size), *extra)
        if tets is None or abs(len(trial[0]) - target) < abs(len(tets[0]) - target):
            tets, tets_size = trial, size
        size *= (len(trial[0]) / target) ** (1 / 3)
    size = tets_size
    fine = hexgap_mesh(a.hexgap, a.model, os.path.join(work, "fine_out.inp"), "--param", "none", "--tet-size",
                       repr(size / a.fine_factor), *extra)
    # The reference's system is large: CalculiX's own iterative solver keeps
    # its memory small (SPOOLES, the default, passed 16 GB at F = 2).
    reference = solve(work, "reference", *quadratic_tets(fine[0], fine[1]), axis, lo, hi,
                      solver="ITERATIVE CHOLESKY")
    rows = {
        "hex-dominant C3D8": solve(work, "hd", *hd, axis, lo, hi),
        "hex-dominant C3D8I": solve(work, "hdi", *hd, axis, lo, hi, {"C3D8": "C3D8I"}),
        "conforming C3D8I": solve(work, "hdci", *hdc, axis, lo, hi, {"C3D8": "C3D8I"}),
        "tets C3D4": solve(work, "tets", *tets, axis, lo, hi),
    }
    if "failed" in reference:
        raise SystemExit(f"fem_check: the reference failed: {reference['failed']}")
    for r in rows.values():
        if "failed" in r:
            continue
        for key in ["energy", "max_displacement", "mid_von_mises"]:
            r[key + "_error"] = abs(r[key] - reference[key]) / abs(reference[key])
        r["volume_difference"] = (r["volume"] - reference["volume"]) / reference["volume"]
    name = os.path.basename(a.model)
    print(f"| {name} | nodes | cells | energy error | max displacement error | mid von Mises error | "
          "volume against the reference | ccx s |")
    print("|---|---|---|---|---|---|---|---|")
    for label, r in rows.items():
        if "failed" in r:
            print(f"| {label} | {r['nodes']:,} | {r['cells']:,} | {r['failed']} | | | | {r['ccx_seconds']:.1f} |")
            continue
        print(f"| {label} | {r['nodes']:,} | {r['cells']:,} | {100 * r['energy_error']:.2f}% | "
              f"{100 * r['max_displacement_error']:.2f}% | {100 * r['mid_von_mises_error']:.2f}% | "
              f"{100 * r['volume_difference']:+.2f}% | {r['ccx_seconds']:.1f} |")
    print(f"| reference C3D10 | {reference['nodes']:,} | {reference['cells']:,} | — | — | — | — | "
          f"{reference['ccx_seconds']:.1f} |")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"model": name, "axis": axis, "reference": reference, "meshes": rows}, f, indent=1)


if __name__ == "__main__":
    sys.exit(main())
