// Behaviour of every registered solver, checked against Held-Karp (EXACT) on small instances.
#include <set>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <tuple>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "planner/plan.h"
#include "planner/problem.h"
#include "planner/sites.h"
#include "planner/src/bounds/exact.h"
#include "planner/src/construction/construction.h"
#include "planner/src/learning/exploration.h"
#include "planner/src/learning/q_learning.h"
#include "planner/src/lin_kernighan/lin_kernighan.h"
#include "planner/src/solve_context.h"
#include "test_sites.h"

namespace romie::planner {
namespace {

PlanRequest request(const std::string& solver, Objective objective, int start = 0, int end = -1) {
  PlanRequest r;
  r.solver = solver;
  r.spec.objective = objective;
  r.spec.metric = Metric::Geodesic;
  r.spec.start = start;
  r.spec.end = objective == Objective::Path ? end : -1;
  return r;
}

void expect_valid(const PlanResult& r, int n, int start, int end) {
  std::vector<int> sorted = r.order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  EXPECT_EQ(sorted, all) << r.solver << " does not visit every site once";
  ASSERT_FALSE(r.order.empty());
  EXPECT_EQ(r.order.front(), start) << r.solver;
  if (end >= 0) {
    EXPECT_EQ(r.order.back(), end) << r.solver;
  }
}

// the length of a site order, by brute force over all orders (n <= 9)
double brute_force(const Problem& p) {
  std::vector<int> inner;
  for (int v = 0; v < p.sites(); ++v)
    if (v != p.start() && v != p.end()) inner.push_back(v);
  double best = 1e300;
  do {
    std::vector<int> order{p.start()};
    order.insert(order.end(), inner.begin(), inner.end());
    if (p.end() >= 0) order.push_back(p.end());
    best = std::min(best, p.route_length(order));
  } while (std::next_permutation(inner.begin(), inner.end()));
  return best;
}

struct Case {
  Objective objective;
  int start, end;
};
const Case kCases[] = {{Objective::Closed, 0, -1}, {Objective::Open, 3, -1}, {Objective::Path, 2, 9}};

class EverySolver : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySolver, ReturnsAValidRouteNoShorterThanTheOptimum) {
  for (unsigned seed : {1u, 2u}) {
    const SiteSet sites = seed == 1 ? testing::random_geographic(14, seed) : testing::random_planar(14, seed);
    for (const Case& c : kCases) {
      const PlanResult exact = plan(sites, request("EXACT", c.objective, c.start, c.end));
      const PlanResult r = plan(sites, request(GetParam(), c.objective, c.start, c.end));
      expect_valid(r, 14, c.start, c.end);
      EXPECT_GE(r.length, exact.length * (1 - 1e-9)) << GetParam() << " beats the optimum";
      ASSERT_TRUE(r.lower_bound.has_value());
      EXPECT_LE(*r.lower_bound, exact.length * (1 + 1e-9)) << "bound above the optimum";
      EXPECT_EQ(r.objective, c.objective);
    }
  }
}

TEST_P(EverySolver, IsDeterministicForASeed) {
  const SiteSet sites = testing::random_planar(40, 7);
  PlanRequest a = request(GetParam(), Objective::Open, 5);
  a.options.seed = 42;
  a.lower_bound = false;
  if (GetParam() == "EXACT") return;  // 40 sites is beyond it
  EXPECT_EQ(plan(sites, a).order, plan(sites, a).order);
}

std::vector<std::string> all_solver_names() {
  std::vector<std::string> names;
  for (const auto& s : solvers()) names.push_back(s.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Registry, EverySolver, ::testing::ValuesIn(all_solver_names()),
                         [](const auto& info) { return info.param; });

TEST(Exact, EqualsBruteForceForEveryObjective) {
  for (unsigned seed : {3u, 4u, 5u}) {
    const SiteSet sites = testing::random_planar(8, seed);
    for (const Case& c : {Case{Objective::Closed, 0, -1}, Case{Objective::Open, 4, -1}, Case{Objective::Path, 1, 6}}) {
      ProblemSpec spec{c.objective, Metric::Planar, c.start, c.end};
      const Problem p(sites, spec);
      const PlanResult r = plan(sites, request("EXACT", c.objective, c.start, c.end));
      EXPECT_NEAR(r.length, brute_force(p), 1e-9);
      EXPECT_TRUE(r.proven_optimal);
    }
  }
}

TEST(Exact, RefusesWhatItCannotHold) {
  const SiteSet sites = testing::random_planar(exact_max_sites(Objective::Closed) + 1, 1);
  EXPECT_THROW(plan(sites, request("EXACT", Objective::Closed)), InputError);
}

TEST(DefaultSolver, FindsTheOptimumOfSmallSets) {
  for (unsigned seed = 10; seed < 16; ++seed) {
    const int n = 15 + static_cast<int>(seed % 6);
    const SiteSet sites = testing::random_planar(n, seed);
    for (const Case& c : {Case{Objective::Closed, 0, -1}, Case{Objective::Open, 1, -1}, Case{Objective::Path, 0, 7}}) {
      const double opt = plan(sites, request("EXACT", c.objective, c.start, c.end)).length;
      const PlanResult r = plan(sites, request("", c.objective, c.start, c.end));
      EXPECT_EQ(r.solver, "ITERATED_LIN_KERNIGHAN");
      EXPECT_NEAR(r.length, opt, 1e-6 * opt) << "seed " << seed << " objective " << to_string(c.objective);
    }
  }
}

// the status says what ended a solve: the solver's own budget, or its time limit (not a guess from
// the elapsed time: a run that ends on its budget just after the limit still completed)
TEST(SolveStatus, SaysWhetherTheTimeLimitOrTheBudgetEndedTheSolve) {
  const SiteSet sites = testing::random_planar(60, 3);
  for (const char* name : {"GUIDED_LOCAL_SEARCH", "SIMULATED_ANNEALING", "TABU_SEARCH", "Q_LEARNING"}) {
    PlanRequest cut = request(name, Objective::Closed);
    cut.lower_bound = false;
    cut.options.time_limit_s = 1e-9;
    EXPECT_EQ(plan(sites, cut).status, SolveStatus::TimeLimit) << name;
    PlanRequest whole = cut;
    whole.options.time_limit_s = 600;
    whole.options.effort = 40;
    EXPECT_EQ(plan(sites, whole).status, SolveStatus::Completed) << name;
  }
  PlanRequest construction = request("SAVINGS", Objective::Closed);
  construction.lower_bound = false;
  construction.options.time_limit_s = 1e-9;  // constructions take no time limit
  EXPECT_EQ(plan(sites, construction).status, SolveStatus::Completed);
  EXPECT_EQ(plan(testing::random_planar(9, 3), request("", Objective::Closed)).status, SolveStatus::Optimal);  // exact below 13 sites
  EXPECT_STREQ(to_string(SolveStatus::TimeLimit), "time_limit");
}

// a time limit caps the default solver's whole run, its ascent included: with none left it
// still answers, from its start tour's local optimum, and says so
TEST(DefaultSolver, KeepsToItsTimeLimitAscentIncluded) {
  const SiteSet sites = testing::random_planar(300, 7);
  PlanRequest limited = request("", Objective::Closed);
  limited.options.time_limit_s = 0;
  const PlanResult r = plan(sites, limited);
  expect_valid(r, 300, 0, -1);
  EXPECT_EQ(r.iterations, 0) << "no kick fits in no time";
  EXPECT_TRUE(r.hit_time_limit());
  EXPECT_EQ(r.status, SolveStatus::TimeLimit);
  EXPECT_LE(*r.lower_bound, r.length);
  const PlanResult unlimited = plan(sites, request("", Objective::Closed));
  EXPECT_GT(unlimited.iterations, 0);
  EXPECT_FALSE(unlimited.hit_time_limit());
  EXPECT_NE(unlimited.status, SolveStatus::TimeLimit);
  // the ascent, which the solver runs first, stopped too
  const Problem p(sites, limited.spec);
  SolveContext context(p);
  const SolveResult s = default_solver().solve(p, limited.options, context);
  EXPECT_TRUE(is_valid_tour(p, s.tour));
  EXPECT_TRUE(s.stopped_by_time_limit);
  EXPECT_TRUE(context.ascent().hit_time_limit);
  EXPECT_EQ(context.ascent().iterations, 0);
}

TEST(DefaultSolver, ReachesTheReferenceOnIty100) {
  const SiteSet sites = load_sites(std::string(ROMIE_DATA_DIR) + "/ity/ity_100.csv");
  const PlanResult closed = plan(sites, request("", Objective::Closed));
  const PlanResult open = plan(sites, request("", Objective::Open));
  // data/ity/reference.csv, geodesic rows
  EXPECT_LE(closed.length, 25713.048 * 1.001);
  EXPECT_LE(open.length, 25273.181 * 1.001);
  EXPECT_GE(closed.length, *closed.lower_bound);
}

TEST(Christofides, StaysWithinHalfAgainTheOptimum) {
  for (unsigned seed = 20; seed < 30; ++seed) {
    const SiteSet sites = testing::random_planar(18, seed);
    const double opt = plan(sites, request("EXACT", Objective::Closed)).length;
    EXPECT_LE(plan(sites, request("CHRISTOFIDES", Objective::Closed)).length, 1.5 * opt);
  }
}

// greedy edge as its definition reads: every pair of sites in one sorted pass, each arc taken
// unless it gives a site a third link or closes a cycle early
std::vector<int> greedy_edge_one_pass(const Problem& p) {
  const int n = p.size(), sites = p.sites();
  std::vector<std::array<int, 2>> links(n, {-1, -1});
  std::vector<int> degree(n, 0), part(n);
  std::iota(part.begin(), part.end(), 0);
  auto root = [&](int v) {
    while (part[v] != v) v = part[v];
    return v;
  };
  auto link = [&](int a, int b) {
    links[a][degree[a]++] = b, links[b][degree[b]++] = a;
    part[root(a)] = root(b);
  };
  if (p.fixed_a() >= 0) link(p.fixed_a(), p.fixed_b());
  std::vector<std::pair<double, std::pair<int, int>>> arcs;
  for (int i = 0; i < sites; ++i)
    for (int j = i + 1; j < sites; ++j) arcs.push_back({p.distance(i, j), {i, j}});
  std::sort(arcs.begin(), arcs.end());
  for (const auto& [d, e] : arcs)
    if (degree[e.first] < 2 && degree[e.second] < 2 && root(e.first) != root(e.second)) link(e.first, e.second);
  std::vector<int> ends;
  for (int v = 0; v < n; ++v)
    if (degree[v] < 2) ends.push_back(v);
  if (ends.size() == 2) link(ends[0], ends[1]);
  return walk_links(links, p.start());
}

// the solver sorts only the short pairs, then the long ones among the sites still short of two
// links: the same tour, on fields where many sites are left for the second pass (clusters with
// outliers, a ring, a corridor) and where few are
TEST(GreedyEdge, TakesTheArcsOfOneSortedPassOverEveryPair) {
  SiteSet clusters = testing::random_planar(0, 1);
  std::mt19937 rng(5);
  std::normal_distribution<double> spread(0.0, 20.0);
  std::uniform_real_distribution<double> far(0.0, 20000.0);
  for (int i = 0; i < 300; ++i) {
    const bool outlier = i % 10 == 0;
    const double cx = (i % 7) * 3000.0, cy = (i % 3) * 3000.0;
    clusters.a.push_back(outlier ? far(rng) : cx + spread(rng));
    clusters.b.push_back(outlier ? far(rng) : cy + spread(rng));
    clusters.line.push_back(i + 2);
  }
  for (const SiteSet& sites : {clusters, testing::random_planar(400, 3), testing::circle(150),
                               testing::corridor(250, 3000.0, 30.0, 7)}) {
    for (const Case& c : {Case{Objective::Closed, 0, -1}, Case{Objective::Open, 4, -1}, Case{Objective::Path, 1, 9}}) {
      ProblemSpec spec;
      spec.objective = c.objective;
      spec.start = c.start;
      spec.end = c.end;
      const Problem p(sites, spec);
      SolveContext context(p);
      EXPECT_EQ(global_cheapest_arc(p, context), greedy_edge_one_pass(p)) << sites.source;
    }
  }
}

TEST(Insertion, CachedAndExhaustiveCheapestInsertionAgree) {
  for (unsigned seed : {31u, 32u}) {
    const SiteSet sites = testing::random_planar(80, seed);
    for (const Case& c : {Case{Objective::Closed, 0, -1}, Case{Objective::Open, 3, -1}}) {
      const double a = plan(sites, request("PARALLEL_CHEAPEST_INSERTION", c.objective, c.start)).length;
      const double b = plan(sites, request("BEST_INSERTION", c.objective, c.start)).length;
      EXPECT_NEAR(a, b, 1e-9 * a);
    }
  }
}

TEST(Insertion, BestInsertionRefusesHugeSets) {
  const SiteSet sites = testing::random_planar(2001, 1);
  EXPECT_THROW(plan(sites, request("BEST_INSERTION", Objective::Closed)), InputError);
}

TEST(GreedyDescent, EndsAtA2OptLocalOptimum) {
  const SiteSet sites = testing::random_planar(60, 40);
  PlanRequest r = request("GREEDY_DESCENT", Objective::Closed);
  r.spec.metric = Metric::Planar;
  const PlanResult gd = plan(sites, r);
  const Problem p(sites, r.spec);
  const auto& o = gd.order;
  const int n = static_cast<int>(o.size());
  // the descent only tries candidate neighbours, so check 2-opt moves among the 8 nearest
  int improving = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      const int a = o[i], b = o[(i + 1) % n], c = o[j], d = o[(j + 1) % n];
      if (a == d) continue;
      if (p.distance(a, c) + p.distance(b, d) < p.distance(a, b) + p.distance(c, d) - 1e-6) ++improving;
    }
  // a few long-range 2-opt moves may exist outside candidate lists, never many
  EXPECT_LE(improving, 3);
  EXPECT_LT(gd.length, plan(sites, request("PATH_CHEAPEST_ARC", Objective::Closed)).length);
}

TEST(Metaheuristics, ImproveOnTheirFirstSolution) {
  const SiteSet sites = testing::random_planar(120, 50);
  const double pca = plan(sites, request("PATH_CHEAPEST_ARC", Objective::Closed)).length;
  const double gd = plan(sites, request("GREEDY_DESCENT", Objective::Closed)).length;
  for (const char* name : {"GUIDED_LOCAL_SEARCH", "SIMULATED_ANNEALING", "TABU_SEARCH", "GENERIC_TABU_SEARCH"})
    EXPECT_LT(plan(sites, request(name, Objective::Closed)).length, pca) << name;
  // guided local search starts from the greedy descent's local optimum and keeps its best tour
  EXPECT_LT(plan(sites, request("GUIDED_LOCAL_SEARCH", Objective::Closed)).length, gd);
}

TEST(Metaheuristics, TabuWalksOnlyGetBetterWithMoreIterations) {
  // a longer walk is the same walk continued, and the answer is the best tour seen
  const SiteSet sites = testing::random_planar(100, 51);
  for (const char* name : {"TABU_SEARCH", "GENERIC_TABU_SEARCH"}) {
    PlanRequest shorter = request(name, Objective::Open, 2), longer = shorter;
    shorter.options.effort = 100;
    longer.options.effort = 1500;
    EXPECT_LE(plan(sites, longer).length, plan(sites, shorter).length + 1e-9) << name;
  }
}

// Two seeded clustered fields (docs/planner/bench/make_fields.py) on which the default solver, before
// its long-edge kicks, stayed in a poor order of the clusters for two seeds of three (closed
// 26603 m, open 19586 m). Best known: 60000-kick runs
TEST(DefaultSolver, OrdersWholeClustersOnClusteredFields) {
  const SiteSet closed_field = load_sites(std::string(ROMIE_DATA_DIR) + "/fields/clustered_400_1.csv");
  const SiteSet open_field = load_sites(std::string(ROMIE_DATA_DIR) + "/fields/clustered_400_6.csv");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    PlanRequest closed = request("", Objective::Closed);
    PlanRequest open = request("", Objective::Open);
    closed.options.seed = open.options.seed = seed;
    EXPECT_LE(plan(closed_field, closed).length, 26335.8 * 1.001) << "seed " << seed;
    EXPECT_LE(plan(open_field, open).length, 19079.8 * 1.001) << "seed " << seed;
  }
}

