#!/usr/bin/env bash
# Regenerates the seed corpora of fuzz/corpus/<target>/ (committed; small).
#   fuzz/make_corpus.sh HEXGAP_BINARY
set -euo pipefail
HEXGAP="$1"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
c="$here/corpus"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir -p "$c"/{read_surface,read_mesh,read_param,store,pipeline,pgp}
prefix() { printf "\\x$(printf %02x "$1")" > "$3"; cat "$2" >> "$3"; }
# Surfaces: a tetrahedron and a quad cube in every format (first byte: 0 obj, 1 off, 2 stl, 3 ply).
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' > "$tmp/t.obj"
printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n' > "$tmp/q.obj"
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > "$tmp/t.off"
printf 'solid t\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid t\n' > "$tmp/t.stl"
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > "$tmp/t.ply"
/usr/bin/python3 - "$tmp/b.stl" "$tmp/b.ply" <<'PY'
import struct, sys
tris = [((0,0,0),(0,1,0),(1,0,0)), ((0,0,0),(1,0,0),(0,0,1)), ((0,0,0),(0,0,1),(0,1,0)), ((1,0,0),(0,1,0),(0,0,1))]
with open(sys.argv[1], "wb") as f:
    f.write(b" " * 80 + struct.pack("<I", len(tris)))
    for t in tris:
        f.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0")
with open(sys.argv[2], "wb") as f:
    f.write(b"ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
            b"element face 4\nproperty list uchar int vertex_indices\nend_header\n")
    for p in [(0,0,0),(1,0,0),(0,1,0),(0,0,1)]:
        f.write(struct.pack("<3d", *p))
    for t in [(0,2,1),(0,1,3),(0,3,2),(1,2,3)]:
        f.write(struct.pack("<B3i", 3, *t))
PY
prefix 0 "$tmp/t.obj" "$c/read_surface/tet.obj"; prefix 0 "$tmp/q.obj" "$c/read_surface/quads.obj"
prefix 1 "$tmp/t.off" "$c/read_surface/tet.off"; prefix 2 "$tmp/t.stl" "$c/read_surface/tet_ascii.stl"
prefix 2 "$tmp/b.stl" "$c/read_surface/tet_binary.stl"; prefix 3 "$tmp/t.ply" "$c/read_surface/tet_ascii.ply"
prefix 3 "$tmp/b.ply" "$c/read_surface/tet_binary.ply"
# Volume meshes written by hexgap (tets) and the hex grid / hybrid corpus (first byte: 0 mesh, 1 msh, 2 vtk, 3 vtu).
"$HEXGAP" mesh -q "$tmp/q.obj" --tet-size 0.6 -o "$tmp/m.mesh" -o "$tmp/m.msh" -o "$tmp/m.vtk" -o "$tmp/m.vtu"
prefix 0 "$tmp/m.mesh" "$c/read_mesh/tets.mesh"; prefix 1 "$tmp/m.msh" "$c/read_mesh/tets.msh"
prefix 2 "$tmp/m.vtk" "$c/read_mesh/tets.vtk"; prefix 3 "$tmp/m.vtu" "$c/read_mesh/tets.vtu"
# hexgap's binary encodings: Gmsh 4.1 binary, appended raw .vtu with zlib.
"$HEXGAP" mesh -q "$tmp/q.obj" --tet-size 0.6 --encoding binary -o "$tmp/b.msh"
"$HEXGAP" mesh -q "$tmp/q.obj" --tet-size 0.6 --encoding appended --zlib -o "$tmp/a.vtu"
prefix 1 "$tmp/b.msh" "$c/read_mesh/tets_binary.msh"; prefix 3 "$tmp/a.vtu" "$c/read_mesh/tets_appended_zlib.vtu"
# The same as meshio writes binary VTU: inline base64, zlib-compressed and not.
/usr/bin/python3 -c "
import sys, meshio
m = meshio.read(sys.argv[1])
meshio.write(sys.argv[2], m, binary=True, compression='zlib')
meshio.write(sys.argv[3], m, binary=True, compression=None)
" "$tmp/m.vtu" "$tmp/z.vtu" "$tmp/r.vtu"
prefix 3 "$tmp/z.vtu" "$c/read_mesh/meshio_zlib.vtu"; prefix 3 "$tmp/r.vtu" "$c/read_mesh/meshio_binary.vtu"
for d in hybrid_interface inverted_hex_positive_corners hanging_vertex; do
  prefix 0 "$here/../tests/data/broken/$d/mesh.mesh" "$c/read_mesh/$d.mesh"
done
printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n$Elements\n2\n1 2 2 6 1 1 2 3\n2 4 2 4 1 1 2 3 4\n$EndElements\n' > "$tmp/t22.msh"
prefix 1 "$tmp/t22.msh" "$c/read_mesh/tet22.msh"
# Parameterizations: both layouts, with NaN and infinities.
printf 'hexgap-parameterization 1\ntets 2\n0 0 0 1 0 0 0 1 0 0 0 1 1 1 1 1\nnan 0 0 1 inf 0 0 1 -inf 0 0 1e300 0 1 0 1\n' > "$c/read_param/hexgap.txt"
printf '# shared layout\n1\n0.5 0 0 1 0 0 0 1 0 0 0 1 1 0 1 1\n' > "$c/read_param/shared.txt"
# Store and pipeline: raw operation / mutation bytes.
head -c 256 /dev/urandom > /dev/null
/usr/bin/python3 -c "
import random, sys
r = random.Random(7)
for i in range(4):
    open(sys.argv[1] + '/seed%d' % i, 'wb').write(bytes(r.randrange(256) for _ in range(64 * (i + 1))))
    open(sys.argv[2] + '/seed%d' % i, 'wb').write(bytes(r.randrange(256) for _ in range(32 * (i + 1))))
" "$c/store" "$c/pipeline"
# PGP: frame-damage bytes (curl flag, hex edge, then edits); "clean" is the undamaged field.
/usr/bin/python3 -c "
import random, sys
r = random.Random(9)
for i in range(4):
    open(sys.argv[1] + '/seed%d' % i, 'wb').write(bytes(r.randrange(256) for _ in range(8 + 8 * i)))
open(sys.argv[1] + '/clean', 'wb').write(bytes([0, 16]))
" "$c/pgp"
echo "corpus written to $c"
