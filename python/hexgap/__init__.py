"""hexgap: robustness-first hex-dominant meshing, from Python.

    import hexgap
    r = hexgap.mesh()                                   # the built-in part
    r = hexgap.mesh(points, triangles=faces, size="2%")  # a closed surface
    r = hexgap.mesh(points, tets=tets)                   # a tet mesh
    r.points, r.cells["hexahedron"], r.report["hex_volume_share"]
    hexgap.validate(r)["valid"]
    hexgap.write("out.vtu", r); r.to_meshio()

Options are `hexgap mesh`'s, with underscores (size, tet_size, param, ff,
fill, hausdorff, conforming, void_optimise, ...). Cells are numpy arrays in
meshio's names and node orders. Bad input raises hexgap.Error with the
command line's message.
"""
from ._hexgap import Error
from . import _hexgap

__all__ = ["Error", "Result", "mesh", "validate", "read", "write", "frame_field", "parameterize", "hex_dominant"]


class Result:
    """A mesh: points (n, 3), cells (meshio name -> (m, k) array) and, for a
    mesh made here, the report `hexgap mesh --report` writes (a dict)."""

    def __init__(self, points, cells, report=None):
        self.points = points
        self.cells = cells
        self.report = report

    def to_meshio(self):
        import meshio
        return meshio.Mesh(self.points, [(name, data) for name, data in self.cells.items()])

    def __repr__(self):
        counts = ", ".join(f"{len(v)} {k}" for k, v in self.cells.items())
        return f"hexgap.Result({len(self.points)} points; {counts})"


def _result(d):
    return Result(d["points"], d["cells"], d.get("report"))


def _points_and_cells(m):
    """points and cells of a Result, a meshio.Mesh or a dict with both."""
    if isinstance(m, dict):
        return m["points"], m["cells"]
    if hasattr(m, "cells_dict"):  # meshio.Mesh
        return m.points, m.cells_dict
    return m.points, m.cells


def mesh(points=None, triangles=None, tets=None, **options):
    """Meshes a closed surface (points, triangles), a tet mesh (points, tets)
    or, with neither, the built-in part, with `hexgap mesh`'s defaults and
    options. Returns a Result with the report."""
    return _result(_hexgap.mesh(points, triangles, tets, options))


def hex_dominant(points, tets, param, facet_valid=None, **options):
    """§3-§6 on a tet mesh with a given parameterization: `param` holds the
    (u, v, w) of every tet corner, shape (tets, 4, 3); facet_valid (tets, 4),
    optional, marks facets whose values may be used."""
    return _result(_hexgap.hex_dominant(points, tets, param, facet_valid, options))


def frame_field(points, tets, solve="lbfgs", feature_angle=60.0, free_spread=10.0):
    """§2 alone: vertex_frames (n, 3, 3), tet_frames (m, 3, 3) (rows are the
    axes), singular_edges (k, 2) and the field's measures, as a dict."""
    return _hexgap.frame_field(points, tets, solve, float(feature_angle), float(free_spread))


def parameterize(points, tets, method="ff", size=""):
    """A parameterization of a tet mesh (ff, global, pgp, pgp-nocurl, axis):
    a dict with corners (tets, 4, 3), facet_valid (tets, 4) and the hex size
    (`size` as `hexgap mesh --size`: a length or a percentage)."""
    return _hexgap.parameterize(points, tets, method, str(size))


def read(path):
    """A mesh file (the formats `hexgap` reads) as a Result without report."""
    return _result(_hexgap.read(str(path)))


def write(path, result, encoding="auto", zlib=False, vtu_header="uint64"):
    """Writes a Result (or meshio.Mesh, or dict) atomically; the format from
    the extension (.mesh .msh .vtu .vtk .inp). encoding: "auto" (ASCII below
    100,000 cells), "ascii", "binary" (.vtu, .msh) or "appended" (.vtu);
    zlib compresses a .vtu's arrays; vtu_header "uint64" or "uint32"."""
    points, cells = _points_and_cells(result)
    _hexgap.write(str(path), points, dict(cells), str(encoding), bool(zlib), str(vtu_header))


def validate(mesh_or_path, surface=None, allow_hybrid=False, hausdorff=None, strict=False):
    """`hexgap validate`'s checks and report, as a dict (report["valid"]): of
    a file, a Result, a meshio.Mesh or a dict of points and cells."""
    h = -1.0 if hausdorff is None else float(hausdorff)
    s = "" if surface is None else str(surface)
    if isinstance(mesh_or_path, (str, bytes)) or hasattr(mesh_or_path, "__fspath__"):
        return _hexgap.validate(str(mesh_or_path), None, None, s, h, bool(allow_hybrid), bool(strict))
    points, cells = _points_and_cells(mesh_or_path)
    return _hexgap.validate(None, points, dict(cells), s, h, bool(allow_hybrid), bool(strict))
