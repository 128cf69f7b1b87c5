// The fidelity oracle of issue 36: a scenario's run on the ray-cast robot model judged against its
// run on the multibody (the reference). They agree when they drill the same sites, skip the same
// sites for the same reasons, count the same collisions, and their time to complete and driven
// distance are within a tolerance (2 % by default). `romie fidelity` runs both and applies this.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace romie::tools {

struct FidelityComparison {
  std::string name;
  double reference_time_s = 0, candidate_time_s = 0, time_change_pct = 0;
  double reference_distance_m = 0, candidate_distance_m = 0, distance_change_pct = 0;
  std::vector<std::string> differences;  // empty: the two agree
  bool agrees() const { return differences.empty(); }
};

// compare two runs' metrics.json (the reference model's first); each difference one sentence
FidelityComparison compare_runs(const std::string& name, const nlohmann::json& reference, const nlohmann::json& candidate,
                                double tolerance_pct);

// one line for the terminal: AGREE or DIFFER, the figures and what differs
std::string fidelity_line(const FidelityComparison& c);

nlohmann::json to_json(const FidelityComparison& c, double tolerance_pct);

}  // namespace romie::tools
