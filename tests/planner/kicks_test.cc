#include "planner/src/lin_kernighan/kicks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "planner/sites.h"
#include "planner/src/construction/construction.h"
#include "planner/src/solve_context.h"
#include "planner/src/tours/neighbours.h"
#include "test_sites.h"
#include "test_tours.h"

namespace romie::planner {
namespace {

// the tour that arrangement `a` of the segments cut after positions p should give, built plainly
std::vector<int> rearranged(const std::vector<int>& tour, const int p[4], const Arrangement& a) {
  std::vector<int> out(tour.begin(), tour.begin() + p[0] + 1);
  for (int k = 0; k < 3; ++k) {
    const int s = a.order[k];
    std::vector<int> seg(tour.begin() + p[s] + 1, tour.begin() + p[s + 1] + 1);
    if (a.reversed[s]) std::reverse(seg.begin(), seg.end());
    out.insert(out.end(), seg.begin(), seg.end());
  }
  out.insert(out.end(), tour.begin() + p[3] + 1, tour.end());
  return out;
}

TEST(Kicks, ArrangementsAreExactlyThoseReplacingEveryCutEdge) {
  std::vector<int> tour(12);
  for (int i = 0; i < 12; ++i) tour[i] = i;
  const int p[4] = {1, 4, 6, 10};
  std::set<std::vector<int>> expected;  // by brute force over all 48 orders and orientations
  int order[3] = {0, 1, 2};
  do {
    for (int bits = 0; bits < 8; ++bits) {
      Arrangement a{};
      for (int k = 0; k < 3; ++k) a.order[k] = order[k], a.reversed[k] = (bits >> k) & 1;
      const auto t = rearranged(tour, p, a);
      const auto new_edges = testing::edge_set(t);
      bool kept = false;
      for (int c = 0; c < 4; ++c) kept |= new_edges.count({p[c], (p[c] + 1) % 12}) > 0;
      if (!kept) expected.insert(t);
    }
  } while (std::next_permutation(order, order + 3));
  std::set<std::vector<int>> listed;
  for (const auto& a : arrangements_replacing_every_cut()) listed.insert(rearranged(tour, p, a));
  EXPECT_EQ(listed, expected);
  EXPECT_EQ(arrangements_replacing_every_cut().size(), 25u);
  EXPECT_EQ(listed.count(rearranged(tour, p, kDoubleBridge)), 1u);
}

// the tour read forward from its first node in `start`
template <class Tour>
std::vector<int> read_from_start(const Tour& tour, const std::vector<int>& start) {
  std::vector<int> order;
  for (int k = 0, c = start[0]; k < tour.size(); ++k, c = tour.next(c)) order.push_back(c);
  return order;
}

// on an array (the second argument keeps its journal) and on a two-level list of segments of 3
// nodes (whose positions count from its first segment, which reversals move)
template <class Tour>
void expect_arrangements_made_at_their_cost(int segment_size) {
  const SiteSet sites = testing::random_planar(40, 3);
  const Problem problem(sites, ProblemSpec{});
  const std::vector<int> start = path_cheapest_arc(problem);
  std::mt19937_64 rng(5);
  for (const auto& a : arrangements_replacing_every_cut()) {
    for (int draw = 0; draw < 5; ++draw) {
      int p[4];
      segment_cuts(problem.size(), rng, p);
      if (p[0] == p[1] || p[1] == p[2] || p[2] == p[3]) continue;
      Tour tour(start, segment_size);
      const double delta = arrangement_delta(problem, tour, p, a);
      arrange(tour, p, a);
      EXPECT_EQ(read_from_start(tour, start), rearranged(start, p, a));
      EXPECT_NEAR(problem.tour_cost(tour.nodes()) - problem.tour_cost(start), delta, 1e-6);
      tour.undo_journal();
      EXPECT_EQ(read_from_start(tour, start), start);
    }
  }
}

TEST(Kicks, ArrangeMakesTheArrangementAtItsCostAndUndoes) {
  expect_arrangements_made_at_their_cost<ArrayTour>(true);
  expect_arrangements_made_at_their_cost<TwoLevelTour>(3);
}

// `start` after one long-edge kick, which must be made and cost what it reports; `ends` gets
// the cut ends (zeros if no kick was made)
template <class Tour>
Tour long_edge_kicked(const Problem& problem, const std::vector<int>& start, int segment_size, std::mt19937_64& rng,
                      const std::vector<double>& scale, int ends[8]) {
  Tour tour(start, segment_size);
  std::fill(ends, ends + 8, 0);
  double delta = 0;
  EXPECT_TRUE(long_edge_kick(problem, tour, rng, arrangements_replacing_every_cut(), scale, ends, &delta));
  EXPECT_NEAR(problem.tour_cost(tour.nodes()) - problem.tour_cost(start), delta, 1e-6);
  return tour;
}

// as above, on segments of 5 nodes
template <class Tour>
void expect_long_edge_kicks(int segment_size) {
  const SiteSet sites = testing::random_planar(200, 8);
  for (Objective objective : {Objective::Closed, Objective::Open}) {
    ProblemSpec spec;
    spec.objective = objective;
    const Problem problem(sites, spec);
    const std::vector<int> start = path_cheapest_arc(problem);
    const int n = problem.size();
    std::vector<double> lengths;
    for (int i = 0; i < n; ++i) lengths.push_back(problem.cost(start[i], start[(i + 1) % n]));
    std::sort(lengths.rbegin(), lengths.rend());
    const double twelfth = lengths[11];
    const std::vector<double> scale(n, 1e300);
    std::mt19937_64 rng(9);
    int free_end_cuts = 0;
    for (int kick = 0; kick < 40; ++kick) {
      int ends[8];
      const Tour tour = long_edge_kicked<Tour>(problem, start, segment_size, rng, scale, ends);
      const auto before = testing::edge_set(start), after = testing::edge_set(tour.nodes());
      for (int c = 0; c < 4; ++c) {
        const int u = ends[2 * c], v = ends[2 * c + 1];
        EXPECT_EQ(before.count({std::min(u, v), std::max(u, v)}), 1u);
        EXPECT_EQ(after.count({std::min(u, v), std::max(u, v)}), 0u);
        const bool free_end = problem.has_dummy() && std::max(u, v) == n - 1;
        free_end_cuts += free_end;
        if (!free_end) {
          EXPECT_GE(problem.cost(u, v), twelfth);
        }
      }
    }
    if (objective == Objective::Open) {
      EXPECT_GT(free_end_cuts, 0);
    }
  }
}

TEST(Kicks, LongEdgeKickCutsLongEdgesAndTheFreeEnd) {
  expect_long_edge_kicks<ArrayTour>(true);
  expect_long_edge_kicks<TwoLevelTour>(5);
}

// spatial cuts walk the candidate lists without an open route's dummy up to 1000 sites (it is
// every site's candidate and has no place); above that, and on closed tours, the lists as given
TEST(Kicks, WalksSkipAnOpenRoutesDummyUpTo1000Sites) {
  for (int n : {300, 1200}) {
    for (Objective objective : {Objective::Closed, Objective::Open}) {
      ProblemSpec spec;
      spec.objective = objective;
      const Problem p(testing::random_planar(n, 4), spec);
      SolveContext c(p);
      const auto& candidates = c.alpha_candidates();
      const auto walk = walk_lists(p, candidates);
      ASSERT_EQ(walk.size(), candidates.size());
      const bool skips = objective == Objective::Open && n <= kDummyFreeWalkMaxSites;
      for (int i = 0; i < p.size(); ++i) {
        std::vector<int> expected = candidates[i];
        if (objective == Objective::Open && i < p.sites()) {
          EXPECT_NE(std::find(expected.begin(), expected.end(), p.sites()), expected.end()) << i;
          if (skips) expected.erase(std::find(expected.begin(), expected.end(), p.sites()));
        }
        EXPECT_EQ(walk[i], expected) << n << " " << to_string(objective) << " node " << i;
      }
    }
  }
}

// 40 tight clusters: the tour has more links between clusters than the usual pool of 12, and
// each draw cuts links of neighbouring clusters (one of them, and three of the 6 nearest to it)
template <class Tour>
void expect_nearby_link_kicks(int segment_size) {
  const SiteSet sites = load_sites(std::string(ROMIE_DATA_DIR) + "/fields/clustered_1500_40.csv");
  for (Objective objective : {Objective::Closed, Objective::Open}) {
    ProblemSpec spec;
    spec.objective = objective;
    const Problem problem(sites, spec);
    const std::vector<int> start = path_cheapest_arc(problem);
    const std::vector<double> scale = local_scales(problem, nearest_neighbours(problem, 5));
    const int n = problem.size();
    auto key = [](int u, int v) { return std::make_pair(std::min(u, v), std::max(u, v)); };
    std::vector<std::pair<double, std::pair<int, int>>> edges;
    int links = 0;
    for (int i = 0; i < n; ++i) {
      const int u = start[i], v = start[(i + 1) % n];
      edges.push_back({problem.cost(u, v), key(u, v)});
      links += problem.cost(u, v) > kLinkSpacings * std::max(scale[u], scale[v]);
    }
    ASSERT_GT(links, kLongEdgePool) << "the field should have more links than the usual pool";
    std::sort(edges.rbegin(), edges.rend());
    const int pool = std::min(links, kMaxLinkPool);
    std::map<std::pair<int, int>, std::array<double, 2>> middle;  // the pool's edges, free end included
    auto add = [&](std::pair<int, int> e) {
      const int u = e.first, v = e.second < problem.sites() ? e.second : e.first;
      middle[e] = {(problem.x(u) + problem.x(v)) / 2, (problem.y(u) + problem.y(v)) / 2};
    };
    for (int i = 0; i < pool; ++i) add(edges[i].second);
    if (problem.has_dummy())
      for (const auto& e : edges)
        if (e.second.second == n - 1 && !problem.is_fixed(e.second.first, e.second.second)) add(e.second);
    std::mt19937_64 rng(3);
    for (int kick = 0; kick < 30; ++kick) {
      int ends[8];
      long_edge_kicked<Tour>(problem, start, segment_size, rng, scale, ends);
      std::vector<std::pair<int, int>> cut;
      for (int c = 0; c < 4; ++c) cut.push_back(key(ends[2 * c], ends[2 * c + 1]));
      for (const auto& e : cut) ASSERT_EQ(middle.count(e), 1u) << "a cut outside the pool";
      // some cut has the other three among the kNearbyLinks pool edges nearest to it
      bool nearby = false;
      for (const auto& c : cut) {
        std::vector<std::pair<double, std::pair<int, int>>> by_distance;
        for (const auto& [e, m] : middle)
          if (e != c) by_distance.push_back({std::hypot(m[0] - middle[c][0], m[1] - middle[c][1]), e});
        std::sort(by_distance.begin(), by_distance.end());
        int among = 0;
        for (int k = 0; k < kNearbyLinks; ++k)
          among += std::count(cut.begin(), cut.end(), by_distance[k].second) > 0;
        nearby = nearby || among == 3;
      }
      EXPECT_TRUE(nearby) << "kick " << kick << ", " << to_string(objective);
    }
  }
}

TEST(Kicks, LongEdgeKickCutsNeighbouringLinksWhereClustersAreMany) {
  expect_nearby_link_kicks<ArrayTour>(true);
  expect_nearby_link_kicks<TwoLevelTour>(5);
}

// scattered double bridges reach across the whole tour, change it only at the ends they report,
// never cut an open route's tie, and depend on the seed alone
TEST(Kicks, ScatteredDoubleBridgesChangeTheTourOnlyAtTheirEnds) {
  const SiteSet sites = testing::random_planar(400, 4);
  for (Objective objective : {Objective::Closed, Objective::Open}) {
    ProblemSpec spec;
    spec.objective = objective;
    const Problem problem(sites, spec);
    const std::vector<int> start = path_cheapest_arc(problem);
    auto scattered = [&](std::uint64_t seed, std::vector<int>* ends) {
      ArrayTour tour(start);
      std::mt19937_64 rng(seed);
      scatter_double_bridges(problem, tour, rng, 16, ends);
      return tour.nodes();
    };
    std::vector<int> ends, again;
    const std::vector<int> t = scattered(3, &ends);
    ASSERT_TRUE(is_valid_tour(problem, t));
    EXPECT_EQ(scattered(3, &again), t);
    EXPECT_NE(scattered(4, &again), t);
    EXPECT_GE(ends.size(), 8u * 12);  // a draw that hits the tie or repeats a cut is skipped
    const std::set<int> at(ends.begin(), ends.end());
    const auto before = testing::edge_set(start), after = testing::edge_set(t);
    int changed = 0;
    for (const auto& e : after)
      if (!before.count(e)) {
        ++changed;
        EXPECT_TRUE(at.count(e.first) && at.count(e.second));
      }
    EXPECT_GE(changed, 16);
    if (problem.fixed_a() >= 0) {
      EXPECT_TRUE(after.count({std::min(problem.fixed_a(), problem.fixed_b()), std::max(problem.fixed_a(), problem.fixed_b())}));
    }
    // the cut positions span the tour: some bridge moves a stretch more than a quarter of it away
    const int n = problem.size();
    std::vector<int> pos(n);
    for (int i = 0; i < n; ++i) pos[t[i]] = i;
    int far = 0;
    for (int i = 0; i < n; ++i) {
      const int d = std::abs(pos[start[i]] - i);
      far += std::min(d, n - d) > n / 4;
    }
    EXPECT_GT(far, 0);
  }
}

}  // namespace
}  // namespace romie::planner
