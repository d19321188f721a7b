#include "hexdom/cross_field.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <map>
#include <numeric>
#include "core/topology.hpp"

namespace hexdom {

namespace {

using Complex = std::complex<double>;

// A tangent direction at a vertex from a reference axis the normal is far from.
Vec3 tangent_reference(const Vec3& n) {
  const Vec3 a = std::fabs(n[0]) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return unit(a - dot(a, n) * n);
}

// The minimal rotation taking unit a onto unit b, applied to v.
Vec3 transport(const Vec3& a, const Vec3& b, const Vec3& v) {
  const Vec3 axis = cross(a, b);
  const double s = norm(axis), c = dot(a, b);
  if (s < 1e-14) return c > 0 ? v : v;  // parallel (or opposite, which a closed surface's neighbours never are)
  const Vec3 k = (1.0 / s) * axis;
  return c * v + s * cross(k, v) + (1 - c) * dot(k, v) * k;
}

// An edge with the transport between its vertices' tangent bases: a direction at angle t in u's basis has angle
// t + phi in v's basis.
struct TransportEdge {
  int u, v;
  double w;
  Complex r;  // exp(4 i phi)
};

// The cross field on one connected component (vertices `verts`, its edges `edges`): the Laplacian of z = e^{4 i
// theta} solved with the constrained vertices fixed, or with none fixed its smallest eigenvector. `local` is scratch
// (per vertex, -1 outside the unknowns); z is written at the free vertices.
void solve_component(const std::vector<int>& verts, const std::vector<TransportEdge>& edges,
                     const std::vector<char>& constrained, std::vector<int>& local, std::vector<Complex>& z,
                     std::size_t& unconstrained) {
  bool any = false;
  for (int v : verts) any = any || constrained[v];
  // Unknowns: the free vertices (all of them when nothing is fixed), real and imaginary parts.
  int n = 0;
  for (int v : verts)
    if (!constrained[v] || !any) local[v] = n++;
  if (n == 0) return;
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * n);
  auto add = [&](int i, int j, Complex value) {  // complex entry L_ij in the real 2x2 block form
    trip.emplace_back(i, j, value.real());
    trip.emplace_back(i, j + n, -value.imag());
    trip.emplace_back(i + n, j, value.imag());
    trip.emplace_back(i + n, j + n, value.real());
  };
  for (const TransportEdge& e : edges) {
    // Energy w |z_v - r z_u|^2: L_uu += w, L_vv += w, L_vu -= w r, L_uv -= w conj(r).
    const int iu = local[e.u], iv = local[e.v];
    if (iu >= 0) add(iu, iu, e.w);
    if (iv >= 0) add(iv, iv, e.w);
    if (iu >= 0 && iv >= 0) {
      add(iv, iu, -e.w * e.r);
      add(iu, iv, -e.w * std::conj(e.r));
    } else if (iv >= 0) {  // u fixed
      const Complex b = e.w * e.r * z[e.u];
      rhs[iv] += b.real(), rhs[iv + n] += b.imag();
    } else if (iu >= 0) {  // v fixed
      const Complex b = e.w * std::conj(e.r) * z[e.v];
      rhs[iu] += b.real(), rhs[iu + n] += b.imag();
    }
  }
  Eigen::SparseMatrix<double> L(2 * n, 2 * n);
  L.setFromTriplets(trip.begin(), trip.end());
  Eigen::VectorXd x;
  if (any) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
    x = solver.solve(rhs);
  } else {
    // No feature: the smallest eigenvector, by inverse iteration on a slightly shifted Laplacian.
    ++unconstrained;
    double trace = 0;
    for (int k = 0; k < L.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(L, k); it; ++it)
        if (it.row() == it.col()) trace += it.value();
    Eigen::SparseMatrix<double> I(2 * n, 2 * n);
    I.setIdentity();
    Eigen::SparseMatrix<double> shifted = L + (1e-8 * trace / (2 * n)) * I;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(shifted);
    x = Eigen::VectorXd::Ones(2 * n);
    for (int it = 0; it < 40; ++it) {
      x = solver.solve(x);
      x /= x.norm();
    }
  }
  for (int v : verts)
    if (local[v] >= 0) z[v] = Complex(x[local[v]], x[local[v] + n]);
}

}  // namespace

