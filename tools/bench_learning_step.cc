// `bench_learning_step` (Google Benchmark; `cmake --build build --target bench`): the price of one
// training step of the Q-learners under the study's text setting (alpha 0.01, epsilon 0.99, decay
// 0.995) on 20-100 sites, beside what issue 2's target (20x the study's times) leaves for it.
//
// Training/SET/SOLVER/E trains for E episodes, the fewest of a coarse ladder whose mean length
// over seeds 1-8 lands within 3 % of the study's (docs/planner/bench/NOTES.md, "What 20x the study's
// times leave for a step"); each iteration takes the next seed. Its counters:
//   per_step         the solver's time over its E (n - 1) steps, what it costs now
//   budget_per_step  the study's time / 20 over the same steps, what the target allows
//   gap_to_study_pct the mean length against the study's, in its units (deg x 1e5, open)
//
// GreedyChoiceAlone/N walks N sites greedily over fixed whole row orders (whole_row_order.h, the
// learners' lookup up to 128 sites) and learns nothing: the choice's chain (a row read, the first
// open place, the next row's address) that every computed step must wait for. Where it alone
// takes longer than budget_per_step, no learner that computes its steps with it meets the target.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "planner/plan.h"
#include "planner/sites.h"
#include "planner/src/learning/whole_row_order.h"
#include "tools/csv_table.h"

namespace {

using romie::planner::WholeRowOrder;

std::string data_file(const std::string& name) { return std::string(ROMIE_DATA_DIR) + "/" + name; }

// the study's reported length and time of `method` on `set` (study_results.csv); zeros if absent
struct StudyRow {
  double length = 0, time_s = 0;
};
StudyRow study_row(const std::string& method, const std::string& set) {
  for (const auto& row : romie::tools::read_table(data_file("study_results.csv"), nullptr))
    if (row.count("method") && row.at("method") == method && row.at("dataset") == set)
      return {std::stod(row.at("tour_length")), std::stod(row.at("time_s"))};
  return {};
}

void training(benchmark::State& state, const std::string& set, const std::string& solver, long episodes) {
  const romie::planner::SiteSet sites = romie::planner::load_sites(data_file(set + ".csv"));
  romie::planner::PlanRequest request;
  request.spec.objective = romie::planner::Objective::Open;
  request.spec.metric = romie::planner::Metric::Deg1e5;
  request.solver = solver;
  request.options.effort = episodes;
  request.lower_bound = false;
  const double steps = double(episodes) * (sites.size() - 1);
  const StudyRow study = study_row(solver, set);
  if (study.length <= 0 || study.time_s <= 0) {
    state.SkipWithError("no study row for this solver and set in study_results.csv");
    return;
  }
  double gaps = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    request.options.seed = seed++;
    const auto result = romie::planner::plan(sites, request);
    state.SetIterationTime(result.time_s);
    gaps += 100.0 * (result.length / study.length - 1.0);
  }
  using benchmark::Counter;
  state.counters["per_step"] = Counter(steps, Counter::kIsIterationInvariantRate | Counter::kInvert);
  state.counters["budget_per_step"] = study.time_s / 20.0 / steps;
  state.counters["gap_to_study_pct"] = gaps / double(state.iterations());
}

void greedy_choice_alone(benchmark::State& state) {
  const int n = int(state.range(0));
  WholeRowOrder order(n);
  std::vector<float> key(size_t(n) * n, 0.0f);
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> uniform(-1.0f, 0.0f);
  for (int s = 0; s < n; ++s)
    for (int a = 0; a < n; ++a) {
      const float k = a == s ? 0.0f : uniform(rng);  // the diagonal stays zero, as in training
      order.changed(s, a, &key[size_t(s) * n], k);
      key[size_t(s) * n + a] = k;
    }
  constexpr int kEpisodes = 1000;  // per iteration, so that the loop's own cost does not count
  long checksum = 0;
  for (auto _ : state) {
    for (int e = 0; e < kEpisodes; ++e) {
      int s = 0;
      WholeRowOrder::Set closed = {1, 0};  // the start, site 0
      for (int i = 1; i < n; ++i) {
        const int a = order.column(s, order.first_open(s, closed));
        closed[a >> 6] |= std::uint64_t(1) << (a & 63);
        checksum += a;
        s = a;
      }
    }
    benchmark::DoNotOptimize(checksum);
  }
  state.counters["per_step"] =
      benchmark::Counter(double(kEpisodes) * (n - 1), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

// set, solver, episodes: the fewest of 2000-2500-3000-4000-5000 (20 sites), 6000-8000-10000-12000
// (50) and 24000-28000-32000-36000-40000 (100) whose mean over seeds 1-8 is within 3 % of the study
struct Case {
  const char* set;
  const char* solver;
  long episodes;
};
constexpr Case kCases[] = {
    {"ity_20", "Q_LEARNING", 2500},   {"ity_20", "DOUBLE_Q_LEARNING", 5000},
    {"ity_50", "Q_LEARNING", 6000},   {"ity_50", "DOUBLE_Q_LEARNING", 12000},
    {"ity_100", "Q_LEARNING", 40000}, {"ity_100", "DOUBLE_Q_LEARNING", 28000},
};

}  // namespace

int main(int argc, char** argv) {
  for (const Case& c : kCases) {
    const std::string name = std::string("Training/") + c.set + "/" + c.solver + "/" + std::to_string(c.episodes);
    benchmark::RegisterBenchmark(name.c_str(), training, std::string(c.set), std::string(c.solver), c.episodes)
        ->UseManualTime()
        ->Iterations(8)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("GreedyChoiceAlone", greedy_choice_alone)->Arg(20)->Arg(50)->Arg(100);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