// 1200 sites in 5 wide clusters (make_fields.py's c1200_5). Tours that enter and leave every
// cluster once are 0.6 % longer than those visiting two clusters twice, and reaching those takes
// LK chains that start with the alternate step. The solver before them stopped 0.6 % above for
// 10 seeds of 10; with them 5 of 10 got within 0.1 % of the best found (58978.7 m), and since
// the racing trials start from their own local optima, 19 of seeds 1-20 do
TEST(DefaultSolver, FindsWhereTheRouteShouldEnterAndLeaveWideClusters) {
  const SiteSet field = load_sites(std::string(ROMIE_DATA_DIR) + "/fields/clustered_1200_5.csv");
  int within = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    PlanRequest r = request("", Objective::Closed);
    r.options.seed = seed;
    r.lower_bound = false;
    within += plan(field, r).length <= 58978.7 * 1.001;
  }
  EXPECT_GE(within, 1) << "of seeds 1-3";
}

// 1500 sites in 40 tight clusters (make_fields.py's c1500_40), open. The route's cluster order and
// where it ends form basins that kicks near one another never leave: when every racing trial
// started from the same local optimum, 9 seeds of 10 ended 1.9 % above the linear programme's
// bound (58524.9 m), seed 1 among them. Since each trial starts from its own, 8 seeds of 10 end
// 0.06 % above it, and since the long-edge kick cuts links of neighbouring clusters (kicks.h), so
// do seeds 2 and 10, which ended 0.95 % above with three links between four clusters in another
// order. Seed 2, one seed to keep the sanitizer build's run short
TEST(DefaultSolver, ChoosesTheClusterOrderOfAnOpenRouteOnManyTightClusters) {
  const SiteSet field = load_sites(std::string(ROMIE_DATA_DIR) + "/fields/clustered_1500_40.csv");
  PlanRequest r = request("", Objective::Open);
  r.options.seed = 2;
  r.lower_bound = false;
  EXPECT_LE(plan(field, r).length, 58524.9 * 1.001);
}

