#!/usr/bin/python3
"""Writes the hand-built broken (and valid) meshes of tests/data/broken/, one
folder per defect, each with mesh.mesh and expect.txt (exit code, failing
check id). Run again to regenerate; the files are committed."""
import os

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "broken")
CUBE = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]


def write(name, points, cells, expect, extra_args="", surface=None):
    d = os.path.join(HERE, name)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "mesh.mesh"), "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(points))
        for p in points:
            f.write("%r %r %r 0\n" % tuple(float(x) for x in p))
        for kw, n in (("Tetrahedra", 4), ("Pyramids", 5), ("Prisms", 6), ("Hexahedra", 8)):
            block = [c for c in cells if c[0] == kw]
            if block:
                f.write("%s\n%d\n" % (kw, len(block)))
                for c in block:
                    f.write(" ".join(str(i + 1) for i in c[1]) + " 0\n")
        f.write("End\n")
    if surface:
        pts, tris = surface
        with open(os.path.join(d, "surface.off"), "w") as f:
            f.write("OFF\n%d %d 0\n" % (len(pts), len(tris)))
            for p in pts:
                f.write("%r %r %r\n" % tuple(float(x) for x in p))
            for t in tris:
                f.write("3 %d %d %d\n" % tuple(t))
    with open(os.path.join(d, "expect.txt"), "w") as f:
        f.write(expect + "\n")
        f.write(extra_args + "\n")


def hex_cell(v):
    return ("Hexahedra", v)


def grid(n):
    pts = [(i / n, j / n, k / n) for k in range(n + 1) for j in range(n + 1) for i in range(n + 1)]
    idx = lambda i, j, k: i + (n + 1) * (j + (n + 1) * k)
    cells = []
    for k in range(n):
        for j in range(n):
            for i in range(n):
                cells.append(hex_cell([idx(i, j, k), idx(i + 1, j, k), idx(i + 1, j + 1, k), idx(i, j + 1, k),
                                       idx(i, j, k + 1), idx(i + 1, j, k + 1), idx(i + 1, j + 1, k + 1), idx(i, j + 1, k + 1)]))
    return pts, cells


# A hex whose 8 corner tets are positive but whose trilinear Jacobian is
# negative inside (found by a random search, coordinates in 1/8).
twisted = [(-0.5, -0.375, 0.0), (0.5, -0.625, -0.125), (1.875, 0.625, 0.25), (0.0, 2.25, -0.875),
           (0.5, -0.625, 0.75), (1.0, 1.375, 0.625), (0.125, 1.625, 0.625), (-0.125, 1.0, 1.0)]
write("inverted_hex_positive_corners", twisted, [hex_cell(list(range(8)))], "3 cells.hex_jacobian")

# A hex with a tet on top covering only three of the top quad's corners.
pts = CUBE + [(0.3, 0.3, 2)]
write("hex_face_single_triangle", pts, [hex_cell(list(range(8))), ("Tetrahedra", [4, 5, 6, 8])], "3 boundary.self_intersection")

# Two hexes side by side whose shared face has duplicated vertices: a crack.
pts = CUBE + [(1, 0, 0), (2, 0, 0), (2, 1, 0), (1, 1, 0), (1, 0, 1), (2, 0, 1), (2, 1, 1), (1, 1, 1)]
write("crack_duplicated_vertices", pts, [hex_cell(list(range(8))), hex_cell(list(range(8, 16)))], "3 vertices.duplicated")

# Three tets on one face.
pts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0.2, 0.2, 1), (0.2, 0.2, -1), (0.3, 0.1, 0.5)]
write("nonmanifold_face", pts, [("Tetrahedra", [0, 1, 2, 3]), ("Tetrahedra", [0, 2, 1, 4]), ("Tetrahedra", [0, 1, 2, 5])],
      "3 faces.matching")

# Two tets passing through each other.
pts = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0.1, 0.1, 0.1), (1.1, 0.1, 0.1), (0.1, 1.1, 0.1), (0.1, 0.1, 1.1)]
write("boundary_self_intersection", pts, [("Tetrahedra", [0, 1, 2, 3]), ("Tetrahedra", [4, 5, 6, 7])],
      "3 boundary.self_intersection")

# A 2x2x2 hex grid of the unit cube with one corner hex missing, against the cube.
gp, gc = grid(2)
cube_surface = (CUBE, [(0, 3, 2), (0, 2, 1), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4), (1, 2, 6), (1, 6, 5),
                       (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)])
write("one_cell_short", gp, gc[1:], "3 volume.reference", "--surface surface.off", cube_surface)

# A hex with a vertex of a neighbour lying on its face (hanging vertex).
pts = CUBE + [(0.5, 0.5, 1), (0.5, 0.5, 2)]
write("hanging_vertex", pts, [hex_cell(list(range(8))), ("Tetrahedra", [4, 5, 8, 9])], "3 faces.hanging")

# Valid references.
write("valid_hex_grid", gp, gc, "0 -", "--surface surface.off --hausdorff 0", cube_surface)
hp = CUBE + [(x, y, z + 1) for (x, y, z) in CUBE[4:]]
# Hex under a slab of 6 tets whose bottom face splits the hex's top quad along 4-6.
top = [4, 5, 6, 7, 8, 9, 10, 11]  # slab corners: bottom = hex top, top = new points
split = [(0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)]
tets = [("Tetrahedra", [top[a], top[b], top[c], top[d]]) for a, b, c, d in split]
write("hybrid_interface", hp, [hex_cell(list(range(8)))] + tets, "3 faces.hybrid")
write("hybrid_interface_allowed", hp, [hex_cell(list(range(8)))] + tets, "0 -", "--allow-hybrid")
