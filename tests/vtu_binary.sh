#!/usr/bin/env bash
# The binary formats, against Debian's meshio. Read by hexgap: meshio writes
# the built-in part's output as .vtu inline base64, zlib-compressed and not,
# and as Gmsh 4.1 binary; a numpy writer here makes appended raw and
# appended base64 .vtu files with UInt32 and UInt64 headers and a big-endian
# one. Each must give the ASCII original's cells and points (hexgap stats).
# Written by hexgap: every --encoding (binary, appended, zlib) of .vtu and
# binary .msh must read in meshio to the ASCII original's points, bit for
# bit, and cells.
#   vtu_binary.sh HEXGAP
set -u
HEXGAP="$1"
PY=/usr/bin/python3
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
"$HEXGAP" mesh -q --size 0.4 -o "$dir/part.vtu" -o "$dir/part.msh" || exit 1
"$PY" - "$dir" <<'PYEOF' || exit 1
import base64, struct, sys, zlib
import numpy as np
import meshio
d = sys.argv[1]
m = meshio.read(f"{d}/part.vtu")
meshio.write(f"{d}/inline_zlib.vtu", m, binary=True, compression="zlib")
meshio.write(f"{d}/inline_raw.vtu", m, binary=True, compression=None)
meshio.write(f"{d}/meshio_binary.msh", meshio.read(f"{d}/part.msh"), file_format="gmsh", binary=True)
vtk = {"tetra": 10, "pyramid": 14, "wedge": 13, "hexahedron": 12}
conn = np.concatenate([b.data.ravel() for b in m.cells if b.type in vtk]).astype(np.int64)
sizes = np.concatenate([np.full(len(b.data), b.data.shape[1]) for b in m.cells if b.type in vtk])
offsets = np.cumsum(sizes).astype(np.int64)
types = np.concatenate([np.full(len(b.data), vtk[b.type]) for b in m.cells if b.type in vtk]).astype(np.uint8)
arrays = [("Points", m.points.astype(np.float64), 3), ("connectivity", conn, 1), ("offsets", offsets, 1),
          ("types", types, 1)]

def appended(path, header, encoding, order, compress):
    hfmt = {"UInt32": "I", "UInt64": "Q"}[header]
    e = "<" if order == "LittleEndian" else ">"
    blob, offs = b"", []
    for name, a, _ in arrays:
        data = a.astype(a.dtype.newbyteorder(e)).tobytes()
        if compress:
            z = zlib.compress(data)
            head = struct.pack(e + hfmt * 4, 1, len(data), len(data), len(z))
            chunk = (head, z)
        else:
            chunk = (struct.pack(e + hfmt, len(data)), data)
        offs.append(len(blob))
        blob += b"".join(chunk) if encoding == "raw" else b"".join(base64.b64encode(c) for c in chunk)
    typ = {np.dtype(np.float64): "Float64", np.dtype(np.int64): "Int64", np.dtype(np.uint8): "UInt8"}
    def da(i):
        name, a, comps = arrays[i]
        return (f'<DataArray type="{typ[a.dtype]}" Name="{name}" NumberOfComponents="{comps}" '
                f'format="appended" offset="{offs[i]}"/>')
    compressor = ' compressor="vtkZLibDataCompressor"' if compress else ""
    text = (f'<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" byte_order="{order}" '
            f'header_type="{header}"{compressor}>\n<UnstructuredGrid>\n'
            f'<Piece NumberOfPoints="{len(m.points)}" NumberOfCells="{len(types)}">\n'
            f'<Points>{da(0)}</Points>\n<Cells>{da(1)}{da(2)}{da(3)}</Cells>\n</Piece>\n</UnstructuredGrid>\n'
            f'<AppendedData encoding="{encoding}">\n_').encode() + blob + b"\n</AppendedData>\n</VTKFile>\n"
    open(path, "wb").write(text)