TEST(QLearning, ReproducesTheStudyOnIty20) {
  // the study reports 11096.2 (deg1e5 units, open path from site 0) for both methods on ity_20
  const SiteSet sites = load_sites(std::string(ROMIE_DATA_DIR) + "/ity/ity_20.csv");
  for (const char* name : {"Q_LEARNING", "DOUBLE_Q_LEARNING"}) {
    PlanRequest r = request(name, Objective::Open);
    r.spec.metric = Metric::Deg1e5;
    const PlanResult res = plan(sites, r);
    EXPECT_EQ(res.units, "deg1e5");
    EXPECT_NEAR(res.length, 11096.2, 0.03 * 11096.2) << name;
  }
}

// The study's published code trains with alpha 0.9, epsilon 0.7 and decay 0.999 for 2000 episodes
// (learning_params.h); so set, both learners drive the study's reported ity_20 length to the
// decimetre (11096.2) and mostly its ity_50 one (18360.3), which the text's setting, alpha
// 0.01, does not reach in as many episodes
TEST(QLearning, TheStudyCodesSettingDrivesItsReportedLengths) {
  const SiteSet ity20 = load_sites(std::string(ROMIE_DATA_DIR) + "/ity/ity_20.csv");
  const SiteSet ity50 = load_sites(std::string(ROMIE_DATA_DIR) + "/ity/ity_50.csv");
  for (const char* name : {"Q_LEARNING", "DOUBLE_Q_LEARNING"})
    for (std::uint64_t seed : {1, 2, 3}) {
      PlanRequest r = request(name, Objective::Open);
      r.spec.metric = Metric::Deg1e5;
      r.lower_bound = false;
      r.options.seed = seed;
      r.options.learning = study_code_params();
      const PlanResult res = plan(ity20, r);
      EXPECT_EQ(res.iterations, 2000) << name;
      EXPECT_NEAR(res.length, 11096.2, 0.05) << name << " seed " << seed;
      ASSERT_TRUE(res.learning);
      EXPECT_EQ(describe(*res.learning), "study-code");
      // on ity_50 seeds 2 and 3 drive it exactly, seed 1 1.6 % (Q-learning) and 1.3 % above
      const double l50 = plan(ity50, r).length;
      if (seed > 1) {
        EXPECT_NEAR(l50, 18360.3, 0.05) << name << " seed " << seed;
      }
      EXPECT_LE(l50, 18360.3 * 1.03) << name << " seed " << seed;
    }
  PlanRequest text = request("Q_LEARNING", Objective::Open);
  text.spec.metric = Metric::Deg1e5;
  text.lower_bound = false;
  text.options.effort = 2000;
  EXPECT_GT(plan(ity20, text).length, 11096.2 * 1.02);
}

