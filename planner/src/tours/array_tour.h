// A closed tour as an array of nodes plus each node's position, with 2-opt moves that reverse
// the shorter side and a journal that undoes them (the representation Johnson & McGeoch use
// for LK on instances of this size).
#pragma once

#include <cstddef>
#include <vector>

namespace romie::planner {

class ArrayTour {
 public:
  // `journal`: record changes for undo (searches that never revert pass false)
  explicit ArrayTour(const std::vector<int>& tour, bool journal = true)
      : tour_(tour), pos_(tour.size()), journaling_(journal) {
    for (int k = 0; k < size(); ++k) pos_[tour_[k]] = k;
  }

  int size() const { return static_cast<int>(tour_.size()); }
  int at(int p) const { return tour_[p]; }
  int pos(int c) const { return pos_[c]; }
  int next(int c) const { const int p = pos_[c] + 1; return tour_[p == size() ? 0 : p]; }
  int prev(int c) const { const int p = pos_[c]; return tour_[p == 0 ? size() - 1 : p - 1]; }
  const std::vector<int>& nodes() const { return tour_; }
  // whether b lies on the forward run from a to c, both ends included
  bool between(int a, int b, int c) const {
    const int pa = pos_[a], pb = pos_[b], pc = pos_[c];
    return pa <= pc ? pa <= pb && pb <= pc : pb >= pa || pb <= pc;
  }

  // replace edges (a, next a) and (c, next c) with (a, c) and (next a, next c)
  void two_opt_move(int a, int c) {
    const int b = next(a), d = next(c);
    const int n = size();
    const int inner = (pos_[c] - pos_[b] + n) % n + 1;
    if (2 * inner <= n) reverse(pos_[b], pos_[c]);
    else reverse(pos_[d], pos_[a]);
  }

  // reverse the cyclic run of nodes from `first` forward to `last`, exactly that run
  void reverse_run(int first, int last) { reverse(pos_[first], pos_[last]); }

  // exchange the positions of two nodes
  void swap_nodes(int u, int v) {
    if (journaling_) journal_.push_back({Op::Swap, u, v});
    const int pu = pos_[u], pv = pos_[v];
    tour_[pu] = v, pos_[v] = pu;
    tour_[pv] = u, pos_[u] = pv;
  }

  // the journal records every change since the last clear_journal(), so undo_journal() can
  // revert them all and undo_to() the ones after a mark
  void clear_journal() { journal_.clear(); }
  void undo_journal() {
    const bool was = journaling_;
    journaling_ = false;
    for (auto it = journal_.rbegin(); it != journal_.rend(); ++it) {
      apply_inverse(*it);
    }
    journal_.clear();
    journaling_ = was;
  }
  // marks the journal length, and rolls back to a mark (for tentative moves inside a search)
  size_t mark() const { return journal_.size(); }
  void undo_to(size_t mark) {
    const bool was = journaling_;
    journaling_ = false;
    while (journal_.size() > mark) {
      const Op op = journal_.back();
      journal_.pop_back();
      apply_inverse(op);
    }
    journaling_ = was;
  }

 private:
  struct Op {
    enum Kind { Reverse, Swap } kind;
    int a, b;
  };

  void apply_inverse(const Op& op) {
    if (op.kind == Op::Reverse) reverse(op.a, op.b);
    else swap_nodes(op.a, op.b);
  }

  // reverse the cyclic run of positions i, i+1, ..., j
  void reverse(int i, int j) {
    if (journaling_) journal_.push_back({Op::Reverse, i, j});
    if (i <= j) {  // the run does not wrap: a plain two-ended loop (8-10 % of ILK's time on ity_1000)
      for (; i < j; ++i, --j) swap_positions(i, j);
      return;
    }
    const int n = size();
    const int len = (j - i + n) % n + 1;
    for (int k = 0; k < len / 2; ++k) {
      swap_positions(i, j);
      if (++i == n) i = 0;
      if (--j < 0) j = n - 1;
    }
  }

  void swap_positions(int i, int j) {
    const int c1 = tour_[i], c2 = tour_[j];
    tour_[i] = c2, pos_[c2] = i;
    tour_[j] = c1, pos_[c1] = j;
  }

  std::vector<int> tour_;
  std::vector<int> pos_;
  std::vector<Op> journal_;
  bool journaling_;
};

}  // namespace romie::planner
