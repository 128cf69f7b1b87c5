// Expectations: bounds a scenario sets on what its run must come to (drill stops, collisions,
// simulated time, which sites are skipped and why), judged on the run's metrics. Simulated
// quantities only: wall time and the real-time factor are never gated (CI machines are noisy).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace romie::sim {

// one bound on a metric: `eq` (numbers, booleans, text), `min`, `max`, or `near` within tol_pct
struct Bound {
  enum class Op { Eq, Min, Max, Near } op = Op::Eq;
  nlohmann::json value;  // a number, a bool or a text
  double tol_pct = 0;    // Near only
};

struct Expectation {
  std::string name;            // the metric (a metrics.json key, or driven_over_planned), or site.K for a site
  std::vector<Bound> bounds;   // a metric's bounds, all of which must hold
  std::optional<int> site;     // a site expectation: its status ...
  std::string status;          // drilled, skipped or not_reached
  std::string cause;           // ... and, when skipped, its cause (enclosed, boxed_in, goal_blocked, stuck, timeout); "" any
  bool every_other_site = false;  // sites.others: every site no other site expectation names
  int line = 0;                // the scenario file's line, for messages
  bool must_fail = false;      // the gate's own test: this bound must not hold (`must_fail: true`)
};

struct Verdict {
  std::string name;      // as in JUnit: the metric or site.K
  bool passed = false;   // the bound held
  std::string expected;  // "== 5", "<= 0", "within 2 % of 12873", "skipped (enclosed)"
  std::string actual;    // what the run gave
  bool must_fail = false;  // a bound the run must not meet (a scenario that tests the gate)
  bool ok() const { return passed != must_fail; }
};

// the metrics an expectation may bound, with their JSON types: "number", "integer", "bool", "text"
const std::vector<std::pair<std::string, std::string>>& expectable_metrics();

// every expectation judged on a run's metrics.json object
std::vector<Verdict> judge(const std::vector<Expectation>& expectations, const nlohmann::json& metrics);

nlohmann::json to_json(const Verdict& v);
// "pass drill_stops: expected == 5, got 5"; "FAIL collisions: ..."; a must_fail bound that did not
// hold: "pass collisions: expected to fail <= 0, got 6"
std::string verdict_line(const Verdict& v);
// the same without its "pass "/"FAIL " word: "drill_stops: expected == 5, got 4"
std::string verdict_text(const Verdict& v);
Verdict verdict_from_json(const nlohmann::json& j);  // of to_json's object; throws nlohmann's errors

}  // namespace romie::sim