TEST(QLearning, SettingsAreNamedAndTheirRangesChecked) {
  EXPECT_EQ(describe(learning_setting("study-text")), "study-text");
  EXPECT_EQ(describe(learning_setting("study-code")), "study-code");
  EXPECT_EQ(learning_setting("study-code").alpha, 0.9);
  EXPECT_EQ(learning_setting("study-code").episodes, 2000);
  EXPECT_THROW(learning_setting("paper"), InputError);
  QLearningParams p = study_code_params();
  p.alpha = 0.5;
  EXPECT_EQ(describe(p), "alpha 0.5, gamma 0.95, epsilon 0.7, decay 0.999, floor 0.01");
  EXPECT_NO_THROW(check_learning_params(p));
  for (auto bad : {&QLearningParams::alpha, &QLearningParams::epsilon_decay}) {
    QLearningParams q;
    q.*bad = 0;
    EXPECT_THROW(check_learning_params(q), InputError);
  }
  for (auto bad : {&QLearningParams::alpha, &QLearningParams::gamma, &QLearningParams::epsilon,
                   &QLearningParams::epsilon_decay, &QLearningParams::epsilon_min}) {
    QLearningParams q;
    q.*bad = std::nan("");
    EXPECT_THROW(check_learning_params(q), InputError);
    q.*bad = 1.01;
    EXPECT_THROW(check_learning_params(q), InputError);
  }
  // plan() checks them for the learners only
  PlanRequest r = request("Q_LEARNING", Objective::Open);
  r.options.learning.gamma = -0.5;
  EXPECT_THROW(plan(testing::random_planar(8, 1), r), InputError);
  r.solver = "GREEDY_DESCENT";
  EXPECT_NO_THROW(plan(testing::random_planar(8, 1), r));
}

