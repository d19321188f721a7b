#include "hexdom/frame_field.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <queue>
#include <tuple>

#include <Eigen/Dense>

#include "core/nearest.hpp"
#include "core/topology.hpp"
#include "hexdom/error.hpp"
#include "hexdom/size_field.hpp"
#include "hexdom/tetrahedralize.hpp"

namespace hexdom {

namespace {

// The zero vector becomes x: a frame needs some axis.
Vec3 unit_or_x(const Vec3& v) {
  const double l = norm(v);
  return l > 0 ? (1.0 / l) * v : Vec3{1, 0, 0};
}

Quaternion frame_of(const Vec3& u, const Vec3& v0) {
  const Vec3 a = unit_or_x(u);
  const Vec3 b = unit_or_x(v0 - dot(v0, a) * a);
  return from_axes(a, b, cross(a, b));
}

// Boundary frames: (d1, d2, n) on smooth patches; on a feature curve the curve's direction with the normal of the
// largest neighbouring triangle (a frame aligned with one of the two faces, which is both on a right-angled edge);
// at a corner the two most orthogonal sharp edges.
std::vector<Quaternion> surface_frames(const Surface& s, const FeatureGraph& f, const SurfaceCrossField& c) {
  const std::size_t n = s.points.size();
  std::vector<std::vector<int>> sharp(n);
  for (const auto& e : f.edges) sharp[e[0]].push_back(e[1]), sharp[e[1]].push_back(e[0]);
  std::vector<double> best_area(n, -1);
  std::vector<Vec3> face_normal(n, Vec3{0, 0, 1});
  for (const Triangle& t : s.triangles) {
    const Vec3 nn = area_normal(s, t);
    const double a = norm(nn);
    for (int v : t)
      if (a > best_area[v]) best_area[v] = a, face_normal[v] = unit_or_x(nn);
  }
  std::vector<Quaternion> q(n);
  for (std::size_t v = 0; v < n; ++v) {
    if (f.is_corner[v] && sharp[v].size() >= 2) {
      double best = HUGE_VAL;
      Vec3 a{1, 0, 0}, b{0, 1, 0};
      for (std::size_t i = 0; i < sharp[v].size(); ++i)
        for (std::size_t j = i + 1; j < sharp[v].size(); ++j) {
          const Vec3 x = unit_or_x(s.points[sharp[v][i]] - s.points[v]),
                     y = unit_or_x(s.points[sharp[v][j]] - s.points[v]);
          if (std::fabs(dot(x, y)) < best) best = std::fabs(dot(x, y)), a = x, b = y;
        }
      q[v] = frame_of(a, b);
    } else if (f.on_feature[v] && !sharp[v].empty()) {
      const Vec3 t = unit_or_x(s.points[sharp[v][0]] - s.points[v]);
      const Vec3 m = face_normal[v];
      q[v] = frame_of(t, cross(m, t));
    } else {
      q[v] = from_axes(c.d1[v], c.d2[v], c.normal[v]);
    }
  }
  return q;
}

void build_adjacency(FrameField& f) {
  const std::size_t n = f.mesh.points.size();
  vertex_neighbours(f.mesh, f.offset, f.neighbours);
  f.reverse.resize(f.neighbours.size());
  for (std::size_t v = 0; v < n; ++v)
    for (int k = f.offset[v]; k < f.offset[v + 1]; ++k) {
      const int w = f.neighbours[k];
      const auto first = f.neighbours.begin() + f.offset[w], last = f.neighbours.begin() + f.offset[w + 1];
      f.reverse[k] = static_cast<int>(std::lower_bound(first, last, static_cast<int>(v)) - f.neighbours.begin());
    }
  // Greedy colouring of the interior nodes in index order: deterministic, so the parallel sweep is too.
  f.colour.assign(n, -1);
  std::size_t colours = 0;
  std::vector<char> taken;
  for (std::size_t v = 0; v < n; ++v) {
    if (f.boundary[v]) continue;
    taken.assign(colours + 1, 0);
    for (int k = f.offset[v]; k < f.offset[v + 1]; ++k)
      if (f.colour[f.neighbours[k]] >= 0) taken[f.colour[f.neighbours[k]]] = 1;
    int c = 0;
    while (taken[c]) ++c;
    f.colour[v] = c;
    colours = std::max(colours, static_cast<std::size_t>(c) + 1);
  }
  f.stats.colours = colours;
}

// The smoothest-first initialisation: a Dijkstra growth over the background mesh's edges from the boundary nodes
// with a level (the bin of their smoothness; -1: not a source), the highest level first, then by path length. Each
// interior node takes the frame (and with `carry_size` the size) of the node it was reached from. Where the
// nearest-node start lets every boundary patch claim the volume next to it (so a curved patch's radial frames fill a
// half-sphere), this lets the smooth regions claim the volume first and leaves the rough patches a thin layer, which
// the smoothing then blends.
void grow_from_smoothest(FrameField& f, std::vector<int> level, bool carry_size) {
  const int n = static_cast<int>(f.frame.size());
  std::vector<double> dist(n, HUGE_VAL);
  using Key = std::tuple<int, double, int>;  // (-level, distance, node): the smallest pops first
  std::priority_queue<Key, std::vector<Key>, std::greater<>> queue;
  for (int v = 0; v < n; ++v)
    if (level[v] >= 0) {
      dist[v] = 0;
      queue.emplace(-level[v], 0.0, v);
    }
  std::vector<char> done(n, 0);
  while (!queue.empty()) {
    const auto [neg_level, d, v] = queue.top();
    queue.pop();
    if (done[v]) continue;
    done[v] = 1;
    for (int k = f.offset[v]; k < f.offset[v + 1]; ++k) {
      const int w = f.neighbours[k];
      if (f.boundary[w] || done[w]) continue;
      const double dw = d + norm(f.mesh.points[w] - f.mesh.points[v]);
      if (-neg_level > level[w] || (-neg_level == level[w] && dw < dist[w])) {
        level[w] = -neg_level;
        dist[w] = dw;
        f.frame[w] = f.frame[v];
        if (carry_size) f.size[w] = f.size[v];
        queue.emplace(neg_level, dw, w);
      }
    }
  }
}

// The boundary nodes on flat regions: where the surface's normal turns by less than `turn` radians over one cell
// (its curvature times the node's size), in connected regions (over the background mesh's edges) of at least
// `min_nodes` such nodes — a face, not a scan's flat speck.
std::vector<char> flat_boundary_nodes(const FrameField& f, const std::vector<double>& curvature, double turn,
                                      int min_nodes) {
  const std::size_t n = f.frame.size();
  std::vector<char> flat(n, 0);
  for (std::size_t v = 0; v < n; ++v) flat[v] = f.boundary[v] && curvature[v] * f.size[v] < turn;
  UnionFind regions(n);
  for (std::size_t v = 0; v < n; ++v)
    if (flat[v])
      for (int k = f.offset[v]; k < f.offset[v + 1]; ++k)
        if (flat[f.neighbours[k]]) regions.unite(static_cast<int>(v), f.neighbours[k]);
  std::vector<int> nodes(n, 0);
  for (std::size_t v = 0; v < n; ++v)
    if (flat[v]) ++nodes[regions.find(static_cast<int>(v))];
  for (std::size_t v = 0; v < n; ++v)
    if (flat[v] && nodes[regions.find(static_cast<int>(v))] < min_nodes) flat[v] = 0;
  return flat;
}

// The principal axes of the mesh's volume (the eigenvectors of its second moments about the centroid): the frame of
// a solid with no flat face, along its length.
Quaternion principal_axes(const TetMesh& m) {
  Eigen::Matrix3d moments = Eigen::Matrix3d::Zero();
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  double volume = 0;
  for (const Tet& t : m.tets) {
    const Point &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]], &d = m.points[t[3]];
    const double v = std::abs(dot(b - a, cross(c - a, d - a))) / 6;
    const Point g = 0.25 * (a + b + c + d);
    const Eigen::Vector3d x(g[0], g[1], g[2]);
    first += v * x;
    moments += v * x * x.transpose();
    volume += v;
  }
  if (!(volume > 0)) return {};
  const Eigen::Vector3d mean = first / volume;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(moments / volume - mean * mean.transpose());
  const Eigen::Matrix3d e = eigen.eigenvectors();
  const Vec3 u{e(0, 2), e(1, 2), e(2, 2)}, w{e(0, 1), e(1, 1), e(2, 1)};
  return from_axes(u, w, cross(u, w));
}

