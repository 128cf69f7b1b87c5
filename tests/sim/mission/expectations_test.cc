// Expectations judged on metrics, and refused at load when they could never be judged.
#include "sim/mission/expectations.h"

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/mission/scenario.h"
#include "temp_files.h"

namespace romie::sim {
namespace {

Expectation bound(const std::string& metric, Bound::Op op, nlohmann::json v, double tol = 0) {
  Expectation e;
  e.name = metric;
  e.bounds.push_back({op, std::move(v), tol});
  return e;
}

TEST(Expectations, EachOperatorHoldsOrNotWithWhatItSaw) {
  const nlohmann::json m = {{"drill_stops", 5},      {"collisions", 2},           {"time_to_complete_s", 481.3},
                            {"completed", true},     {"end_reason", "all_sites_done"}, {"distance_driven_m", 110.0},
                            {"planned_length_m", 100.0}, {"sites", nlohmann::json::array({{{"status", "drilled"}}, {{"status", "skipped"}, {"cause", "enclosed"}}})}};
  const auto v = judge({bound("drill_stops", Bound::Op::Eq, 5), bound("collisions", Bound::Op::Max, 0),
                        bound("time_to_complete_s", Bound::Op::Near, 481, 1), bound("time_to_complete_s", Bound::Op::Near, 400, 10),
                        bound("completed", Bound::Op::Eq, true), bound("end_reason", Bound::Op::Eq, "time_cap"),
                        bound("driven_over_planned", Bound::Op::Max, 1.05)},
                       m);
  ASSERT_EQ(v.size(), 7u);
  EXPECT_TRUE(v[0].passed);
  EXPECT_EQ(v[0].expected, "== 5");
  EXPECT_FALSE(v[1].passed);
  EXPECT_EQ(v[1].expected, "<= 0");
  EXPECT_EQ(v[1].actual, "2");
  EXPECT_TRUE(v[2].passed);
  EXPECT_EQ(v[2].expected, "within 1 % of 481");
  EXPECT_FALSE(v[3].passed);
  EXPECT_TRUE(v[4].passed);
  EXPECT_FALSE(v[5].passed);
  EXPECT_EQ(v[5].actual, "all_sites_done");
  EXPECT_FALSE(v[6].passed);  // 1.1 > 1.05
  EXPECT_EQ(v[6].actual, "1.1");
  // a run that did not complete has no time to complete: a bound on it fails
  EXPECT_FALSE(judge({bound("time_to_complete_s", Bound::Op::Max, 1e9)}, {{"time_to_complete_s", nullptr}})[0].passed);
  // sites: one by index, the others together
  Expectation three;
  three.site = 1, three.name = "site.1", three.status = "skipped", three.cause = "enclosed";
  Expectation others;
  others.every_other_site = true, others.status = "drilled";
  const auto s = judge({three, others}, m);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_TRUE(s[0].passed);
  EXPECT_EQ(s[0].expected, "skipped (enclosed)");
  EXPECT_EQ(s[1].name, "site.0");
  EXPECT_TRUE(s[1].passed);
  three.cause = "stuck";
  EXPECT_FALSE(judge({three}, m)[0].passed);
}

TEST(Expectations, AScenarioBlockThatCouldNeverBeJudgedIsAnError) {
  testing::TempDir dir;
  const std::string head = std::string("name: t\nworld: ") + ROMIE_SOURCE_DIR + "/worlds/test-wall.yaml\nrobot: " + ROMIE_SOURCE_DIR +
                           "/robot/romie.yaml\nsites: " + ROMIE_SOURCE_DIR + "/scenarios/wall-detour.sites.csv\nexpect:\n";
  struct Case {
    std::string tail, expect;
    int line;
  };
  const std::vector<Case> cases = {
      {"  drill_stop: {eq: 2}\n", "expect.drill_stop: no such metric to expect", 6},
      {"  wall_time_s: {max: 60}\n", "wall time is never gated", 6},
      {"  end_reason: {max: 3}\n", "expect.end_reason.max: a text metric takes eq only", 6},
      {"  collisions: {eq: 0.5}\n", "expect.collisions.eq: expected a whole number", 6},
      {"  time_to_complete_s: {near: 400}\n", "expect.time_to_complete_s.tol_pct: missing", 6},
      {"  collisions: {most: 0}\n", "unknown key", 6},
      {"  sites:\n    1: {status: skipped, cause: lost}\n", "expect.sites.1.cause: expected goal_blocked", 7},
      {"  sites:\n    one: drilled\n", "expected a site index", 7},
      {"  sites:\n    0: drilled\n    0: skipped\n", "repeats the key of line 7", 8},
      {"  collisions: {max: 0, must_fail: maybe}\n", "expect.collisions.must_fail", 6},
  };
  for (const Case& c : cases) {
    try {
      load_scenario(dir.write("s.yaml", head + c.tail));
      ADD_FAILURE() << c.tail;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what() << "\nfor:\n" << c.tail;
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
  }
  const Scenario fine = load_scenario(dir.write("ok.yaml", head + "  drill_stops: {min: 1, max: 2}\n  sites: {others: drilled}\n"));
  ASSERT_EQ(fine.expectations.size(), 2u);
  EXPECT_EQ(fine.expectations[0].bounds.size(), 2u);
}

TEST(Expectations, AMustFailBoundPassesOnlyWhenItDoesNotHold) {
  Expectation e = bound("collisions", Bound::Op::Max, 0);
  e.must_fail = true;
  const Verdict caught = judge({e}, {{"collisions", 6}})[0];
  EXPECT_FALSE(caught.passed);  // the bound itself did not hold ...
  EXPECT_TRUE(caught.ok());     // ... which is what the scenario expects
  EXPECT_EQ(verdict_line(caught), "pass collisions: expected to fail <= 0, got 6");
  const Verdict missed = judge({e}, {{"collisions", 0}})[0];
  EXPECT_FALSE(missed.ok());
  EXPECT_EQ(verdict_line(missed), "FAIL collisions: expected to fail <= 0, got 0");
  // it survives metrics.json and check.json
  EXPECT_TRUE(verdict_from_json(to_json(caught)).must_fail);
  EXPECT_FALSE(verdict_from_json(to_json(judge({bound("collisions", Bound::Op::Max, 0)}, {{"collisions", 0}})[0])).must_fail);
}

}  // namespace
}  // namespace romie::sim
