// A patch's map to the plane (boundary resampling): its plane when flat, else a mean-value map of the disk.
#pragma once
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "hexdom/surface.hpp"

namespace hexdom::resampling {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using P2 = K::Point_2;
using Mesh = CGAL::Surface_mesh<P3>;

// A patch mapped by its CAD face's own (u, v) (face_map.cpp): the plane is (u, v) about the patch's middle, made
// near-isometric there by the face's first fundamental form: x = a (u - u0) + b (v - v0), y = c (v - v0).
struct FaceChart {
  int face = -1;  // the model's face; -1: the patch is mapped otherwise
  std::array<double, 2> middle{0, 0}, periods{0, 0};
  double a = 1, b = 0, c = 1;
  // The map's point of a face's (u, v), the period of a periodic face taken nearest `near` (a point of the map).
  P2 to_plane(const std::array<double, 2>& uv, const P2& near) const;
  // The face's (u, v) of a point of the map.
  std::array<double, 2> to_face(const P2& q) const;
};

struct PatchMap {
  std::map<int, int> local;  // input vertex -> index in the patch
  std::vector<int> global;   // index in the patch -> input vertex
  std::vector<P2> uv;        // per index
  FaceChart chart;           // when the map is the face's own parametrisation
};

// The sum over a mapped mesh's triangles of |angle on the surface - angle in the plane| at each corner: the
// triangulation is Delaunay in the plane, so angle distortion there is bad triangles on the surface.
double angle_error(const Mesh& mesh, const Mesh::Property_map<Mesh::Vertex_index, P2>& uv);

// Every triangle of a mapped mesh counter-clockwise in the plane, or none (a fold makes some of each).
bool turns_one_way(const Mesh& mesh, const Mesh::Property_map<Mesh::Vertex_index, P2>& map);

// The patch's vertices (`global`, in the mesh's vertex order) mapped by the model's face `face` (s.exact): each
// vertex's (u, v) on it, unwrapped across the period of a periodic face along the patch's edges, in the chart made
// at the patch's middle. False when the face's parametrisation cannot serve: a vertex with no (u, v), a singular
// metric at the middle, a triangle folded or flat in the plane.
bool face_map(const Surface& s, const Mesh& mesh, const std::vector<int>& global, int face,
              Mesh::Property_map<Mesh::Vertex_index, P2>& uv, FaceChart& chart);

// Planar patches: their plane. Curved disks: the mean-value map with the border on a circle, or, when the border
// has four curve corners or more, on a square at the corners nearest its quarters, whichever distorts the
// triangles' angles less. Returns why it cannot (not a disk, the map failed); empty when `out` is filled.
// A patch on one face of a CAD model (`face`, -1 for none) is mapped by that face's own (u, v) (face_map) when it
// can be, `out.chart` saying so; by the above where it cannot.
std::string map_patch(const Surface& surface, const std::vector<int>& triangles, const std::vector<char>& is_corner,
                      PatchMap& out, int face = -1);

// Per vertex of the patch (its `local` numbering), the largest curvature across its edges within the patch: the
// angle between the two ends' normals (area-weighted over the patch's own triangles, so a sharp edge on its border
// does not count) over the edge's length. 0 on a plane; about 1/R on a cylinder of radius R.
std::vector<double> patch_curvature(const Surface& surface, const std::vector<int>& triangles, const PatchMap& map);

// How many near-equal segments a feature curve (a vertex chain, closed when it ends where it starts) of this length
// is cut into: about h each (at least 3 on a closed curve), and more where it bends — its mean curvature kappa
// (turning over length) gives chords within 0.15 h of it for segments up to sqrt(1.2 h / kappa), never below h / 2,
// as on the patches.
struct CurveSegments {
  int count;
  bool bent;  // more than the length alone asks: the curve's curvature shortened them
};
CurveSegments curve_segments(const Surface& surface, const std::vector<int>& chain, double length, double h);

}  // namespace hexdom::resampling
