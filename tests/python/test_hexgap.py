"""The Python module against independent references: meshio reads back what
hexgap writes (and hexgap what meshio writes), numpy arrays survive a round
trip unchanged, the cells fill the boundary's volume, the broken corpus and
bad arrays raise hexgap.Error (never a crash), and the stages compose."""
import os
import pathlib
import subprocess
import sys

import meshio
import numpy as np
import pytest

import hexgap

DATA = pathlib.Path(__file__).resolve().parent.parent / "data"


@pytest.fixture(scope="module")
def part():
    return hexgap.mesh(conforming=True)


def test_builtin_part_is_valid_and_keeps_its_volume(part):
    r = part.report
    assert r["hex_volume_share"] > 0.9
    assert r["boundary_quad_area_share"] > 0.5
    # The cells fill the output's boundary: the quad-dominant one, certified
    # within the Hausdorff bound of the input's (so its volume differs from
    # the input's by at most about its area times that bound), or the input's.
    q = r["quad_dominant_boundary"]
    boundary_volume = q["volume"] if q["used"] else r["input_volume"]
    assert abs(r["output_volume"] - boundary_volume) <= 1e-9 * boundary_volume
    assert abs(boundary_volume - r["input_volume"]) <= 1e-4 * r["input_volume"]
    v = hexgap.validate(part, allow_hybrid=True)
    assert v["valid"], [c for c in v["checks"] if c["verdict"] != "pass"]
    assert set(part.cells) <= {"tetra", "pyramid", "wedge", "hexahedron"}
    assert len(part.cells["hexahedron"]) == r["counts"]["hex"]


def test_meshio_reads_what_hexgap_writes_and_back(part, tmp_path):
    path = tmp_path / "part.vtu"
    hexgap.write(path, part)
    m = meshio.read(path)
    assert np.array_equal(m.points, part.points)
    for name, cells in part.cells.items():
        assert np.array_equal(m.cells_dict[name], cells), name
    # meshio's own writer (binary, compressed by default) read by hexgap.
    other = tmp_path / "meshio.vtu"
    meshio.write(other, part.to_meshio())
    back = hexgap.read(other)
    assert np.array_equal(back.points, part.points)
    for name, cells in part.cells.items():
        assert np.array_equal(back.cells[name], cells), name


def test_numpy_in_equals_numpy_out(part, tmp_path):
    for ext in (".mesh", ".vtk", ".msh"):
        path = tmp_path / ("again" + ext)
        hexgap.write(path, part)
        back = hexgap.read(path)
        assert np.array_equal(back.points, part.points), ext
        for name, cells in part.cells.items():
            assert np.array_equal(back.cells[name], cells), (ext, name)


def test_the_stages_compose_on_a_tet_mesh():
    tets = hexgap.mesh(param="none", size="8%")
    points, t = tets.points, tets.cells["tetra"]
    field = hexgap.frame_field(points, t)
    frames = field["tet_frames"]
    assert frames.shape == (len(t), 3, 3)
    assert np.allclose(np.einsum("nij,nkj->nik", frames, frames), np.eye(3), atol=1e-9)
    param = hexgap.parameterize(points, t, method="global", size="8%")
    assert param["corners"].shape == (len(t), 4, 3)
    r = hexgap.hex_dominant(points, t, param["corners"], param["facet_valid"], size="8%")
    assert r.report["counts"]["hex"] > 0
    assert hexgap.validate(r, allow_hybrid=True)["valid"]
    # A tet mesh given as numpy, meshed again: the same kind of result.
    again = hexgap.mesh(points, tets=t, size="8%")
    assert again.report["hex_volume_share"] > 0.5


def test_bad_arguments_raise_the_command_lines_message():
    with pytest.raises(hexgap.Error, match="--ff 'cubic': expected lbfgs, sweeps or linear"):
        hexgap.mesh(ff="cubic")
    with pytest.raises(hexgap.Error, match="unknown option 'colour'"):
        hexgap.mesh(colour="red")
    with pytest.raises(hexgap.Error, match="vertex index 5 out of range"):
        hexgap.mesh(np.zeros((3, 3)), triangles=np.array([[0, 1, 5]]))
    with pytest.raises(hexgap.Error, match="shape"):
        hexgap.mesh(np.zeros((3, 2)), triangles=np.array([[0, 1, 2]]))
    with pytest.raises(hexgap.Error, match="degenerate"):
        hexgap.mesh(np.zeros((4, 3)), triangles=np.array([[0, 1, 2], [0, 2, 3]]))
    with pytest.raises(hexgap.Error, match="cannot open"):
        hexgap.read("/nonexistent/part.mesh")


