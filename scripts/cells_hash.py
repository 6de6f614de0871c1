#!/usr/bin/python3
"""A hash of a mesh's cells that ignores vertex numbering and cell order: each
cell is the sorted tuple of its corners' coordinates (exact float repr), the
cells of each type are sorted, and the whole is hashed (SHA-256). Two outputs
with the same hash have the same cells at the same positions, so a refactor
can prove it changed nothing.

    scripts/cells_hash.py MESH...        # one line per mesh: hash, cell counts, path
"""
import hashlib
import sys

import meshio


def cells_hash(path):
    mesh = meshio.read(path)
    h = hashlib.sha256()
    counts = {}
    for block in sorted(mesh.cells, key=lambda b: b.type):
        cells = sorted(tuple(sorted(tuple(float(x).hex() for x in mesh.points[v]) for v in cell)) for cell in block.data)
        counts[block.type] = counts.get(block.type, 0) + len(cells)
        h.update(block.type.encode())
        for cell in cells:
            h.update(repr(cell).encode())
    return h.hexdigest(), counts


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for path in sys.argv[1:]:
        digest, counts = cells_hash(path)
        print(digest, " ".join(f"{t}={n}" for t, n in sorted(counts.items())), path)


if __name__ == "__main__":
    main()