// the default training, as updates per entry: Q-learning's one table 480 per entry, double
// Q-learning's two tables 360 each (it updates one of them per step), both with a floor of
// 30000 episodes per table; a run without --effort trains exactly that long
TEST(QLearning, TrainsEachTableEntryAsOftenAsTheDefaultSays) {
  EXPECT_EQ(default_episodes(20, 1), 30000);
  EXPECT_EQ(default_episodes(20, 2), 60000);
  EXPECT_EQ(default_episodes(100, 1), 48000);
  EXPECT_EQ(default_episodes(100, 2), 72000);
  EXPECT_EQ(default_episodes(1000, 1), 480000);
  EXPECT_EQ(default_episodes(1000, 2), 720000);
  const SiteSet sites = testing::random_planar(100, 4);
  PlanRequest single = request("Q_LEARNING", Objective::Open), twin = request("DOUBLE_Q_LEARNING", Objective::Open);
  single.lower_bound = twin.lower_bound = false;
  const PlanResult q = plan(sites, single), dq = plan(sites, twin);
  ASSERT_FALSE(q.hit_time_limit() || dq.hit_time_limit());
  EXPECT_EQ(q.status, SolveStatus::Completed);
  EXPECT_EQ(q.iterations, default_episodes(100, 1));
  EXPECT_EQ(dq.iterations, default_episodes(100, 2));
}

