"""Gmsh's plain tetrahedral mesh of a closed surface, as a Gmsh user makes it: Merge the surface (its triangles as an
STL, which Gmsh reads whatever the input's format), one Surface Loop, one Volume, mesh in 3D with Gmsh's defaults
(Delaunay, its default optimisation, sizes from the surface's own triangles). `gmsh_tets.py SURFACE OUT.msh`; needs
Debian's python3-gmsh and python3-meshio (run with /usr/bin/python3)."""
import os
import sys
import tempfile

import gmsh
import meshio
import numpy

surface, out = sys.argv[1], sys.argv[2]
read = meshio.read(surface)
triangles = numpy.concatenate([b.data for b in read.cells if b.type == "triangle"])
with tempfile.TemporaryDirectory() as folder:
    stl = os.path.join(folder, "surface.stl")
    meshio.write(stl, meshio.Mesh(read.points, [("triangle", triangles)]), binary=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.merge(stl)
loop = gmsh.model.geo.addSurfaceLoop([tag for _, tag in gmsh.model.getEntities(2)])
gmsh.model.geo.addVolume([loop])
gmsh.model.geo.synchronize()
gmsh.model.mesh.generate(3)
gmsh.model.addPhysicalGroup(3, [tag for _, tag in gmsh.model.getEntities(3)])
gmsh.write(out)
gmsh.finalize()
