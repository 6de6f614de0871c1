"""Meshes a model with hexgap from Python and plots the scaled Jacobian of
its cells by type (matplotlib), next to the two shares the mesh is judged by.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/mesh_and_histogram.py \
        [MODEL] [OUT.png]

MODEL defaults to ../shared/data/models/fandisk.off (or the built-in part when
it is absent); OUT.png to quality.png.
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import meshio
import numpy as np

import hexgap


def scaled_jacobian_of(report_path):
    """The per-cell scaled Jacobian and cell type hexgap writes into a .vtu."""
    m = meshio.read(report_path)
    sj = np.concatenate(m.cell_data["scaled_jacobian"])
    kind = np.concatenate([np.full(len(b.data), b.type) for b in m.cells])
    return sj, kind


def main():
    here = pathlib.Path(__file__).resolve().parent.parent
    default = here.parent / "shared" / "data" / "models" / "fandisk.off"
    model = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else default
    out = sys.argv[2] if len(sys.argv) > 2 else "quality.png"
    if model.exists():
        surface = hexgap.read(model)
        result = hexgap.mesh(surface.points, triangles=surface.cells["triangle"])
        name = model.name
    else:
        result, name = hexgap.mesh(), "the built-in part"
    r = result.report
    print(f"{name}: {r['counts']}; {100 * r['hex_volume_share']:.1f}% of the volume in hexes, "
          f"{100 * r['boundary_quad_area_share']:.1f}% of the boundary's area in quads")
    vtu = pathlib.Path(out).with_suffix(".vtu")
    hexgap.write(vtu, result)
    sj, kind = scaled_jacobian_of(vtu)
    fig, ax = plt.subplots(figsize=(7, 4))
    for t in ["hexahedron", "pyramid", "wedge", "tetra"]:
        values = sj[kind == t]
        if len(values):
            ax.hist(values, bins=40, range=(0, 1), histtype="step", label=f"{t} ({len(values)})")
    ax.set_xlabel("scaled Jacobian")
    ax.set_ylabel("cells")
    ax.set_title(f"{name}: {100 * r['hex_volume_share']:.1f}% hexes by volume")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out} and {vtu}")


if __name__ == "__main__":
    main()
