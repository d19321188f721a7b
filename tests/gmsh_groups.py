"""Reads a mesh with Gmsh's own Python API and prints its physical groups, one line each: dimension, tag, name,
element count. Used by test_cad.cpp as an independent reader of the names hexdom writes."""
import sys

import gmsh

gmsh.initialize(["-v", "0"])
gmsh.open(sys.argv[1])
for dim, tag in gmsh.model.getPhysicalGroups():
    count = 0
    for entity in gmsh.model.getEntitiesForPhysicalGroup(dim, tag):
        _, tags, _ = gmsh.model.mesh.getElements(dim, entity)
        count += sum(len(t) for t in tags)
    print(dim, tag, gmsh.model.getPhysicalName(dim, tag), count)
gmsh.finalize()
