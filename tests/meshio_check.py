"""Reads a mesh with meshio and prints, per cell type, the count and whether every cell has positive volume in
meshio's (VTK's) node order. Used by test_io.cpp as an independent reader."""
import sys

import meshio
import numpy as np

# Each cell type split into tets in meshio's node order; all tets positive <=> the cell is positively oriented.
# meshio uses VTK's order except for the linear wedge, where it uses Gmsh's prism order (it mirrors VTK wedges
# on reading a .vtu): so a mirrored wedge in our .vtu, or an unmirrored one, shows here as "NOT positive".
SPLITS = {
    "tetra": [(0, 1, 2, 3)],
    "pyramid": [(0, 1, 2, 4), (0, 2, 3, 4)],
    "wedge": [(0, 1, 2, 3), (1, 2, 3, 4), (2, 3, 4, 5)],
    "hexahedron": [(0, 1, 3, 4), (1, 2, 3, 6), (1, 6, 3, 4), (1, 5, 6, 4), (3, 6, 7, 4)],
}

mesh = meshio.read(sys.argv[1])
for block in mesh.cells:
    if block.type not in SPLITS:
        continue
    ok = True
    for cell in block.data:
        for a, b, c, d in SPLITS[block.type]:
            p = mesh.points[[cell[a], cell[b], cell[c], cell[d]]]
            if np.linalg.det(np.array([p[1] - p[0], p[2] - p[0], p[3] - p[0]])) <= 0:
                ok = False
    print(block.type, len(block.data), "positive" if ok else "NOT positive")
