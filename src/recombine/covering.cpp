// Whether a tet mesh covers its domain once. Positive tets whose faces match in pairs can still overlap: a tet
// inside another part of the mesh, or laid over its neighbours. The number of tets covering a point changes only
// across boundary faces, by one; where it reaches two, it does so just inside some boundary face. So a point just
// inside each boundary face's tet, covered by more than that tet, shows an overlap.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "internal.hpp"

namespace hexdom::recombination {

namespace {

// Strictly inside tet `tet` (no orientation test returns zero), tested against the signs of four volumes.
bool contains(const std::vector<Point>& pts, const Tet& tet, const Point& p) {
  for (int k = 0; k < 4; ++k) {
    std::array<Point, 4> q{pts[tet[0]], pts[tet[1]], pts[tet[2]], pts[tet[3]]};
    q[k] = p;
    if (!(det3(q[1] - q[0], q[2] - q[0], q[3] - q[0]) > 0)) return false;
  }
  return true;
}

}  // namespace

std::size_t overlapping_boundary_pieces(const TetMesh& t, const std::vector<CellFace>& boundary) {
  // Tets binned by their bounding boxes on a grid of about one tet a cell.
  BoundingBox box;
  for (const Point& p : t.points) box.add(p);
  const Vec3 extent = box.max - box.min;
  const double cell =
      std::max(std::cbrt(std::max(extent[0] * extent[1] * extent[2], 1e-300) / static_cast<double>(t.tets.size())),
               1e-9 * box.diagonal());
  auto bin = [&](const Point& p, int k) { return static_cast<long long>(std::floor((p[k] - box.min[k]) / cell)); };
  auto key = [](long long i, long long j, long long k) {
    return (i * 73856093LL) ^ (j * 19349663LL) ^ (k * 83492791LL);
  };
  std::unordered_map<long long, std::vector<int>> bins;
  for (int n = 0; n < static_cast<int>(t.tets.size()); ++n) {
    std::array<long long, 3> lo{}, hi{};
    for (int k = 0; k < 3; ++k) {
      lo[k] = hi[k] = bin(t.points[t.tets[n][0]], k);
      for (int v : t.tets[n])
        lo[k] = std::min(lo[k], bin(t.points[v], k)), hi[k] = std::max(hi[k], bin(t.points[v], k));
    }
    for (long long i = lo[0]; i <= hi[0]; ++i)
      for (long long j = lo[1]; j <= hi[1]; ++j)
        for (long long k = lo[2]; k <= hi[2]; ++k) bins[key(i, j, k)].push_back(n);
  }
  // A point just inside each boundary face's tet: a place where the covering changes is on some boundary face.
  std::size_t overlapping = 0;
  for (const CellFace& f : boundary) {
    // Near the face, towards the opposite corner, at uneven weights so that it lies on no other tet's face by
    // chance (the centroid of a face lies on the planes of symmetric splits).
    const Tet& tet = t.tets[static_cast<std::size_t>(f.cell)];
    constexpr double weight[3] = {0.3131, 0.3293, 0.3576};
    Point face{0, 0, 0};
    for (int k = 0; k < 3; ++k) face = face + weight[k] * t.points[f.nodes[k]];
    int apex = tet[0];
    for (int v : tet)
      if (v != f.nodes[0] && v != f.nodes[1] && v != f.nodes[2]) apex = v;
    const Point p = face + 0.0137 * (t.points[apex] - face);
    std::size_t covering = 0;
    const auto it = bins.find(key(bin(p, 0), bin(p, 1), bin(p, 2)));
    if (it != bins.end())
      for (int n : it->second) covering += contains(t.points, t.tets[static_cast<std::size_t>(n)], p);
    overlapping += covering > 1;
  }
  return overlapping;
}

}  // namespace hexdom::recombination