appended(f"{d}/appended_raw32.vtu", "UInt32", "raw", "LittleEndian", False)
appended(f"{d}/appended_raw64_zlib.vtu", "UInt64", "raw", "LittleEndian", True)
appended(f"{d}/appended_b64_64.vtu", "UInt64", "base64", "LittleEndian", False)
appended(f"{d}/appended_raw32_big.vtu", "UInt32", "raw", "BigEndian", False)
PYEOF
"$HEXGAP" stats -q "$dir/part.vtu" --report "$dir/ascii.json" || exit 1
fail=0
for f in inline_zlib inline_raw appended_raw32 appended_raw64_zlib appended_b64_64 appended_raw32_big; do
  "$HEXGAP" stats -q "$dir/$f.vtu" --report "$dir/$f.json" || { echo "FAIL: hexgap cannot read $f.vtu"; fail=1; continue; }
  "$PY" -c "
import json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
for k in ['cells', 'vertices', 'volume']:
    assert a[k] == b[k], (k, a[k], b[k])
" "$dir/ascii.json" "$dir/$f.json" || { echo "FAIL: $f.vtu differs from the ASCII original"; fail=1; }
done
# hexgap's binary outputs, read by meshio.
for enc in "binary" "appended" "binary --zlib" "appended --zlib" "appended --zlib --vtu-header uint32"; do
  name="hexgap_$(echo "$enc" | tr -d ' -')"
  # shellcheck disable=SC2086
  "$HEXGAP" mesh -q --size 0.4 --encoding $enc -o "$dir/$name.vtu" || { echo "FAIL: hexgap mesh --encoding $enc"; fail=1; }
done
"$HEXGAP" mesh -q --size 0.4 --encoding binary -o "$dir/hexgap_binary.msh" ||
  { echo "FAIL: hexgap mesh --encoding binary .msh"; fail=1; }
"$PY" - "$dir" <<'PYEOF' || fail=1
import sys
import numpy as np
import meshio
d = sys.argv[1]
def same(a, b, what):
    assert np.array_equal(a.points, b.points), (what, "points")
    ca = {c.type: c.data for c in a.cells}
    cb = {c.type: c.data for c in b.cells}
    assert ca.keys() == cb.keys(), (what, ca.keys(), cb.keys())
    for k in ca:
        assert np.array_equal(ca[k], cb[k]), (what, k)
ascii_vtu = meshio.read(f"{d}/part.vtu")
for f in ["hexgap_binary", "hexgap_appended", "hexgap_binaryzlib", "hexgap_appendedzlib",
          "hexgap_appendedzlibvtuheaderuint32"]:
    text = open(f"{d}/{f}.vtu", "rb").read()
    assert b'format="ascii"' not in text, f
    assert (b"vtkZLibDataCompressor" in text) == ("zlib" in f), f
    assert (b'header_type="UInt32"' in text) == f.endswith("uint32"), f
    same(ascii_vtu, meshio.read(f"{d}/{f}.vtu"), f)
binary = open(f"{d}/hexgap_binary.msh", "rb").read()
assert binary.startswith(b"$MeshFormat\n4.1 1 8\n"), binary[:30]
same(meshio.read(f"{d}/part.msh"), meshio.read(f"{d}/hexgap_binary.msh"), "hexgap_binary.msh")
print("meshio reads hexgap's binary .vtu and .msh")
PYEOF
"$HEXGAP" stats -q "$dir/meshio_binary.msh" --report "$dir/meshio_binary.json" ||
  { echo "FAIL: hexgap cannot read meshio's binary .msh"; fail=1; }
"$PY" -c "
import json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
for k in ['cells', 'vertices', 'volume']:
    assert a[k] == b[k], (k, a[k], b[k])
" "$dir/ascii.json" "$dir/meshio_binary.json" || { echo "FAIL: meshio's binary .msh differs"; fail=1; }
# A truncated compressed file is refused with a message naming it.
head -c 3000 "$dir/inline_zlib.vtu" > "$dir/cut.vtu"
out=$("$HEXGAP" stats -q "$dir/cut.vtu" 2>&1); rc=$?
if [ $rc -ne 2 ] || ! echo "$out" | grep -q "cut.vtu"; then echo "FAIL: truncated binary VTU: exit $rc: $out"; fail=1; fi
[ $fail -eq 0 ] && echo "vtu_binary: 15 passed, 0 failed"
exit $fail