// Renumbers the nodes along a Morton (Z-order) curve: neighbours in space become neighbours in memory, so a sweep's
// reads of the neighbours' frames stay in cache as the mesh grows (TetGen's numbering follows its insertion order).
// Ties (same cell of the 2^21 grid) keep TetGen's order: deterministic.
void sort_along_morton_curve(TetMesh& m, const BoundingBox& box) {
  const std::size_t n = m.points.size();
  auto spread = [](std::uint64_t x) {  // 21 bits to every third of 63
    x &= 0x1FFFFF;
    x = (x | x << 32) & 0x1F00000000FFFFull;
    x = (x | x << 16) & 0x1F0000FF0000FFull;
    x = (x | x << 8) & 0x100F00F00F00F00Full;
    x = (x | x << 4) & 0x10C30C30C30C30C3ull;
    x = (x | x << 2) & 0x1249249249249249ull;
    return x;
  };
  std::vector<std::pair<std::uint64_t, int>> key(n);
  const double scale = 2097151.0 / std::max(box.diagonal(), 1e-300);
  for (std::size_t v = 0; v < n; ++v) {
    std::uint64_t code = 0;
    for (int k = 0; k < 3; ++k) {
      const double t = std::clamp((m.points[v][k] - box.min[k]) * scale, 0.0, 2097151.0);
      code |= spread(static_cast<std::uint64_t>(t)) << k;
    }
    key[v] = {code, static_cast<int>(v)};
  }
  std::sort(key.begin(), key.end());
  std::vector<int> new_index(n);
  std::vector<Point> points(n);
  for (std::size_t i = 0; i < n; ++i) {
    new_index[key[i].second] = static_cast<int>(i);
    points[i] = m.points[key[i].second];
  }
  m.points = std::move(points);
  for (Tet& t : m.tets)
    for (int& v : t) v = new_index[v];
  for (Triangle& t : m.boundary)
    for (int& v : t) v = new_index[v];
}

}  // namespace

