#!/usr/bin/python3
"""Renders a hex-dominant mesh as a PNG: the cells on one side of a cut
plane, their visible faces coloured by cell type (hexes blue, pyramids and
prisms yellow, tets red), so that both the boundary and the inside show.

    scripts/render_picture.py MESH OUT.png [--cut-axis 0|1|2] [--cut 0.5] [--title TEXT]

Reads any format meshio reads (Debian python3-meshio; matplotlib from
python3-matplotlib). A figure for the docs, not a check: nothing is decided here.
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

# Faces of each cell type, outward, in meshio's (VTK's) vertex order.
FACES = {
    "tetra": [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)],
    "pyramid": [(0, 3, 2, 1), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4)],
    "wedge": [(0, 1, 2), (3, 5, 4), (0, 3, 4, 1), (1, 4, 5, 2), (2, 5, 3, 0)],
    "hexahedron": [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)],
}
COLOUR = {"tetra": "#d9534f", "pyramid": "#f0ad4e", "wedge": "#f0ad4e", "hexahedron": "#4a7fc1"}


def visible_faces(mesh, axis, cut):
    """Faces used once by the cells whose centroid lies below the cut."""
    lo, hi = mesh.points[:, axis].min(), mesh.points[:, axis].max()
    level = lo + cut * (hi - lo)
    count, first = {}, {}
    for block in mesh.cells:
        if block.type not in FACES:
            continue
        cells = block.data
        keep = mesh.points[cells].mean(axis=1)[:, axis] <= level
        for cell in cells[keep]:
            for face in FACES[block.type]:
                ids = tuple(int(cell[k]) for k in face)
                key = tuple(sorted(ids))
                count[key] = count.get(key, 0) + 1
                first.setdefault(key, (ids, block.type))
    return [first[k] for k, n in count.items() if n == 1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("mesh")
    ap.add_argument("out")
    ap.add_argument("--cut-axis", type=int, default=0)
    ap.add_argument("--cut", type=float, default=0.55)
    ap.add_argument("--title", default="")
    ap.add_argument("--elev", type=float, default=22)
    ap.add_argument("--azim", type=float, default=-58)
    a = ap.parse_args()
    mesh = meshio.read(a.mesh)
    faces = visible_faces(mesh, a.cut_axis, a.cut)
    if not faces:
        sys.exit(f"{a.mesh}: no cells to draw")
    polys = [mesh.points[list(ids)] for ids, _ in faces]
    colours = [COLOUR[t] for _, t in faces]
    fig = plt.figure(figsize=(8, 6), dpi=110)
    ax = fig.add_subplot(projection="3d")
    ax.add_collection3d(Poly3DCollection(polys, facecolors=colours, edgecolors="#202020", linewidths=0.15))
    p = mesh.points
    centre, half = (p.max(0) + p.min(0)) / 2, (p.max(0) - p.min(0)).max() / 2
    for k, set_lim in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
        set_lim(centre[k] - half, centre[k] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=a.elev, azim=a.azim)
    ax.set_axis_off()
    if a.title:
        ax.set_title(a.title, fontsize=10)
    handles = [plt.Rectangle((0, 0), 1, 1, color=COLOUR[t]) for t in ("hexahedron", "pyramid", "tetra")]
    ax.legend(handles, ["hexahedra", "pyramids / prisms", "tetrahedra"], loc="lower left", fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(a.out)


if __name__ == "__main__":
    main()
