// What romie check reports: results through JSON and back, JUnit read back by an XML parser as a
// CI system reads it, the totals line and exit code, and the first difference of two records.
#include <filesystem>

#include <gtest/gtest.h>
#include <pugixml.hpp>

#include "common/input_error.h"
#include "sim/report/check_result.h"
#include "sim/report/junit.h"
#include "sim/report/records_diff.h"
#include "temp_files.h"

namespace romie::sim {
namespace {

Verdict verdict(const std::string& name, bool passed, const std::string& expected, const std::string& actual, bool must_fail = false) {
  Verdict v;
  v.name = name;
  v.passed = passed;
  v.expected = expected;
  v.actual = actual;
  v.must_fail = must_fail;
  return v;
}

std::vector<ScenarioResult> three_results() {
  ScenarioResult pass;
  pass.index = 0, pass.name = "blocked-site", pass.path = "scenarios/blocked-site.yaml", pass.run_directory = "out/check/blocked-site";
  pass.status = CheckStatus::Passed, pass.drill_stops = 5, pass.sites_total = 6, pass.sites_skipped = 1, pass.sim_time_s = 481.4;
  pass.verdicts = {verdict("drill_stops", true, "== 5", "5"), verdict("collisions", false, "<= 0", "6", true)};
  ScenarioResult fail = pass;
  fail.index = 1, fail.name = "corridor & <co>", fail.status = CheckStatus::Failed;
  fail.verdicts = {verdict("drill_stops", false, "== 3", "2"), verdict("site.2", true, "drilled", "drilled")};
  ScenarioResult bad;
  bad.index = 2, bad.name = "bad", bad.path = "scenarios/bad.yaml", bad.status = CheckStatus::BadInput;
  bad.error = "scenarios/bad.yaml:3: robot: x.yaml: cannot open file\x1b[0m";
  return {pass, fail, bad};
}

TEST(CheckReport, ResultsRoundTripThroughJson) {
  for (const ScenarioResult& r : three_results()) {
    const ScenarioResult back = result_from_json(to_json(r), "check.json");
    EXPECT_EQ(to_json(back), to_json(r));
  }
  EXPECT_THROW(result_from_json({{"name", "x"}}, "check.json"), InputError);
  nlohmann::json wrong = to_json(three_results()[0]);
  wrong["status"] = "fine";
  EXPECT_THROW(result_from_json(wrong, "check.json"), InputError);
}

TEST(CheckReport, TotalsAndExitCodeTakeTheWorst) {
  const std::vector<ScenarioResult> r = three_results();
  EXPECT_EQ(totals_line(r), "1 passed, 1 failed, 1 error");
  EXPECT_EQ(exit_code(r), 2);
  EXPECT_EQ(exit_code({r[0], r[1]}), 1);
  EXPECT_EQ(exit_code({r[0]}), 0);
  EXPECT_EQ(totals_line({r[0]}), "1 passed, 0 failed");
  ScenarioResult crashed = r[2];
  crashed.status = CheckStatus::Crashed;
  EXPECT_EQ(exit_code({r[2], crashed}), 3);
  EXPECT_NE(summary_line(r[1]).find("FAIL drill_stops: expected == 3, got 2"), std::string::npos) << summary_line(r[1]);
  EXPECT_EQ(summary_line(r[0]).rfind("PASS  blocked-site", 0), 0u) << summary_line(r[0]);
}

TEST(CheckReport, JunitHasASuitePerScenarioAndACasePerExpectation) {
  const std::string xml = junit_xml(three_results(), "0.1.0+gtest");
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(xml.c_str())) << xml;
  const pugi::xml_node all = doc.child("testsuites");
  EXPECT_EQ(all.attribute("tests").as_int(), 5);
  EXPECT_EQ(all.attribute("failures").as_int(), 1);
  EXPECT_EQ(all.attribute("errors").as_int(), 1);
  std::vector<std::string> suites;
  for (pugi::xml_node s : all.children("testsuite")) suites.push_back(s.attribute("name").value());
  EXPECT_EQ(suites, (std::vector<std::string>{"blocked-site", "corridor & <co>", "bad"}));
  const pugi::xml_node first = all.child("testsuite");
  EXPECT_STREQ(first.find_child_by_attribute("property", "name", "run_directory").attribute("value").value(), "");
  EXPECT_STREQ(first.child("properties").find_child_by_attribute("property", "name", "run_directory").attribute("value").value(),
               "out/check/blocked-site");
  // the must_fail bound that did not hold passes
  const pugi::xml_node caught = first.find_child_by_attribute("testcase", "name", "collisions");
  EXPECT_FALSE(caught.child("failure"));
  EXPECT_STREQ(caught.child_value("system-out"), "expected to fail <= 0, got 6");
  const pugi::xml_node failing = first.next_sibling("testsuite").find_child_by_attribute("testcase", "name", "drill_stops");
  EXPECT_STREQ(failing.child("failure").attribute("message").value(), "expected == 3, got 2");
  EXPECT_STREQ(failing.attribute("classname").value(), "corridor & <co>");
  const pugi::xml_node error = all.last_child().child("testcase").child("error");
  EXPECT_STREQ(error.attribute("type").value(), "bad_input");
  // the terminal colour code became '?': XML 1.0 has no place for it
  EXPECT_STREQ(error.attribute("message").value(), "scenarios/bad.yaml:3: robot: x.yaml: cannot open file?[0m");
}

TEST(CheckReport, TheFirstDifferenceOfTwoRecordsIsNamed) {
  testing::TempDir dir;
  const std::string events = "{\"t\":0.0,\"type\":\"plan\"}\n{\"site\":1,\"t\":12.5,\"type\":\"drill_start\"}\n";
  const std::string metrics = R"({"drill_stops": 1, "wall_time_s": 1.5, "real_time_factor": 9})";
  for (const char* run : {"a", "b"}) {
    dir.write(std::string(run) + "/events.jsonl", events);
    dir.write(std::string(run) + "/trajectory.csv", "t_s,x_m\n0.000,0.000\n0.100,0.050\n");
    dir.write(std::string(run) + "/metrics.json", metrics);
  }
  EXPECT_EQ(first_difference(dir.path("a"), dir.path("b")), std::nullopt);
  // wall time is not a record's difference, nor are the documents that show it
  dir.write("b/metrics.json", R"({"drill_stops": 1, "wall_time_s": 2.5, "real_time_factor": 4})");
  dir.write("a/report.html", "<p>wall 1.5 s</p>");
  dir.write("b/report.html", "<p>wall 2.5 s</p>");
  dir.write("b/summary.md", "| wall_time_s | 2.5 |");
  EXPECT_EQ(first_difference(dir.path("a"), dir.path("b")), std::nullopt);
  dir.write("b/events.jsonl", "{\"t\":0.0,\"type\":\"plan\"}\n{\"site\":2,\"t\":12.5,\"type\":\"drill_start\"}\n");
  const auto e = first_difference(dir.path("a"), dir.path("b"));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->rfind("events.jsonl line 2 (\"drill_start\" at t 12.5 s): ", 0), 0u) << *e;
  dir.write("b/events.jsonl", events);
  dir.write("b/trajectory.csv", "t_s,x_m\n0.000,0.000\n0.100,0.051\n");
  EXPECT_EQ(first_difference(dir.path("a"), dir.path("b")).value_or("").rfind("trajectory.csv line 3 (sample at t 0.100 s)", 0), 0u);
  dir.write("b/trajectory.csv", "t_s,x_m\n0.000,0.000\n0.100,0.050\n");
  dir.write("b/metrics.json", R"({"drill_stops": 2, "wall_time_s": 1.5})");
  EXPECT_EQ(first_difference(dir.path("a"), dir.path("b")), "metrics.json /drill_stops differs");
  dir.write("b/metrics.json", metrics);
  dir.write("b/sites.csv", "id,x,y\n");
  EXPECT_EQ(first_difference(dir.path("a"), dir.path("b")), "sites.csv is only in the second run");
}

}  // namespace
}  // namespace romie::sim
