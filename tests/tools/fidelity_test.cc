// The fidelity oracle's judgement (tools/model_fidelity.h) on records that agree and on records
// that differ in each way it checks, and `romie fidelity` end to end on a bundled scenario.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "temp_files.h"
#include "tools/model_fidelity.h"
#include "tools/romie_process.h"

namespace romie::tools {
namespace {

using nlohmann::json;

json record(double time_s, double distance_m, const std::string& site1_reason = "") {
  json sites = json::array({{{"site", 0}, {"status", "drilled"}}});
  if (site1_reason.empty()) sites.push_back({{"site", 1}, {"status", "drilled"}});
  else sites.push_back({{"site", 1}, {"status", "skipped"}, {"reason", site1_reason}});
  return {{"completed", true}, {"drill_stops", site1_reason.empty() ? 2 : 1}, {"sites_skipped", site1_reason.empty() ? 0 : 1},
          {"sites_not_reached", 0}, {"collisions", 0}, {"sim_time_s", time_s}, {"distance_driven_m", distance_m}, {"sites", sites}};
}

TEST(ModelFidelity, RunsWithinTheToleranceAndTheSameOutcomesAgree) {
  const FidelityComparison c = compare_runs("a", record(1000, 500), record(1019, 495.5), 2.0);
  EXPECT_TRUE(c.agrees());
  EXPECT_NEAR(c.time_change_pct, 1.9, 1e-9);
  EXPECT_NEAR(c.distance_change_pct, -0.9, 1e-9);
  EXPECT_NE(fidelity_line(c).find("AGREE  a"), std::string::npos) << fidelity_line(c);
}

TEST(ModelFidelity, TimeOrDistanceBeyondTheToleranceDiffers) {
  const FidelityComparison slow = compare_runs("a", record(1000, 500), record(1021, 500), 2.0);
  ASSERT_EQ(slow.differences.size(), 1u);
  EXPECT_EQ(slow.differences[0], "time 2.10 % (tolerance 2.0 %)");
  const FidelityComparison shorter = compare_runs("a", record(1000, 500), record(1000, 489), 2.0);
  ASSERT_EQ(shorter.differences.size(), 1u);
  EXPECT_EQ(shorter.differences[0], "distance -2.20 % (tolerance 2.0 %)");
  EXPECT_TRUE(compare_runs("a", record(1000, 500), record(1021, 500), 2.5).agrees());
}

TEST(ModelFidelity, ASiteSkippedOnOneModelOrForAnotherReasonDiffers) {
  const FidelityComparison skipped = compare_runs("a", record(1000, 500), record(1000, 500, "stuck: no progress after 3 recoveries"), 2.0);
  EXPECT_FALSE(skipped.agrees());
  EXPECT_NE(std::find(skipped.differences.begin(), skipped.differences.end(), "drill_stops 2 -> 1"), skipped.differences.end());
  EXPECT_NE(std::find(skipped.differences.begin(), skipped.differences.end(), "site 1 drilled -> skipped: stuck: no progress after 3 recoveries"),
            skipped.differences.end());
  const FidelityComparison reason = compare_runs("a", record(1000, 500, "no path: the site is enclosed by sensed obstacles"),
                                                 record(1000, 500, "stuck: no progress after 3 recoveries"), 2.0);
  ASSERT_EQ(reason.differences.size(), 1u);
  EXPECT_EQ(reason.differences[0].rfind("site 1 skipped: no path", 0), 0u) << reason.differences[0];
}

TEST(ModelFidelity, ADifferentCollisionCountDiffers) {
  json more = record(1000, 500);
  more["collisions"] = 2;
  const FidelityComparison c = compare_runs("a", record(1000, 500), more, 2.0);
  ASSERT_EQ(c.differences.size(), 1u);
  EXPECT_EQ(c.differences[0], "collisions 0 -> 2");
}

TEST(CliFidelity, RunsBothModelsAndJudgesTheRayCastOneAgainstTheMultibody) {
  testing::TempDir dir;
  const auto r = testing::romie("fidelity " ROMIE_SOURCE_DIR "/scenarios/blocked-site.yaml --jobs 2 --out " + dir.path("f"), dir);
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("AGREE  blocked-site"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\n1 agree, 0 differ\n"), std::string::npos) << r.out;
  const json f = json::parse(testing::read_file(dir.path("f/fidelity.json")));
  EXPECT_EQ(f["agree"], 1);
  EXPECT_EQ(f["scenarios"][0]["scenario"], "blocked-site");
  const json mb = json::parse(testing::read_file(dir.path("f/multibody/blocked-site/metrics.json")));
  const json rc = json::parse(testing::read_file(dir.path("f/raycast/blocked-site/metrics.json")));
  EXPECT_EQ(mb["robot_model"], "multibody");
  EXPECT_EQ(rc["robot_model"], "raycast");
  // a tolerance that the two runs' times do not meet makes the scenario differ, and exit 1
  const auto tight = testing::romie("fidelity " ROMIE_SOURCE_DIR "/scenarios/blocked-site.yaml --jobs 2 --tolerance-pct 0.1 --out " + dir.path("f"), dir, "t");
  EXPECT_EQ(tight.code, 1) << tight.out << tight.err;
  EXPECT_NE(tight.out.find("DIFFER blocked-site"), std::string::npos) << tight.out;
  const auto bad = testing::romie("fidelity " ROMIE_SOURCE_DIR "/scenarios/blocked-site.yaml --tolerance-pct -1 --out " + dir.path("g"), dir, "b");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("--tolerance-pct"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace romie::tools
