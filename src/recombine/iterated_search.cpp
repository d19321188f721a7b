// Maximum independent set by iterated local search (Andrade, Resende & Werneck, "Fast local search for the maximum
// independent set problem", J. Heuristics 2012): from a maximal set, repeatedly force a random outside candidate in
// (its chosen neighbours out), refill, run (1,2)-swaps around the change, and keep the result unless the set got
// smaller, or lighter at the same size. Plateau moves are kept: they carry the search across equal sets to where a
// swap gains; the weight keeps them from trading good hexes for poor ones.
#include <algorithm>
#include <cstdint>

#include "internal.hpp"

namespace hexdom::recombination {

namespace {

// SplitMix64: a fixed sequence for a fixed seed on every platform (the standard distributions are not).
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
};

// A candidate with more chosen neighbours than this is not forced in: the set would lose them all for one, and the
// round is undone in most cases (forcing any candidate in, as ARW do, took 18 times as long on the paper's case for
// three more hexes).
constexpr int max_tight = 2;

class Search {
 public:
  Search(const Conflicts& g, const std::vector<double>& weight, std::vector<char>& chosen,
         const std::vector<char>& forbidden, std::vector<int> tight)
      : g_(g), weight_(weight), chosen_(chosen), forbidden_(forbidden), tight_(std::move(tight)), at_(g) {
    for (int v = 0; v < static_cast<int>(g.size()); ++v)
      if (chosen_[v]) at_.add(v), ++size_, total_ += weight_[v];
    if (tight_.size() != g.size()) tight_ = chosen_conflict_counts(g, at_);
  }
  std::size_t size() const { return size_; }

  // One round: force `v` in, repair, improve; undone when the set ends smaller or lighter. Returns the gain (>= 0).
  std::size_t perturb(int v) {
    if (chosen_[v] || forbidden_[v] || tight_[v] > max_tight) return 0;
    const std::size_t before = size_;
    const double weight_before = total_;
    log_.clear();
    conflicts_with_chosen(v, hits_);
    const std::vector<int> out = hits_;
    for (int x : out) set(x, false);
    set(v, true);
    for (int x : out) take_free_neighbours(x);
    improve();
    if (size_ > before || (size_ == before && total_ >= weight_before)) return size_ - before;
    for (auto it = log_.rbegin(); it != log_.rend(); ++it) set(it->first, !it->second, false);
    return 0;
  }

  // (1,2)-swaps until none is left among the candidates whose count of chosen neighbours fell to one.
  void improve() {
    while (!dirty_.empty()) {
      const int y = dirty_.back();
      dirty_.pop_back();
      if (chosen_[y] || forbidden_[y] || tight_[y] != 1) continue;
      conflicts_with_chosen(y, hits_);
      if (hits_.size() != 1) continue;
      const int x = hits_[0];
      free1_.clear();
      for (int z : recent_.of(x))
        if (!chosen_[z] && !forbidden_[z] && tight_[z] == 1 && z != y) free1_.push_back(z);
      for (int z : free1_)
        if (!g_.conflict(y, z)) {
          set(x, false);
          set(y, true);
          set(z, true);
          take_free_neighbours(x);
          break;
        }
    }
  }

 private:
  void conflicts_with_chosen(int v, std::vector<int>& out) { at_.conflicts_of(v, scratch_, out); }
  void set(int v, bool on, bool logged = true) {
    chosen_[v] = on;
    on ? (at_.add(v), ++size_, total_ += weight_[v]) : (at_.remove(v), --size_, total_ -= weight_[v]);
    if (logged) log_.emplace_back(v, on);
    for (int u : recent_.of(v)) {
      tight_[u] += on ? 1 : -1;
      if (logged && tight_[u] == 1) dirty_.push_back(u);
    }
  }
  // The neighbours of a candidate just left out that have no chosen neighbour now: taken, in index order.
  void take_free_neighbours(int x) {
    around_ = recent_.of(x);  // a copy: set() asks for other lists
    for (int u : around_)
      if (!chosen_[u] && !forbidden_[u] && tight_[u] == 0) set(u, true);
  }

  const Conflicts& g_;
  const std::vector<double>& weight_;
  std::vector<char>& chosen_;
  const std::vector<char>& forbidden_;
  std::vector<int> tight_;  // chosen neighbours of each candidate
  ChosenAt at_;
  RecentNeighbours recent_{g_};
  std::vector<std::pair<int, bool>> log_;  // this round's changes, to undo it
  std::vector<int> dirty_, hits_, free1_, around_;
  Conflicts::Scratch scratch_;
  std::size_t size_ = 0;
  double total_ = 0;
};

}  // namespace

std::size_t improve_by_iterated_search(const Conflicts& g, const std::vector<double>& weight, std::vector<char>& chosen,
                                       const std::vector<char>& forbidden, std::size_t rounds, std::uint64_t seed,
                                       std::vector<int> tight) {
  if (rounds == 0 || g.size() == 0) return 0;
  Search s(g, weight, chosen, forbidden, std::move(tight));
  const std::size_t start = s.size();
  Random random{seed};
  for (std::size_t r = 0; r < rounds; ++r) s.perturb(static_cast<int>(random.below(g.size())));
  return s.size() - start;
}

}  // namespace hexdom::recombination