def test_the_broken_corpus_is_judged_not_crashed():
    for folder in sorted((DATA / "broken").iterdir()):
        lines = (folder / "expect.txt").read_text().splitlines()
        code, check = lines[0].split()
        args = lines[1].split() if len(lines) > 1 else []
        options = {"allow_hybrid": "--allow-hybrid" in args, "strict": "--strict" in args}
        if "--surface" in args:
            options["surface"] = folder / args[args.index("--surface") + 1]
        if "--hausdorff" in args:
            options["hausdorff"] = float(args[args.index("--hausdorff") + 1])
        report = hexgap.validate(folder / "mesh.mesh", **options)
        assert report["valid"] == (code == "0"), folder.name
        failed = [c["id"] for c in report["checks"] + report["quality_checks"] if c["verdict"] != "pass"]
        assert check == "-" or check in failed, folder.name


def test_a_crash_would_be_seen():
    # The broken files once more in a child interpreter: a crash there is a
    # signal, not an exception, and fails this test.
    code = ("import hexgap, pathlib, sys\n"
            "for f in sorted(pathlib.Path(sys.argv[1]).glob('*/mesh.mesh')):\n"
            "    try: hexgap.read(f)\n"
            "    except hexgap.Error: pass\n")
    done = subprocess.run([sys.executable, "-c", code, str(DATA / "broken")], env=dict(os.environ))
    assert done.returncode == 0


def test_the_interpreter_runs_while_hexgap_meshes():
    # The GIL is released during the stages: another thread keeps counting.
    import threading
    import time
    done = threading.Event()
    counts = [0]

    def count():
        while not done.is_set():
            counts[0] += 1
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    start = time.time()
    hexgap.mesh(size="6%")
    elapsed = time.time() - start
    done.set()
    t.join()
    assert counts[0] > 0.3 * elapsed / 0.001 * 0.5  # at least a sizeable share of the ticks a free thread gets


def test_the_example_runs(tmp_path):
    example = pathlib.Path(__file__).resolve().parents[2] / "examples" / "mesh_and_histogram.py"
    out = tmp_path / "q.png"
    done = subprocess.run([sys.executable, str(example), str(tmp_path / "absent.off"), str(out)],
                          env=dict(os.environ), capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert out.stat().st_size > 10000


def test_large_vtu_is_binary_and_meshio_reads_it(tmp_path):
    # From 100,000 cells on, .vtu is written in base64 binary.
    tets = hexgap.mesh(param="none", tet_size="1.3%")
    assert len(tets.cells["tetra"]) >= 100000, len(tets.cells["tetra"])
    path = tmp_path / "large.vtu"
    hexgap.write(path, tets)
    head = path.read_bytes()[:4000].decode("ascii", "replace")
    assert 'format="binary"' in head and 'format="ascii"' not in head
    m = meshio.read(path)
    assert np.array_equal(m.points, tets.points)
    assert np.array_equal(m.cells_dict["tetra"], tets.cells["tetra"])
    assert np.array_equal(hexgap.read(path).cells["tetra"], tets.cells["tetra"])


@pytest.mark.parametrize("name,encoding,zlib,header", [("a.vtu", "binary", True, "uint64"),
                                                        ("b.vtu", "appended", False, "uint64"),
                                                        ("c.vtu", "appended", True, "uint64"),
                                                        ("e.vtu", "binary", True, "uint32"),
                                                        ("d.msh", "binary", False, "uint64")])
def test_every_binary_encoding_reads_back_in_meshio(tmp_path, name, encoding, zlib, header):
    part = hexgap.mesh(size=0.5)
    path = tmp_path / name
    hexgap.write(path, part, encoding=encoding, zlib=zlib, vtu_header=header)
    m = meshio.read(path)
    assert np.array_equal(m.points, part.points)
    for kind, cells in part.cells.items():
        assert np.array_equal(m.cells_dict[kind], cells), kind
    back = hexgap.read(path)
    assert all(np.array_equal(back.cells[k], c) for k, c in part.cells.items())


def test_an_encoding_the_format_lacks_raises(tmp_path):
    part = hexgap.mesh(size=0.5)
    with pytest.raises(hexgap.Error, match="appended encoding is for .vtu outputs only"):
        hexgap.write(tmp_path / "a.msh", part, encoding="appended")
    with pytest.raises(hexgap.Error, match="unknown encoding 'base64'"):
        hexgap.write(tmp_path / "a.vtu", part, encoding="base64")
    assert not list(tmp_path.iterdir())


def test_non_finite_points_raise_for_every_entry():
    p = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, np.nan]], float)
    tris = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])
    tet = np.array([[0, 1, 2, 3]])
    for call in (lambda: hexgap.mesh(p, triangles=tris), lambda: hexgap.mesh(p, tets=tet),
                 lambda: hexgap.frame_field(p, tet), lambda: hexgap.parameterize(p, tet, method="global"),
                 lambda: hexgap.hex_dominant(p, tet, np.zeros((1, 4, 3)))):
        with pytest.raises(hexgap.Error, match="vertex 3 has a coordinate that is not a finite number"):
            call()
    assert not hexgap.validate({"points": p, "cells": {"tetra": tet}})["valid"]
