#include "planner/src/metaheuristics/metaheuristics.h"
#include "planner/src/solve_context.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <deque>
#include <unordered_map>

#include "planner/src/construction/construction.h"
#include "planner/src/metaheuristics/local_search.h"

namespace romie::planner {
namespace {

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

auto true_cost(const Problem& p) {
  return [&p](int i, int j) { return p.cost(i, j); };
}

// the best tour of a walk, finished with a true-cost descent
std::vector<int> polished(const Problem& p, const std::vector<std::vector<int>>& cand, const std::vector<int>& best) {
  ArrayTour tour(best, false);
  Descent descent(p, cand);
  descent.activate_all();
  descent.run(tour, true_cost(p));
  return tour.nodes();
}

// moves/iterations budget: the caller's effort, or `per_node` times the size
long budget(const SolveOptions& o, const Problem& p, long per_node) {
  return o.effort > 0 ? o.effort : per_node * p.size();
}

}  // namespace

SolveResult greedy_descent(const Problem& problem, const SolveOptions&, SolveContext& context) {
  ArrayTour tour(path_cheapest_arc(problem), false);
  Descent descent(problem, context.nearest_with_dummy());
  descent.activate_all();
  const long moves = descent.run(tour, true_cost(problem));
  return {tour.nodes(), false, moves};
}

SolveResult guided_local_search(const Problem& problem, const SolveOptions& options, SolveContext& context) {
  const auto& cand = context.nearest_with_dummy();
  ArrayTour tour(path_cheapest_arc(problem), false);
  Descent descent(problem, cand);
  descent.activate_all();
  descent.run(tour, true_cost(problem));
  std::vector<int> best = tour.nodes();
  double best_cost = problem.tour_cost(best);
  // lambda as OR-Tools' guided_local_search_lambda_coefficient: penalties scale the arc's own cost
  constexpr double kLambda = 0.1;
  std::unordered_map<std::uint64_t, int> penalty;
  auto penalised = [&](int i, int j) {
    const double c = problem.cost(i, j);
    if (c <= 0) return c;  // tied and dummy arcs carry no feature
    auto it = penalty.find(edge_key(i, j));
    return it == penalty.end() ? c : c * (1.0 + kLambda * it->second);
  };
  const long rounds = budget(options, problem, 50);
  Deadline deadline(options.time_limit_s);
  long r = 0;
  bool timed_out = false;
  for (; r < rounds; ++r) {
    if ((r & 15) == 0 && (timed_out = deadline.passed())) break;
    // penalise the tour arcs of greatest utility c / (1 + p)
    double top = -1;
    for (int k = 0; k < tour.size(); ++k) {
      const int a = tour.at(k), b = tour.next(a);
      const double c = problem.cost(a, b);
      if (c <= 0) continue;
      auto it = penalty.find(edge_key(a, b));
      top = std::max(top, c / (1 + (it == penalty.end() ? 0 : it->second)));
    }
    if (top < 0) break;
    for (int k = 0; k < tour.size(); ++k) {
      const int a = tour.at(k), b = tour.next(a);
      const double c = problem.cost(a, b);
      if (c <= 0) continue;
      auto it = penalty.find(edge_key(a, b));
      if (c / (1 + (it == penalty.end() ? 0 : it->second)) >= top * (1 - 1e-12)) {
        ++penalty[edge_key(a, b)];
        descent.activate(a), descent.activate(b);
      }
    }
    descent.run(tour, penalised);
    const double c = problem.tour_cost(tour.nodes());
    if (c < best_cost - 1e-9) best_cost = c, best = tour.nodes();
  }
  return {polished(problem, cand, best), false, r, timed_out};
}

SolveResult simulated_annealing(const Problem& problem, const SolveOptions& options, SolveContext& context) {
  const auto& cand = context.nearest_with_dummy();
  const int n = problem.size();
  ArrayTour tour(path_cheapest_arc(problem), false);
  std::mt19937_64 rng(options.seed);
  auto cost = true_cost(problem);
  // a random neighbourhood move anchored at a random node
  auto random_move = [&]() {
    const int v = static_cast<int>(rng() % static_cast<unsigned>(n));
    const auto& cl = cand[v];
    const int c = cl[rng() % cl.size()];
    switch (rng() % 4) {
      case 0: return Move{Move::TwoOpt, v, c};
      case 1: return Move{Move::TwoOpt, tour.prev(v), tour.prev(c)};
      case 2: return Move{Move::Relocate, v, rng() % 2 ? c : tour.prev(c), 1 + static_cast<int>(rng() % 3), rng() % 2 == 0};
      default: return Move{Move::Exchange, v, c};
    }
  };
  // initial temperature: accept the median uphill move of the start tour with probability 1/2
  std::vector<double> uphill;
  for (int k = 0; k < 2000; ++k) {
    const double d = move_delta(problem, tour, random_move(), cost);
    if (d > 0 && std::isfinite(d)) uphill.push_back(d);
  }
  double t0 = 1.0;
  if (!uphill.empty()) {
    std::nth_element(uphill.begin(), uphill.begin() + static_cast<long>(uphill.size() / 2), uphill.end());
    t0 = uphill[uphill.size() / 2] / std::log(2.0);
  }
  const long moves = budget(options, problem, 2000);
  const double t_end = t0 * 1e-4;
  const double cooling = std::pow(t_end / t0, 1.0 / static_cast<double>(moves));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double current = problem.tour_cost(tour.nodes());
  double best_cost = current;
  std::vector<int> best = tour.nodes();
  Deadline deadline(options.time_limit_s);
  double temperature = t0;
  long m = 0;
  bool timed_out = false;
  for (; m < moves; ++m, temperature *= cooling) {
    if ((m & 1023) == 0 && (timed_out = deadline.passed())) break;
    const Move mv = random_move();
    const double d = move_delta(problem, tour, mv, cost);
    if (!std::isfinite(d)) continue;
    if (d < 0 || unit(rng) < std::exp(-d / temperature)) {
      apply_move(tour, mv);
      current += d;
      if (current < best_cost - 1e-9) best_cost = current, best = tour.nodes();
    }
  }
  return {polished(problem, cand, best), false, m, timed_out};
}

namespace {

// best-admissible-move search shared by both tabu variants; `admissible(move, edges, new_cost)`
// says whether a non-aspirated move may be taken, `taken(move, edges, new_cost, iteration)` records it
template <class Admissible, class Taken>
SolveResult tabu_walk(const Problem& problem, const SolveOptions& options, SolveContext& context,
                      long per_node, Admissible admissible, Taken taken) {
  const auto& cand = context.nearest_with_dummy();
  ArrayTour tour(path_cheapest_arc(problem), false);
  auto cost = true_cost(problem);
  double current = problem.tour_cost(tour.nodes());
  double best_cost = current;
  std::vector<int> best = tour.nodes();
  const long iterations = budget(options, problem, per_node);
  Deadline deadline(options.time_limit_s);
  long it = 0;
  bool timed_out = false;
  for (; it < iterations; ++it) {
    if ((it & 7) == 0 && (timed_out = deadline.passed())) break;
    Move chosen{};
    double chosen_delta = std::numeric_limits<double>::infinity();
    for (int v = 0; v < problem.size(); ++v)
      for_each_move(tour, cand, v, [&](const Move& m) {
        const double d = move_delta(problem, tour, m, cost);
        if (!(d < chosen_delta)) return;
        const MoveEdges e = move_edges(tour, m);
        if (current + d < best_cost - 1e-9 || admissible(e, current + d, it)) chosen = m, chosen_delta = d;
      });
    if (!std::isfinite(chosen_delta)) break;
    const MoveEdges e = move_edges(tour, chosen);
    apply_move(tour, chosen);
    current += chosen_delta;
    taken(e, current, it);
    if (current < best_cost - 1e-9) best_cost = current, best = tour.nodes();
  }
  return {best, false, it, timed_out};
}

}  // namespace

SolveResult tabu_search(const Problem& problem, const SolveOptions& options, SolveContext& context) {
  // long enough to break the cycles a best-move walk falls into (24 moves seen on ity_100);
  // only re-adding removed arcs is tabu: also keeping added arcs drove the walk 30 % uphill
  const long tenure = 10 + problem.size() / 5;
  std::unordered_map<std::uint64_t, long> forbid_until;  // arc -> iteration it may come back
  auto forbidden = [&](int a, int b, long it) {
    auto f = forbid_until.find(edge_key(a, b));
    return f != forbid_until.end() && f->second > it;
  };
  return tabu_walk(
      problem, options, context, 20,
      [&](const MoveEdges& e, double, long it) {
        for (int k = 0; k < e.count; ++k)
          if (forbidden(e.added[k][0], e.added[k][1], it)) return false;
        return true;
      },
      [&](const MoveEdges& e, double, long it) {
        for (int k = 0; k < e.count; ++k) forbid_until[edge_key(e.removed[k][0], e.removed[k][1])] = it + tenure;
      });
}

SolveResult generic_tabu_search(const Problem& problem, const SolveOptions& options, SolveContext& context) {
  const size_t tenure = 100 + static_cast<size_t>(problem.size()) / 2;
  const double tolerance = 1e-6;
  std::multiset<double> tabu;
  std::deque<double> recent;
  return tabu_walk(
      problem, options, context, 20,
      [&](const MoveEdges&, double new_cost, long) {
        auto it = tabu.lower_bound(new_cost - tolerance);
        return it == tabu.end() || *it > new_cost + tolerance;
      },
      [&](const MoveEdges&, double new_cost, long) {
        tabu.insert(new_cost);
        recent.push_back(new_cost);
        if (recent.size() > tenure) {
          tabu.erase(tabu.find(recent.front()));
          recent.pop_front();
        }
      });
}

}  // namespace romie::planner