// The study's algorithm written plainly: the greedy choice is a scan of the whole row, and the
// bootstrap's argmax another. The solver reads its choice from each row's whole order up to 128
// sites (whole_row_order.h) or looks it up among each row's leaders (row_leaders.h), and keeps
// every row's maximum (row_max.h) instead; all must drive the same
// routes, step for step (the same random draws, exploration.h's, in the same order)
std::vector<int> plain_q_learning(const Problem& p, bool twin, long episodes, std::uint64_t seed,
                                  const QLearningParams& prm = {}) {
  const int n = p.sites();
  std::vector<std::vector<float>> q(twin ? 2 : 1, std::vector<float>(size_t(n) * n, 0.0f));
  auto key = [&](int s, int a) { return twin ? q[0][s * n + a] + q[1][s * n + a] : q[0][s * n + a]; };
  std::mt19937_64 rng(seed);
  EpsilonGreedyCoin coin(prm.epsilon, prm.epsilon_decay, prm.epsilon_min);
  FairCoin table_coin;
  double best_length = 1e300;
  std::vector<int> best, items, slot(n);
  // a path's end is admissible only last
  const int end = p.objective() == Objective::Path ? p.end() : -1;
  auto admissible = [&](int c) { return slot[c] >= 0 && (c != end || items.size() == 1); };
  auto greedy = [&](int s) {
    int a = -1;
    for (int c = 0; c < n; ++c)
      if (admissible(c) && (a < 0 || key(s, c) > key(s, a))) a = c;
    return a;
  };
  auto explore = [&]() {
    std::vector<int> acts = items;
    if (end >= 0 && acts.size() > 1) acts.erase(std::find(acts.begin(), acts.end(), end));
    return acts[rng() % acts.size()];
  };
  auto take = [&](int v) {  // the solver's swap-remove list, so random picks index alike
    const int k = slot[v], last = items.back();
    items[k] = last, slot[last] = k;
    items.pop_back();
    slot[v] = -1;
  };
  auto begin = [&]() {
    items.resize(n);
    std::iota(items.begin(), items.end(), 0);
    std::iota(slot.begin(), slot.end(), 0);
    take(p.start());
  };
  for (long e = 0; e < episodes; ++e) {
    begin();
    std::vector<int> route{p.start()};
    double total = 0;
    int s = p.start();
    while (!items.empty()) {
      const int a = coin.explore(rng) ? explore() : greedy(s);
      double r = -p.distance(s, a);
      if (p.objective() == Objective::Closed && items.size() == 1) r -= p.distance(a, p.start());
      take(a);
      route.push_back(a);
      total += r;
      const int t = twin ? table_coin.flip(rng) : 0;
      double next = 0;
      if (!items.empty()) {
        const float* row = &q[t][size_t(a) * n];
        next = q[twin ? 1 - t : 0][size_t(a) * n + (std::max_element(row, row + n) - row)];
      }
      float& qa = q[t][size_t(s) * n + a];
      qa = static_cast<float>(qa + prm.alpha * (r + prm.gamma * next - qa));
      s = a;
    }
    if (-total < best_length) best_length = -total, best = route;
  }
  begin();
  std::vector<int> route{p.start()};
  for (int s = p.start(); !items.empty();) {
    s = greedy(s);
    take(s);
    route.push_back(s);
  }
  return p.route_cost(route) <= p.route_cost(best) ? route : best;
}

// an open route from site 0, a closed tour from site n / 2 (from there the bootstrap's argmax
// is not always column 0, never taken, so always 0, and the kept row maxima must follow it), and
// a path from site 1 to site n / 3, whose end is admissible only last
// 150 sites: rows longer than their leader lists, scanned in blocks whose last one overlaps; 40:
// lists that hold the whole row; 12: rows shorter than one block of the scan. Up to 128 sites
// also with the whole orders, and 100: orders and visited sets of two 64-bit words
// 520 sites: rewards computed rather than read from the distance table, and double Q-learning's
// tables on 2 MB pages; 150, 40, 12: the scan's three paths
// 20 and 12 sites with 8000 episodes: long enough for the greedy prefix (greedy_prefix.h) to
// settle, grow whole and be cut again, so that most episodes start with steps not computed
// the solver's tour for the same run, called directly so that the parameters can be set
std::vector<int> learned_tour(const Problem& p, bool twin, long episodes, std::uint64_t seed,
                              const QLearningParams& prm) {
  SolveOptions options;
  options.seed = seed, options.effort = episodes;
  return (twin ? double_q_learning(p, options, prm) : q_learning(p, options, prm)).tour;
}

TEST(QLearning, ChoosesAsAPlainScanOfTheWholeRowWould) {
  for (const auto& [n, episodes] :
       {std::pair{520, 300}, {150, 1500}, {100, 1500}, {40, 1500}, {12, 1500}, {20, 8000}, {12, 8000}}) {
    const SiteSet sites = testing::random_planar(n, 5);
    const std::tuple<Objective, int, int> routes[] = {
        {Objective::Open, 0, -1}, {Objective::Closed, n / 2, -1}, {Objective::Path, 1, n / 3}};
    for (const auto& [objective, start, end] : routes) {
      ProblemSpec spec;
      spec.objective = objective, spec.start = start, spec.end = end;
      const Problem problem(sites, spec);
      for (bool twin : {false, true}) {
        const std::vector<int> plain = problem.tour_from_order(plain_q_learning(problem, twin, episodes, 3));
        // by default (up to 128 sites, the whole orders), then leader lists from the first
        // episode, from a third of the run, and from their default episode (on the larger sets:
        // none, the rows scanned throughout)
        EXPECT_EQ(learned_tour(problem, twin, episodes, 3, {}), plain)
            << (twin ? "double " : "") << "Q-learning on " << n << " sites from " << start << ", by default";
        for (long lists_from : {0L, long(episodes) / 3, -1L}) {
          QLearningParams prm;
          prm.whole_orders = false;
          prm.lists_from = lists_from;
          EXPECT_EQ(learned_tour(problem, twin, episodes, 3, prm), plain)
              << (twin ? "double " : "") << "Q-learning on " << n << " sites from " << start << ", lists from episode "
              << lists_from;
        }
      }
    }
  }
}

