// The local-search neighbourhood the metaheuristics share, as OR-Tools' routing search uses for a
// TSP: 2-opt, relocate (Or-opt: a segment of 1-3 nodes moved, straight or reversed) and exchange
// (two nodes swap places), each restricted to candidate neighbours. Deltas are evaluated with any
// edge-cost functor, so guided local search can search on penalised costs.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "planner/problem.h"
#include "planner/src/tours/array_tour.h"

namespace romie::planner {

struct Move {
  enum Kind { TwoOpt, Relocate, Exchange } kind;
  int a, b;            // TwoOpt: edges (a, next a), (b, next b). Relocate: segment start a, target edge (b, next b). Exchange: nodes a, b
  int len = 1;         // Relocate: segment length
  bool straight = true;  // Relocate: segment keeps its direction
};

// the (up to) four edges a move removes and adds, as node pairs; count says how many
struct MoveEdges {
  int removed[4][2];
  int added[4][2];
  int count = 0;
};

// edges removed and added by `m` on `tour`; count 0 when the move is degenerate
MoveEdges move_edges(const ArrayTour& tour, const Move& m);

// applies a move built by for_each_move on the same tour
void apply_move(ArrayTour& tour, const Move& m);

// change of total cost, or +inf if the move is degenerate or removes a tied edge
template <class Cost>
double move_delta(const Problem& problem, const ArrayTour& tour, const Move& m, Cost&& cost) {
  const MoveEdges e = move_edges(tour, m);
  if (e.count == 0) return std::numeric_limits<double>::infinity();
  double d = 0;
  for (int k = 0; k < e.count; ++k) {
    if (problem.is_fixed(e.removed[k][0], e.removed[k][1])) return std::numeric_limits<double>::infinity();
    d += cost(e.added[k][0], e.added[k][1]) - cost(e.removed[k][0], e.removed[k][1]);
  }
  return d;
}

// calls visit(move) for every neighbourhood move anchored at node v
template <class Visit>
void for_each_move(const ArrayTour& tour, const std::vector<std::vector<int>>& candidates, int v, Visit&& visit) {
  for (int c : candidates[v]) {
    visit(Move{Move::TwoOpt, v, c});
    visit(Move{Move::TwoOpt, tour.prev(v), tour.prev(c)});
    for (int len = 1; len <= 3; ++len) {
      visit(Move{Move::Relocate, v, c, len, true});
      visit(Move{Move::Relocate, v, tour.prev(c), len, true});
      if (len > 1) {
        visit(Move{Move::Relocate, v, c, len, false});
        visit(Move{Move::Relocate, v, tour.prev(c), len, false});
      }
    }
    visit(Move{Move::Exchange, v, c});
  }
}

// first-improvement descent with don't-look bits on `cost`, from the queued nodes to a local
// optimum; returns the number of moves made
class Descent {
 public:
  Descent(const Problem& problem, const std::vector<std::vector<int>>& candidates)
      : problem_(problem), candidates_(candidates), queued_(problem.size(), 0) {}
  void activate(int v) {
    if (!queued_[v]) queued_[v] = 1, queue_.push_back(v);
  }
  void activate_all() {
    for (int v = 0; v < problem_.size(); ++v) activate(v);
  }
  template <class Cost>
  long run(ArrayTour& tour, Cost&& cost) {
    // a move must gain more than the rounding of its four or six costs: with sites 1e8 m out an
    // absolute 1e-9 let a move and its reverse both look improving, and the descent never ended
    double scale = 0;
    for (int k = 0; k < tour.size(); ++k) scale += std::abs(cost(tour.at(k), tour.next(tour.at(k))));
    const double gain = std::max(1e-9, 1e-12 * scale);
    long moves = 0;
    for (size_t head = 0; head < queue_.size(); ++head) {
      const int v = queue_[head];
      queued_[v] = 0;
      bool improved = false;
      for_each_move(tour, candidates_, v, [&](const Move& m) {
        if (improved) return;
        if (move_delta(problem_, tour, m, cost) < -gain) {
          const MoveEdges e = move_edges(tour, m);
          apply_move(tour, m);
          for (int k = 0; k < e.count; ++k) activate(e.removed[k][0]), activate(e.removed[k][1]);
          improved = true;
        }
      });
      if (improved) ++moves, activate(v);
      if (head > 8192 && head * 2 > queue_.size()) {
        queue_.erase(queue_.begin(), queue_.begin() + static_cast<long>(head) + 1);
        head = static_cast<size_t>(-1);
      }
    }
    queue_.clear();
    return moves;
  }

 private:
  const Problem& problem_;
  const std::vector<std::vector<int>>& candidates_;
  std::vector<char> queued_;
  std::vector<int> queue_;
};

}  // namespace romie::planner