SurfaceCrossField solve_cross_field(const Surface& s, const FeatureGraph& f) {
  const int nv = static_cast<int>(s.points.size());
  SurfaceCrossField out;
  // Angle-weighted vertex normals, and cotangent weights on the edges.
  std::vector<Vec3> normal(nv, Vec3{0, 0, 0});
  std::map<std::array<int, 2>, double> weight;
  for (const Triangle& t : s.triangles) {
    const Vec3 n = unit(area_normal(s, t));
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3];
      const Vec3 u = s.points[b] - s.points[a], w = s.points[c] - s.points[a];
      const double lu = norm(u), lw = norm(w);
      const double cosine = lu > 0 && lw > 0 ? std::clamp(dot(u, w) / (lu * lw), -1.0, 1.0) : 1.0;
      normal[a] = normal[a] + std::acos(cosine) * n;
      // The angle at a is opposite the edge b-c: it contributes cot(angle) / 2 to that edge.
      const double sine = norm(cross(u, w));
      const double cot = sine > 0 ? dot(u, w) / sine : 0.0;
      weight[{std::min(b, c), std::max(b, c)}] += 0.5 * cot;
    }
  }
  for (auto& n : normal) n = unit(n);
  std::vector<Vec3> e1(nv), e2(nv);
  for (int v = 0; v < nv; ++v) {
    e1[v] = tangent_reference(normal[v]);
    e2[v] = cross(normal[v], e1[v]);
  }
  std::vector<TransportEdge> edges;
  edges.reserve(weight.size());
  for (const auto& [e, w] : weight) {
    const Vec3 moved = transport(normal[e[0]], normal[e[1]], e1[e[0]]);
    const double phi = std::atan2(dot(moved, e2[e[1]]), dot(moved, e1[e[1]]));
    // Negative cotangent weights (obtuse pairs) and the huge ones of slivers make the system ill-posed: clamp.
    edges.push_back({e[0], e[1], std::clamp(w, 1e-3, 1e3), std::polar(1.0, 4 * phi)});
  }

  // Dirichlet values on feature vertices: the curve's direction (4-fold, so its sign does not matter). At corners
  // the mean over the incident sharp edges, kept only where they agree.
  std::vector<std::vector<int>> sharp_around(nv);
  for (const auto& e : f.edges) sharp_around[e[0]].push_back(e[1]), sharp_around[e[1]].push_back(e[0]);
  std::vector<Complex> z(nv, Complex(0, 0));
  out.constrained.assign(nv, 0);
  for (int v = 0; v < nv; ++v) {
    if (sharp_around[v].empty()) continue;
    Complex mean(0, 0);
    for (int w : sharp_around[v]) {
      const Vec3 d = s.points[w] - s.points[v];
      mean += std::polar(1.0, 4 * std::atan2(dot(d, e2[v]), dot(d, e1[v])));
    }
    mean /= static_cast<double>(sharp_around[v].size());
    if (std::abs(mean) > 0.7) {
      z[v] = mean / std::abs(mean);
      out.constrained[v] = 1;
    }
  }
  // A corner whose edges disagree is a singular point of the field: it takes no part in the solve (its normal is
  // a compromise between faces, so coupling through it would bend the crosses around it), and gets its
  // neighbours' mean afterwards.
  std::vector<char> excluded(nv, 0);
  for (int v = 0; v < nv; ++v) excluded[v] = f.is_corner[v] && !out.constrained[v];
  edges.erase(std::remove_if(edges.begin(), edges.end(),
                             [&](const TransportEdge& e) { return excluded[e.u] || excluded[e.v]; }),
              edges.end());

  // One problem per connected component.
  UnionFind comp(nv);
  for (const TransportEdge& e : edges) comp.attach(e.u, e.v);
  std::map<int, std::vector<int>> components;
  for (int v = 0; v < nv; ++v) components[comp.find(v)].push_back(v);
  std::vector<int> local(nv, -1);
  for (const auto& [root, verts] : components) {
    if (verts.size() == 1 && excluded[verts[0]]) continue;  // a corner on its own: filled in below
    std::vector<TransportEdge> own;
    for (const TransportEdge& e : edges)
      if (comp.find(e.u) == root) own.push_back(e);
    solve_component(verts, own, out.constrained, local, z, out.unconstrained_components);
  }

  for (int v = 0; v < nv; ++v)
    if (excluded[v]) {
      Complex mean(0, 0);
      for (const auto& [e, w] : weight) {
        const int other = e[0] == v ? e[1] : e[1] == v ? e[0] : -1;
        if (other < 0 || excluded[other]) continue;
        const Vec3 moved = transport(normal[other], normal[v], e1[other]);
        mean += z[other] * std::polar(1.0, 4 * std::atan2(dot(moved, e2[v]), dot(moved, e1[v])));
      }
      z[v] = std::abs(mean) > 0 ? mean : Complex(1, 0);
    }
  out.normal = normal;
  out.d1.resize(nv);
  out.d2.resize(nv);
  for (int v = 0; v < nv; ++v) {
    const double theta = std::arg(z[v]) / 4;
    out.d1[v] = std::cos(theta) * e1[v] + std::sin(theta) * e2[v];
    out.d2[v] = cross(normal[v], out.d1[v]);
  }
  // Smoothness: the mean cross angle to the neighbours, in [0, pi/4], mapped to [1, 0].
  std::vector<double> sum(nv, 0.0);
  std::vector<int> count(nv, 0);
  for (const TransportEdge& e : edges) {
    const Complex zu = std::abs(z[e.u]) > 0 ? z[e.u] / std::abs(z[e.u]) : Complex(1, 0);
    const Complex zv = std::abs(z[e.v]) > 0 ? z[e.v] / std::abs(z[e.v]) : Complex(1, 0);
    const double delta = std::fabs(std::arg(zv * std::conj(e.r * zu))) / 4;
    sum[e.u] += delta, sum[e.v] += delta;
    ++count[e.u], ++count[e.v];
  }
  out.smoothness.resize(nv);
  for (int v = 0; v < nv; ++v)
    out.smoothness[v] = count[v] ? std::clamp(1.0 - sum[v] / count[v] / (pi / 4), 0.0, 1.0) : 1.0;
  return out;
}

}  // namespace hexdom