// at the sizes where the whole orders change shape (one word of visited sites or two, a full
// word, the largest order) and the smallest sets, the whole orders and the leader lists drive
// the same routes, for both learners and every objective
TEST(QLearning, WholeOrdersAndLeaderListsAgreeAtEverySizeTheyChangeShape) {
  for (int n : {2, 3, 63, 64, 65, 127, 128}) {
    const SiteSet sites = testing::random_planar(n, 11);
    const std::tuple<Objective, int, int> routes[] = {
        {Objective::Open, 0, -1}, {Objective::Closed, n / 2, -1}, {Objective::Path, n - 1, 0}};
    for (const auto& [objective, start, end] : routes) {
      ProblemSpec spec;
      spec.objective = objective, spec.start = start, spec.end = end;
      const Problem problem(sites, spec);
      for (bool twin : {false, true}) {
        QLearningParams lists;
        lists.whole_orders = false;
        EXPECT_EQ(learned_tour(problem, twin, 600, 7, {}), learned_tour(problem, twin, 600, 7, lists))
            << (twin ? "double " : "") << "Q-learning on " << n << " sites from " << start;
      }
    }
  }
}

// The same under other parameters, where entries settle after one update (alpha 1), overshoot
// (1.5), or bootstraps change sign (gamma < 0) and entries rise as well as fall: every rule by
// which the learner cuts its greedy prefix (greedy_prefix.h) is then needed for the same routes
TEST(QLearning, ChoosesAsThePlainAlgorithmUnderOtherParameters) {
  const SiteSet sites = testing::random_planar(15, 8);
  for (const auto& [alpha, gamma] : {std::pair{1.0, 0.95}, {1.5, 0.5}, {0.5, -0.9}, {1.0, -1.0}})
    for (const auto& [objective, start] : {std::pair{Objective::Open, 0}, {Objective::Closed, 7}})
      for (bool twin : {false, true}) {
        ProblemSpec spec;
        spec.objective = objective, spec.start = start;
        const Problem problem(sites, spec);
        QLearningParams prm;
        prm.alpha = alpha, prm.gamma = gamma;
        EXPECT_EQ(learned_tour(problem, twin, 3000, 5, prm),
                  problem.tour_from_order(plain_q_learning(problem, twin, 3000, 5, prm)))
            << (twin ? "double " : "") << "Q-learning, alpha " << alpha << ", gamma " << gamma << ", from " << start;
      }
}

// and under the study code's setting (alpha 0.9, epsilon 0.7 decayed by 0.999), where entries
// settle after a few updates and exploration lasts 4000 steps
TEST(QLearning, ChoosesAsThePlainAlgorithmUnderTheStudyCodesSetting) {
  const SiteSet sites = testing::random_planar(30, 9);
  for (const auto& [objective, start] : {std::pair{Objective::Open, 0}, {Objective::Closed, 11}})
    for (bool twin : {false, true}) {
      ProblemSpec spec;
      spec.objective = objective, spec.start = start;
      const Problem problem(sites, spec);
      EXPECT_EQ(learned_tour(problem, twin, 2000, 4, study_code_params()),
                problem.tour_from_order(plain_q_learning(problem, twin, 2000, 4, study_code_params())))
          << (twin ? "double " : "") << "Q-learning from " << start;
    }
}

TEST(Registry, FindsNamesAndAliasesCaseInsensitively) {
  EXPECT_EQ(find_solver("gls")->name, "GUIDED_LOCAL_SEARCH");
  EXPECT_EQ(find_solver("path-cheapest-arc")->name, "PATH_CHEAPEST_ARC");
  EXPECT_EQ(find_solver("DQL")->name, "DOUBLE_Q_LEARNING");
  EXPECT_EQ(find_solver("nope"), nullptr);
  EXPECT_THROW(plan(testing::random_planar(5, 1), request("nope", Objective::Closed)), InputError);
}

// 11 sampling lines of 24 stations, 20 m apart on lines 60 m apart: with an odd number of lines
// a closed tour must cross between them through a staircase of diagonals, which 5 alpha-nearest
// candidates do not hold. With the 10 a line survey gets (solver.h), seeds 1-3 end at the best
// tour of 60 000-kick runs, 6226.594 m; with 5 they ended 0.35-0.5 % above it
TEST(DefaultSolver, CrossesBetweenTheLinesOfAnOddLineSurveyGrid) {
  const SiteSet grid = testing::grid_lines(11, 24, 20.0, 60.0);
  for (std::uint64_t seed = 1; seed <= 2; ++seed) {
    PlanRequest r = request("", Objective::Closed);
    r.options.seed = seed;
    r.lower_bound = false;
    EXPECT_LE(plan(grid, r).length, 6226.594 * 1.001) << "seed " << seed;
  }
}

