// Points hashed on a uniform grid, for "is any kept point near this one" tests without linear scans: the volume point
// insertion and the boundary resampling both ask it, each with its own notion of near.
#pragma once
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "hexdom/geometry.hpp"

namespace hexdom {

class PointGrid {
 public:
  explicit PointGrid(double cell) : cell_(cell) {}
  void add(const Point& p, int id) { cells_[key(cell_of(p))].push_back(id); }
  // Does near(id) hold for some point added within Euclidean distance `radius` of p? (Every such point is visited;
  // others in the same cells may be too.)
  template <class Near>
  bool any(const Point& p, double radius, Near&& near) const {
    // The cells the cube of half-side `radius` around p meets: two or three a side when the radius is a cell.
    const std::array<long, 3> lo = cell_of({p[0] - radius, p[1] - radius, p[2] - radius}),
                              hi = cell_of({p[0] + radius, p[1] + radius, p[2] + radius});
    for (long i = lo[0]; i <= hi[0]; ++i)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long k = lo[2]; k <= hi[2]; ++k) {
          const auto it = cells_.find(key({i, j, k}));
          if (it == cells_.end()) continue;
          for (int id : it->second)
            if (near(id)) return true;
        }
    return false;
  }

 private:
  std::array<long, 3> cell_of(const Point& p) const {
    return {static_cast<long>(std::floor(p[0] / cell_)), static_cast<long>(std::floor(p[1] / cell_)),
            static_cast<long>(std::floor(p[2] / cell_))};
  }
  static std::uint64_t key(const std::array<long, 3>& c) {
    const auto u = [](long x) { return static_cast<std::uint64_t>(x + (1 << 20)) & 0x1FFFFF; };
    return (u(c[0]) << 42) | (u(c[1]) << 21) | u(c[2]);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
};

}  // namespace hexdom
