// The insertion queue of the 3D point insertion and of the boundary's 2D insertion (one, so that both orders are
// the same): the smoothest point first (the paper's order), ties to the older point or, with a seed, to a hash of
// (seed, index) — another order, as deterministic; or first in, first out (the frontal baseline).
#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <queue>
#include <vector>

#include "hexdom/point_insertion.hpp"

namespace hexdom {

class InsertionQueue {
 public:
  InsertionQueue(Insertion mode, std::uint64_t seed) : mode_(mode), seed_(seed) {}

  void push(int id, double smoothness) {
    if (mode_ == Insertion::smooth)
      heap_.push({smoothness, tie(id), id});
    else
      fifo_.push_back(id);
  }
  int pop() {
    int id;
    if (mode_ == Insertion::smooth)
      id = heap_.top().id, heap_.pop();
    else
      id = fifo_.front(), fifo_.pop_front();
    return id;
  }
  bool empty() const { return heap_.empty() && fifo_.empty(); }
  std::size_t size() const { return heap_.size() + fifo_.size(); }

 private:
  struct Entry {
    double smoothness;
    std::uint64_t tie;
    int id;
  };
  struct Later {  // a pops after b
    bool operator()(const Entry& a, const Entry& b) const {
      return a.smoothness < b.smoothness ||
             (a.smoothness == b.smoothness && (a.tie > b.tie || (a.tie == b.tie && a.id > b.id)));
    }
  };
  std::uint64_t tie(int id) const {
    if (seed_ == 0) return static_cast<std::uint64_t>(id);
    std::uint64_t z = seed_ + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(id) + 1);  // splitmix64
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  Insertion mode_;
  std::uint64_t seed_;
  std::priority_queue<Entry, std::vector<Entry>, Later> heap_;
  std::deque<int> fifo_;
};

}  // namespace hexdom