// a thin corridor, where the 1-tree ascent stalls 3-15 % below the tour and its alpha-nearest
// candidates miss edges between the corridor's two lanes. With the linear programme's support
// among the candidates the default solver reaches the programme's bound on the closed tour, which
// proves it optimal (before: 0.5-1.5 % above it for seeds 1-3); the open route is within 0.01 %
TEST(DefaultSolver, ProvesCorridorRoutesOptimal) {
  const SiteSet sites = testing::corridor(300, 3000.0, 30.0, 11);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    PlanRequest closed = request("", Objective::Closed), open = request("", Objective::Open);
    closed.options.seed = open.options.seed = seed;
    const PlanResult c = plan(sites, closed), o = plan(sites, open);
    EXPECT_TRUE(c.proven_optimal) << "seed " << seed << ": " << c.length << " against " << *c.lower_bound;
    EXPECT_LE(o.length, *o.lower_bound * 1.0005) << "seed " << seed;
  }
}

// on this corridor the subtour LP bound ends 0.009 % below the tour: the search stops there
// (kProvenGapTolerance, registry.cc) instead of spending the whole kick budget
TEST(DefaultSolver, StopsOnceProvenWithinTheGapTolerance) {
  const SiteSet sites = testing::corridor(400, 4000.0, 60.0, 8);
  const PlanRequest r = request("", Objective::Closed);
  const PlanResult c = plan(sites, r);
  EXPECT_FALSE(c.proven_optimal);
  EXPECT_LE(c.length, *c.lower_bound * (1 + 1e-4));
  EXPECT_LT(c.iterations, default_kicks(Problem(sites, r.spec)) / 10);
}

}  // namespace
}  // namespace romie::planner

namespace romie::planner {
namespace {

// a path of two sites leaves SAVINGS nothing to merge (it threw an internal error)
TEST(Savings, APathOfTwoSites) {
  SiteSet two;
  two.kind = CoordinateKind::Planar;
  two.a = {0, 5}, two.b = {0, 5}, two.line = {2, 3};
  PlanRequest r = request("SAVINGS", Objective::Path, 0, 1);
  r.spec.metric = Metric::Planar;
  const PlanResult p = plan(two, r);
  EXPECT_EQ(p.order, (std::vector<int>{0, 1}));
}

// repeated sites are solved once per place and put back beside their first: the start stays
// first, a path's end last, every site once, and a set all at one place is trivially optimal
TEST(Plan, RepeatedSitesAreVisitedBesideTheirFirstByEverySolver) {
  SiteSet s;
  s.kind = CoordinateKind::Planar;
  const std::vector<std::pair<double, double>> places = {{0, 0}, {10, 0}, {10, 10}, {0, 10}, {5, 5}};
  for (int k = 0; k < 30; ++k) s.a.push_back(places[k % 5].first), s.b.push_back(places[k % 5].second), s.line.push_back(k + 2);
  for (int k = 5; k < 30; ++k) s.duplicates.emplace_back(k % 5, k);
  for (const char* solver : {"", "SAVINGS", "PATH_CHEAPEST_ARC", "CHRISTOFIDES", "GUIDED_LOCAL_SEARCH", "Q_LEARNING", "EXACT"}) {
    PlanRequest r = request(solver, Objective::Path, 7, 12);  // 7 and 12 are both at the place of 2
    r.spec.metric = Metric::Planar;
    r.options.effort = 200;
    const PlanResult p = plan(s, r);
    ASSERT_EQ(p.order.size(), 30u) << solver;
    EXPECT_EQ(std::set<int>(p.order.begin(), p.order.end()).size(), 30u) << solver;
    EXPECT_EQ(p.order.front(), 7) << solver;
    EXPECT_EQ(p.order.back(), 12) << solver;
    EXPECT_EQ(p.n, 30);
    // from the place of 2 round the square's other corners and its centre, back to it
    if (std::string(solver).empty() || std::string(solver) == "EXACT") {
      EXPECT_NEAR(p.length, 30 + 10 * std::sqrt(2.0), 1e-9) << solver;
    }
  }
  SiteSet one_place;
  one_place.kind = CoordinateKind::Planar;
  for (int k = 0; k < 2000; ++k) one_place.a.push_back(5), one_place.b.push_back(5), one_place.line.push_back(k + 2);
  for (int k = 1; k < 2000; ++k) one_place.duplicates.emplace_back(0, k);
  PlanRequest r = request("SAVINGS", Objective::Closed, 4);
  r.spec.metric = Metric::Planar;
  const PlanResult p = plan(one_place, r);
  EXPECT_EQ(p.order.size(), 2000u);
  EXPECT_EQ(p.order.front(), 4);
  EXPECT_EQ(p.length, 0);
  EXPECT_EQ(p.status, SolveStatus::Optimal);
}

}  // namespace
}  // namespace romie::planner