FrameField build_frame_field(const Surface& surface, const FeatureGraph& features, const SurfaceCrossField& cross,
                             const FrameFieldOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  FrameField f;
  BoundingBox box;
  for (const Point& p : surface.points) box.add(p);
  const double h = global_size(o.size, 0, box);
  TetgenOptions tg;
  const double edge = o.background_edge * h;
  tg.max_volume = edge * edge * edge / (6.0 * std::sqrt(2.0));
  // The size field at the surface's points: for TetGen to refine the background mesh to, and for the boundary nodes.
  std::vector<double> surface_h;
  if (o.size_at) {
    for (const Point& p : surface.points) surface_h.push_back(o.size_at(p, true));
    for (double s : surface_h) tg.point_sizes.push_back(o.background_edge * std::min(h, s));
  }
  tg.progress = o.background_progress;
  f.mesh = tetrahedralize(surface, tg).mesh;
  sort_along_morton_curve(f.mesh, box);
  const std::size_t n = f.mesh.points.size();

  // Surface nodes by their exact coordinates (TetGen keeps them as given).
  std::map<Point, int> surface_index;
  for (std::size_t i = 0; i < surface.points.size(); ++i) surface_index.emplace(surface.points[i], static_cast<int>(i));
  const std::vector<Quaternion> on_surface = surface_frames(surface, features, cross);
  f.frame.assign(n, Quaternion{});
  f.boundary.assign(n, 0);
  std::vector<Point> boundary_points;
  std::vector<int> boundary_nodes;
  f.size.assign(n, h);
  std::vector<int> surface_of(n, -1);  // per node: its surface vertex, -1 inside
  for (std::size_t v = 0; v < n; ++v) {
    const auto it = surface_index.find(f.mesh.points[v]);
    if (it == surface_index.end()) continue;
    surface_of[v] = it->second;
    f.boundary[v] = 1;
    f.frame[v] = on_surface[it->second];
    if (!o.boundary_size.empty()) f.size[v] = o.boundary_size.at(it->second);
    boundary_points.push_back(f.mesh.points[v]);
    boundary_nodes.push_back(static_cast<int>(v));
  }
  if (boundary_nodes.empty())
    throw Error(ExitCode::meshing_failed, "frame field: the background mesh has no surface node");
  build_adjacency(f);
  if (o.init == FrameInit::nearest) {
    // Interior nodes start from the nearest boundary node's frame (the paper's initialisation).
    const NearestPoints nearest(boundary_points);
    for (std::size_t v = 0; v < n; ++v)
      if (!f.boundary[v]) {
        const int b = boundary_nodes[nearest.nearest(f.mesh.points[v])];
        f.frame[v] = f.frame[b];
        f.size[v] = f.size[b];
      }
  } else {
    std::vector<double> source(n, 0.0);
    for (std::size_t v = 0; v < n; ++v)
      if (surface_of[v] >= 0) source[v] = cross.smoothness[surface_of[v]];
    // Levels: smoothness in bins of init_bin, 1 a bin of its own (a face whose cross field is exactly uniform).
    std::vector<int> level(n, -1);
    for (std::size_t v = 0; v < n; ++v)
      if (f.boundary[v]) level[v] = static_cast<int>(source[v] / o.init_bin);
    grow_from_smoothest(f, level, true);
    if (o.init == FrameInit::flat) {
      // The frames and sizes again, grown from the flat regions only (a lattice steps by the spacing of the face it
      // is aligned with); with no flat region, the solid's principal axes everywhere inside and the sizes grown
      // from the whole boundary.
      // Flatness is the shape's, not the mesh's: a face is flat when it turns by little over a cell of the part's
      // default size or of h, the coarser (finer, the half-sphere of the paper's case would pass as flat at h =
      // 0.02 and seed the inside with its own frames: 89.0 -> 74.7 % hexahedra by number).
      const double coarser = std::max(1.0, box.diagonal() / defaults::size_divisor / h);
      const std::vector<double> on_surface_curvature = vertex_curvature(surface, features);
      std::vector<double> curvature(n, 0.0);
      for (std::size_t v = 0; v < n; ++v)
        if (surface_of[v] >= 0) curvature[v] = on_surface_curvature[surface_of[v]] * coarser;
      const std::vector<char> flat = flat_boundary_nodes(f, curvature, o.flat_turn, o.flat_region_nodes);
      if (std::find(flat.begin(), flat.end(), 1) != flat.end()) {
        // Levels in bins of flat_bin, [0.9, 1] the top one: the flat faces are all good sources, the smoothness only
        // ranks them coarsely (a few nodes of a uniform cross field, six on t20, would otherwise claim the whole
        // solid). Faces whose cross field is exactly uniform (smoothness 1) are a level of their own above it when
        // they hold a face's worth of nodes: merged, the paper's cube top, whose cross field turns round the
        // half-sphere's rim, seeded its own frames under the half-sphere at h = 0.02 (89.0 -> 78.4 % by number).
        int top = static_cast<int>(std::ceil(1.0 / o.flat_bin)) - 1;
        std::size_t uniform = 0;
        for (std::size_t v = 0; v < n; ++v) uniform += flat[v] && source[v] >= 1.0;
        if (uniform >= static_cast<std::size_t>(o.flat_region_nodes)) ++top;
        for (std::size_t v = 0; v < n; ++v)
          level[v] = flat[v] ? std::min(static_cast<int>(source[v] / o.flat_bin), top) : -1;
        grow_from_smoothest(f, level, true);
      } else {
        const Quaternion axes = principal_axes(f.mesh);
        for (std::size_t v = 0; v < n; ++v)
          if (!f.boundary[v]) f.frame[v] = axes;
      }
    }
  }
  // A boundary finer than h in places (remeshed finer there): the interior takes h, graded down to the boundary's
  // sizes, instead of the size of the boundary node its frame grew from.
  // (0.8 h: the least spacing a resampled boundary's lattice fit gives, boundary_spacing.)
  const double lattice_least = 0.8 * h;
  const bool fine_boundary =
      std::any_of(o.boundary_size.begin(), o.boundary_size.end(), [&](double s) { return s < lattice_least; });
  if (fine_boundary)
    for (std::size_t v = 0; v < n; ++v)
      if (surface_of[v] < 0) f.size[v] = std::max(f.size[v], lattice_least);
  if (o.size_at)  // the size field where it asks for less
    for (std::size_t v = 0; v < n; ++v)
      f.size[v] =
          std::min(f.size[v], surface_of[v] >= 0 ? surface_h[surface_of[v]] : o.size_at(f.mesh.points[v], false));
  // Graded along the background mesh's edges.
  if (fine_boundary || o.size_at) grade_sizes(f.mesh.points, f.offset, f.neighbours, o.gradation, f.size);
  f.stats.nodes = n;
  f.stats.boundary_nodes = boundary_nodes.size();
  const auto t1 = std::chrono::steady_clock::now();
  f.stats.seconds_background = std::chrono::duration<double>(t1 - t0).count();
  if (o.smoothing_begins) o.smoothing_begins();

  f.stats.energy_before = frame_energy(f);
  FrameSmoother smoother(f, o);
  for (int sweep = 0; sweep < o.iterations; ++sweep) {
    report(o.progress, static_cast<double>(sweep) / o.iterations);
    f.stats.last_max_rotation = smoother.sweep();
    f.stats.visits += smoother.visited();
    ++f.stats.sweeps;
    if (f.stats.last_max_rotation < o.tolerance) break;
  }
  f.stats.energy_after = frame_energy(f);
  f.smoothness = frame_smoothness(f, o.estimator);
  f.stats.seconds_smoothing = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  double sum = 0, lo = 1;
  for (double s : f.smoothness) sum += s, lo = std::min(lo, s);
  f.stats.smoothness_min = lo;
  f.stats.smoothness_mean = n ? sum / n : 0;
  return f;
}

}  // namespace hexdom
