#include "planner/src/lin_kernighan/kicks.h"

#include <algorithm>
#include <array>
#include <limits>
#include <optional>

namespace romie::planner {

namespace {

// calls f(u, v) for each of the four joins arrangement `a` makes, R's end to R's start
template <class Tour, class F>
void for_each_join(const Tour& tour, const int p[4], const Arrangement& a, F f) {
  const int n = tour.size();
  auto at = [&](int i) { return tour.at(i % n); };
  int from = at(p[0]);
  for (int k = 0; k < 3; ++k) {
    const int seg = a.order[k], first = at(p[seg] + 1), last = at(p[seg + 1]);
    f(from, a.reversed[seg] ? last : first);
    from = a.reversed[seg] ? first : last;
  }
  f(from, at(p[3] + 1));
}

// whether arrangement `a` joins again two nodes whose edge it cuts. When R and every segment
// hold two nodes or more, these are the arrangements that keep a cut edge in place; a one-node
// piece adds some, since turning one node changes nothing
template <class Tour>
bool keeps_a_cut_edge(const Tour& tour, const int p[4], const Arrangement& a) {
  const int n = tour.size();
  bool kept = false;
  for_each_join(tour, p, a, [&](int u, int v) {
    for (int c = 0; c < 4; ++c) {
      const int x = tour.at(p[c]), y = tour.at((p[c] + 1) % n);
      kept |= (u == x && v == y) || (u == y && v == x);
    }
  });
  return kept;
}

}  // namespace

template <class Tour>
void spatial_cuts(const Tour& tour, const std::vector<std::vector<int>>& candidates, std::mt19937_64& rng,
                  int p[4]) {
  int w = static_cast<int>(rng() % static_cast<unsigned>(tour.size()));
  for (int c = 0; c < 4; ++c) {
    p[c] = tour.pos(w);
    const int steps = 1 + static_cast<int>(rng() % 3);
    for (int s = 0; s < steps; ++s) {
      const auto& cl = candidates[w];
      if (!cl.empty()) w = cl[rng() % cl.size()];
    }
  }
  std::sort(p, p + 4);
}

std::vector<std::vector<int>> walk_lists(const Problem& problem, const std::vector<std::vector<int>>& candidates) {
  std::vector<std::vector<int>> lists = candidates;
  if (!problem.has_dummy() || problem.sites() > kDummyFreeWalkMaxSites) return lists;
  const int dummy = problem.sites();
  for (int i = 0; i < problem.sites(); ++i) {
    auto& l = lists[i];
    l.erase(std::remove(l.begin(), l.end(), dummy), l.end());
  }
  return lists;
}

void segment_cuts(int n, std::mt19937_64& rng, int p[4]) {
  const int span = std::max(1, std::min(50, (n - 4) / 3));
  p[0] = static_cast<int>(rng() % static_cast<unsigned>(n - 3 * span - 1));
  for (int c = 1; c < 4; ++c) p[c] = p[c - 1] + 1 + static_cast<int>(rng() % static_cast<unsigned>(span));
}

template <class Tour>
void scatter_double_bridges(const Problem& problem, Tour& tour, std::mt19937_64& rng, int count,
                            std::vector<int>* ends) {
  const int n = tour.size();
  ends->clear();
  if (n < 8) return;
  for (int b = 0; b < count; ++b) {
    int p[4];
    for (int& x : p) x = static_cast<int>(rng() % static_cast<unsigned>(n));
    std::sort(p, p + 4);
    if (!usable_cuts(problem, tour, p)) continue;
    int cut[8];
    cut_ends(tour, p, cut);
    arrange(tour, p, kDoubleBridge);
    ends->insert(ends->end(), cut, cut + 8);
  }
}

template <class Tour>
double arrangement_delta(const Problem& problem, const Tour& tour, const int p[4], const Arrangement& a) {
  const int n = tour.size();
  double delta = 0;
  for_each_join(tour, p, a, [&](int u, int v) { delta += problem.cost(u, v); });
  for (int k = 0; k < 4; ++k) delta -= problem.cost(tour.at(p[k]), tour.at((p[k] + 1) % n));
  return delta;
}

template <class Tour>
bool cuts_tied_edge(const Problem& problem, const Tour& tour, const int p[4]) {
  const int n = tour.size();
  bool fixed = false;
  for (int c = 0; c < 4; ++c) fixed |= problem.is_fixed(tour.at(p[c]), tour.at((p[c] + 1) % n));
  return fixed;
}

template <class Tour>
bool usable_cuts(const Problem& problem, const Tour& tour, const int p[4]) {
  return p[0] != p[1] && p[1] != p[2] && p[2] != p[3] && !cuts_tied_edge(problem, tour, p);
}

template <class Tour>
void cut_ends(const Tour& tour, const int p[4], int ends[8]) {
  const int n = tour.size();
  for (int c = 0; c < 4; ++c) ends[2 * c] = tour.at(p[c]), ends[2 * c + 1] = tour.at((p[c] + 1) % n);
}

std::vector<Arrangement> arrangements_replacing_every_cut() {
  // judged on a sample tour whose R and segments all hold at least two nodes
  std::vector<int> nodes(12);
  for (int i = 0; i < 12; ++i) nodes[i] = i;
  const ArrayTour sample(nodes, false);
  const int p[4] = {1, 4, 6, 10};
  std::vector<Arrangement> all;
  int order[3] = {0, 1, 2};
  do {
    for (int bits = 0; bits < 8; ++bits) {
      Arrangement a{};
      for (int k = 0; k < 3; ++k) a.order[k] = order[k], a.reversed[order[k]] = (bits >> k) & 1;
      if (!keeps_a_cut_edge(sample, p, a)) all.push_back(a);
    }
  } while (std::next_permutation(order, order + 3));
  return all;
}

template <class Tour>
void arrange(Tour& tour, const int p[4], const Arrangement& a) {
  struct Slot {
    int segment, first, last;  // the segment's nodes at the slot's ends, in tour order
    bool reversed;
  };
  Slot slots[3];
  for (int k = 0; k < 3; ++k) slots[k] = {k, tour.at(p[k] + 1), tour.at(p[k + 1]), false};
  auto flip = [&](int i, int j) {  // reverse slots i..j
    tour.reverse_run(slots[i].first, slots[j].last);
    std::reverse(slots + i, slots + j + 1);
    for (int k = i; k <= j; ++k) std::swap(slots[k].first, slots[k].last), slots[k].reversed = !slots[k].reversed;
  };
  for (int i = 0; i < 3; ++i) {
    int j = i;
    while (slots[j].segment != a.order[i]) ++j;
    if (j != i) flip(i, j);
    if (slots[i].reversed != a.reversed[a.order[i]]) flip(i, i);
  }
}

namespace {

// an array to read positions from: the tour itself, or a copy of a two-level list's order
// (which reads at(0) first, so positions agree)
const ArrayTour& as_array(const ArrayTour& tour, std::optional<ArrayTour>&) { return tour; }
const ArrayTour& as_array(const TwoLevelTour& tour, std::optional<ArrayTour>& copy) {
  copy.emplace(tour.nodes(), false);
  return *copy;
}

}  // namespace

std::vector<double> local_scales(const Problem& problem, const std::vector<std::vector<int>>& candidates) {
  std::vector<double> scale(problem.size(), std::numeric_limits<double>::infinity());
  std::vector<double> costs;
  for (int i = 0; i < problem.sites(); ++i) {
    costs.clear();
    for (int j : candidates[i])
      if (j < problem.sites()) costs.push_back(problem.distance(i, j));
    if (costs.size() < 3) continue;
    std::nth_element(costs.begin(), costs.begin() + 2, costs.end());
    scale[i] = costs[2];
  }
  return scale;
}

template <class Tour>
bool long_edge_kick(const Problem& problem, Tour& real, std::mt19937_64& rng,
                    const std::vector<Arrangement>& arrangements, const std::vector<double>& scale, int ends[8],
                    double* delta) {
  std::optional<ArrayTour> copy;
  const ArrayTour& tour = as_array(real, copy);  // every position is read, in the scans below
  const int n = tour.size();
  std::vector<int> positions(n);
  for (int i = 0; i < n; ++i) positions[i] = i;
  auto length = [&](int i) { return problem.cost(tour.at(i), tour.at((i + 1) % n)); };
  int links = 0;
  for (int i = 0; i < n; ++i) {
    const int u = tour.at(i), v = tour.at((i + 1) % n);
    links += length(i) > kLinkSpacings * std::max(scale[u], scale[v]);
  }
  const bool many_links = links > kLongEdgePool;
  const int pool = std::min(n, many_links ? std::min(links, kMaxLinkPool) : kLongEdgePool);
  int first = 0;  // on an open route the dummy's untied edge goes first, the longest after it
  if (problem.has_dummy()) {
    const int d = tour.pos(problem.size() - 1);
    const int free_edge = problem.is_fixed(tour.at(d), tour.at((d + 1) % n)) ? (d + n - 1) % n : d;
    std::swap(positions[0], positions[free_edge]);
    first = 1;
  }
  std::nth_element(positions.begin() + first, positions.begin() + (pool - 1), positions.end(),
                   [&](int a, int b) { return length(a) > length(b); });
  // an edge's midpoint; the dummy has no position, so its edges take their site's
  auto midpoint = [&](int i) {
    int u = tour.at(i), v = tour.at((i + 1) % n);
    if (u >= problem.sites()) u = v;
    if (v >= problem.sites()) v = u;
    return std::array<double, 2>{(problem.x(u) + problem.x(v)) / 2, (problem.y(u) + problem.y(v)) / 2};
  };
  double best = 1e300;
  int p[4];
  const Arrangement* best_arrangement = nullptr;
  for (int draw = 0; draw < 4; ++draw) {
    int q[4];
    if (many_links) {
      // the first cut anywhere in the pool, the other three among the kNearbyLinks pool edges
      // whose midpoints are nearest to its own: links between neighbouring clusters
      std::swap(positions[0], positions[rng() % static_cast<unsigned>(pool)]);
      const auto m0 = midpoint(positions[0]);
      auto away = [&](int i) {
        const auto m = midpoint(i);
        return (m[0] - m0[0]) * (m[0] - m0[0]) + (m[1] - m0[1]) * (m[1] - m0[1]);
      };
      const int near = std::min(kNearbyLinks, pool - 1);
      std::partial_sort(positions.begin() + 1, positions.begin() + 1 + near, positions.begin() + pool,
                        [&](int a, int b) { return away(a) < away(b); });
      for (int c = 1; c < 4; ++c)
        std::swap(positions[c], positions[c + static_cast<int>(rng() % static_cast<unsigned>(near + 1 - c))]);
      std::copy(positions.begin(), positions.begin() + 4, q);
    } else {
      for (int c = 0; c < 4; ++c) {  // four distinct positions of the pool
        std::swap(positions[c], positions[c + static_cast<int>(rng() % static_cast<unsigned>(pool - c))]);
        q[c] = positions[c];
      }
    }
    std::sort(q, q + 4);
    if (cuts_tied_edge(problem, tour, q)) continue;  // only on tiny fields, where the pool is every edge
    for (const auto& a : arrangements) {
      if (keeps_a_cut_edge(tour, q, a)) continue;
      const double d = arrangement_delta(problem, tour, q, a);
      if (d < best) best = d, best_arrangement = &a, std::copy(q, q + 4, p);
    }
  }
  if (!best_arrangement) return false;
  cut_ends(tour, p, ends);
  *delta = best;
  arrange(real, p, *best_arrangement);
  return true;
}

#define ROMIE_KICKS_FOR(Tour)                                                                                 \
  template double arrangement_delta(const Problem&, const Tour&, const int[4], const Arrangement&);          \
  template bool cuts_tied_edge(const Problem&, const Tour&, const int[4]);                                   \
  template bool usable_cuts(const Problem&, const Tour&, const int[4]);                                      \
  template void arrange(Tour&, const int[4], const Arrangement&);                                            \
  template void cut_ends(const Tour&, const int[4], int[8]);                                                 \
  template void spatial_cuts(const Tour&, const std::vector<std::vector<int>>&, std::mt19937_64&, int[4]);   \
  template void scatter_double_bridges(const Problem&, Tour&, std::mt19937_64&, int, std::vector<int>*);     \
  template bool long_edge_kick(const Problem&, Tour&, std::mt19937_64&, const std::vector<Arrangement>&,             \
                               const std::vector<double>&, int[8], double*);
ROMIE_KICKS_FOR(ArrayTour)
ROMIE_KICKS_FOR(TwoLevelTour)
#undef ROMIE_KICKS_FOR

}  // namespace romie::planner
