#include "sim/mission/mission.h"

#include <algorithm>
#include <map>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/test_scenarios.h"
#include "temp_files.h"

namespace romie::sim {
namespace {

const std::string kScenarios = ROMIE_SOURCE_DIR "/scenarios";

int count(const RunRecord& r, const std::string& type) {
  int n = 0;
  for (const Event& e : r.events) n += e.type() == type;
  return n;
}

nlohmann::json without_wall_times(const Metrics& metrics) {
  nlohmann::json m = metrics.to_json();
  for (const char* k : {"wall_time_s", "real_time_factor", "wall_time_breakdown_s"}) m.erase(k);
  return m;
}

// the run had expectations from its scenario and met them all (else the ones it missed)
::testing::AssertionResult met_its_expectations(const RunRecord& r) {
  if (r.metrics.verdicts.empty()) return ::testing::AssertionFailure() << "the scenario has no expectations";
  std::string missed;
  for (const Verdict& v : r.metrics.verdicts)
    if (!v.passed) missed += v.name + ": expected " + v.expected + ", got " + v.actual + "\n";
  if (!missed.empty()) return ::testing::AssertionFailure() << missed;
  return ::testing::AssertionSuccess();
}

TEST(Mission, ABlockedSiteIsSkippedWithItsReasonAndTheRestDrilled) {
  const Scenario s = load_scenario(kScenarios + "/blocked-site.yaml");
  const RunRecord r = run_mission(s, s.seed);
  EXPECT_TRUE(met_its_expectations(r));
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.metrics.drill_stops, 5);
  EXPECT_EQ(r.metrics.sites_skipped(), 1);
  const SiteOutcome& skipped = r.sites[std::find_if(r.sites.begin(), r.sites.end(), [](const SiteOutcome& o) { return o.status == SiteStatus::Skipped; }) - r.sites.begin()];
  EXPECT_EQ(skipped.site, 3);
  ASSERT_TRUE(skipped.skip.has_value());
  EXPECT_EQ(skipped.skip->cause, SkipCause::Enclosed);  // the container is seen whole before the site is reached
  EXPECT_EQ(r.metrics.to_json()["skipped"][0]["reason"], "no path: the site is enclosed by sensed obstacles");
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_GE(r.metrics.replans, 1);
  EXPECT_EQ(count(r, "skip"), 1);
  EXPECT_GE(count(r, "replan"), 1);
  EXPECT_EQ(count(r, "drill_start"), 5);
  EXPECT_EQ(count(r, "drill_end"), 5);
  // every other site drilled, none twice
  std::vector<int> drilled;
  for (const SiteOutcome& site : r.sites)
    if (site.status == SiteStatus::Drilled) drilled.push_back(site.site);
  std::sort(drilled.begin(), drilled.end());
  EXPECT_EQ(drilled, (std::vector<int>{0, 1, 2, 4, 5}));
  ASSERT_EQ(r.metrics.sites.size(), 6u);
  EXPECT_EQ(r.metrics.sites[0].site, 0);
  for (std::size_t i = 1; i < 6; ++i) EXPECT_GE(r.metrics.sites[i].time_s, r.metrics.sites[i - 1].time_s);
  // drilling is stationary: the stepped time plus the drill holds is the whole time
  const double holds = 5 * (60 + 2 * s.robot.auger.stroke_m / s.robot.auger.feed_speed_mps);
  EXPECT_NEAR(r.metrics.driving_time_s + holds, r.metrics.time_to_complete_s, 1.0);
}

TEST(Mission, SameScenarioAndSeedGiveIdenticalRuns) {
  const Scenario s = load_scenario(kScenarios + "/blocked-site.yaml");
  const RunRecord a = run_mission(s, 5), b = run_mission(s, 5);
  EXPECT_EQ(without_wall_times(a.metrics), without_wall_times(b.metrics));
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) EXPECT_EQ(a.events[i].to_json(), b.events[i].to_json()) << i;
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  EXPECT_EQ(a.trajectory.back().x, b.trajectory.back().x);
  // another seed is another run (lidar noise), with the same outcome
  const RunRecord c = run_mission(s, 6);
  EXPECT_NE(a.trajectory.back().x, c.trajectory.back().x);
  EXPECT_EQ(c.metrics.drill_stops, 5);
}

TEST(Mission, GoesRoundAWall) {
  const Scenario s = load_scenario(kScenarios + "/wall-detour.yaml");
  const RunRecord r = run_mission(s, s.seed);
  EXPECT_TRUE(met_its_expectations(r));
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.metrics.drill_stops, 2);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_GT(r.metrics.distance_driven_m, 25.0);  // 20 m straight through the wall
  EXPECT_GT(r.metrics.min_clearance_m, 0.2);
}

TEST(Mission, AClosedRouteComesBackToTheStartPastTheBlockedSite) {
  testing::TempDir dir;
  std::string text = testing::read_file(kScenarios + "/blocked-site.yaml");
  text.replace(text.find("objective: open"), 15, "objective: closed");
  text.replace(text.find("../worlds"), 9, ROMIE_SOURCE_DIR "/worlds");
  text.replace(text.find("../robot"), 8, ROMIE_SOURCE_DIR "/robot");
  text.replace(text.find("blocked-site.sites.csv"), 22, kScenarios + "/blocked-site.sites.csv");
  const Scenario s = load_scenario(dir.write("closed.yaml", text));
  const RunRecord r = run_mission(s, s.seed);
  EXPECT_TRUE(r.completed) << r.metrics.end.text();
  EXPECT_EQ(r.metrics.drill_stops, 5);
  EXPECT_EQ(r.metrics.sites_skipped(), 1);
  EXPECT_EQ(count(r, "return_start"), 1);
  const TrajectorySample& end = r.trajectory.back();
  EXPECT_LT(std::hypot(end.x - s.sites_xy[0].x(), end.y - s.sites_xy[0].y()), s.mission.site_tolerance_m + 0.1);
}

TEST(Mission, HittingTheTimeCapEndsTheRunUncompleted) {
  testing::TempDir dir;
  const Scenario s = load_scenario(dir.write("capped.yaml", testing::wall_detour_capped_at("20")));
  const RunRecord r = run_mission(s, 1);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.metrics.end.cause, EndCause::TimeCap);
  EXPECT_LE(r.metrics.time_to_complete_s, 20.0 + 1e-9 + 40);  // the first drill (40 s) may end past it
}

// a scenario may order its sites with a Q-learner in the setting of the study's published code;
// the plan event names the setting
TEST(Mission, AQLearnerPlansInTheScenariosSetting) {
  testing::TempDir dir;
  std::string text = testing::wall_detour_capped_at("5");
  const std::string planner_line = "planner: {objective: open, start_site: 0}";
  text.replace(text.find(planner_line), planner_line.size(), "planner: {solver: DOUBLE_Q_LEARNING, rl_params: study-code}");
  const Scenario s = load_scenario(dir.write("ql.yaml", text));
  EXPECT_EQ(s.mission.learning.alpha, 0.9);
  EXPECT_EQ(s.mission.learning.episodes, 2000);
  const RunRecord r = run_mission(s, 1);
  ASSERT_EQ(count(r, "plan"), 1);
  for (const Event& e : r.events)
    if (const auto* plan = e.as<PlanEvent>()) {
      EXPECT_EQ(plan->solver, "DOUBLE_Q_LEARNING");
      EXPECT_EQ(plan->learning, "study-code");
    }
}

TEST(ScenarioFile, KeysSetFromOutsideOverTheFileAndTheirMistakesNameTheSetting) {
  const std::string boulders = kScenarios + "/boulder-field.yaml";
  const Scenario base = load_scenario(boulders);
  const Scenario s = load_scenario(boulders, {parse_override("mission.max_speed_mps=0.6"), parse_override("seed=7"),
                                              parse_override("snapshots.cameras=[overview, chase]"), parse_override("obstacle_density=0.5"),
                                              parse_override("navigation.grid_size_m=30")});
  EXPECT_EQ(s.mission.max_speed_mps, 0.6);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.snapshots.cameras, (std::vector<std::string>{"overview", "chase"}));
  EXPECT_EQ(s.navigation.grid.size_m, 30);  // a map the file does not have is made
  ASSERT_EQ(base.world.fields.size(), 1u);
  EXPECT_EQ(base.world.fields[0].count, 300);
  EXPECT_EQ(s.world.fields[0].count, 150);  // half the boulders on the same area
  EXPECT_EQ(s.overrides.size(), 5u);
  EXPECT_EQ(base.mission.drill_time_s, s.mission.drill_time_s);  // the rest as the file has it
  struct Case {
    std::string set, expect;
  };
  for (const Case& c : std::vector<Case>{{"mission.max_speed_mps=9", "--set: mission.max_speed_mps=9: mission.max_speed_mps: must be in [0, 1.2], got 9"},
                                         {"mission.max_sped=1", "--set: mission.max_sped=1: mission.max_sped: unknown key"},
                                         {"planner.solver=NOPE", "--set: planner.solver=NOPE: planner.solver: unknown solver 'NOPE'"},
                                         {"seed.x=1", "--set: seed.x: seed is not a map"},
                                         {"seed=[1", "--set: seed: the value '[1' is not YAML"},
                                         {"mission..x=1", "is not a dotted key"},
                                         {"=1", "expected KEY=VALUE"}}) {
    try {
      load_scenario(boulders, {parse_override(c.set)});
      ADD_FAILURE() << c.set;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
    }
  }
}

TEST(ScenarioFile, BadScenariosNameTheLineAndKey) {
  testing::TempDir dir;
  const std::string head = std::string("name: t\nworld: ") + ROMIE_SOURCE_DIR + "/worlds/test-wall.yaml\nrobot: " + ROMIE_SOURCE_DIR +
                           "/robot/romie.yaml\nsites: " + kScenarios + "/wall-detour.sites.csv\n";
  struct Case {
    std::string tail, expect;
    int line;
  };
  const std::vector<Case> cases = {
      {"planner: {solver: NOPE}\n", "unknown solver", 5},
      {"planner: {objective: sideways}\n", "planner.objective", 5},
      {"planner: {start_site: 7}\n", "start_site", 5},
      {"planner: {solver: QL, rl_params: paper}\n", "planner.rl_params: expected study-text or study-code", 5},
      {"planner: {solver: ILK, rl_params: study-code}\n", "applies to the solvers Q_LEARNING and DOUBLE_Q_LEARNING only", 5},
      {"mission:\n  drill_time_s: -3\n", "drill_time_s", 6},
      {"mission:\n  drilltime: 3\n", "unknown key", 6},
      {"sensing: {lidar_layers: 3, lidar_vertical_fov_deg: 0}\n", "sensing.lidar_vertical_fov_deg: several layers", 5},
      {"physics: {robot_model: rigid}\n", "physics.robot_model: expected multibody or raycast, not 'rigid'", 5},
      {"physics:\n  solver_iterations: 0\n", "physics.solver_iterations", 6},
      {"physics: {robot: raycast}\n", "unknown key", 5},
      {"navigation: {local_planner: dwa}\n", "navigation.local_planner: unknown local planner 'dwa' (known: astar)", 5},
      {"navigation:\n  controller: mpc\n", "navigation.controller: unknown controller 'mpc' (known: regulated_pure_pursuit)", 6},
      {"snapshots:\n  overlays: [map, costmap]\n", "snapshots.overlays: unknown overlay 'costmap' (known: map, lidar)", 6},
      {"snapshots: {cameras: [top]}\n", "snapshots.cameras: unknown camera 'top' (known: overview, follow, chase)", 5},
  };
  for (const Case& c : cases) {
    const std::string path = dir.write("s.yaml", head + c.tail);
    try {
      load_scenario(path);
      ADD_FAILURE() << c.tail;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
      EXPECT_EQ(e.line(), c.line) << e.what();
      EXPECT_EQ(e.where(), path);
    }
  }
  // a start under the wall of test-wall.yaml
  const std::string sites = dir.write("under_wall.csv", "x,y\n10.2,3\n30,0\n");
  try {
    load_scenario(dir.write("w.yaml", std::string("world: ") + ROMIE_SOURCE_DIR + "/worlds/test-wall.yaml\nrobot: " + ROMIE_SOURCE_DIR +
                                           "/robot/romie.yaml\nsites: " + sites + "\n"));
    ADD_FAILURE() << "a start inside the wall loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), sites);
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("obstacle 'wall'"), std::string::npos) << e.what();
  }
  // world_seed gives another layout of the generated obstacles
  const std::string base = std::string("world: ") + ROMIE_SOURCE_DIR + "/worlds/ity-boulders.yaml\nrobot: " + ROMIE_SOURCE_DIR +
                           "/robot/romie.yaml\nsites: " + ROMIE_DATA_DIR + "/ity/ity_20.csv\n";
  const Scenario plain = load_scenario(dir.write("p.yaml", base)), reseeded = load_scenario(dir.write("r.yaml", base + "world_seed: 5\n"));
  EXPECT_EQ(plain.world.fields[0].seed, 1u);
  EXPECT_NE(reseeded.world.fields[0].seed, plain.world.fields[0].seed);
  EXPECT_NE(place_obstacles(reseeded.world, reseeded.sites_xy)[10].centre, place_obstacles(plain.world, plain.sites_xy)[10].centre);
  // lat/lon sites on a planar world
  const std::string geo = dir.write("g.yaml", std::string("world: ") + ROMIE_SOURCE_DIR + "/worlds/test-wall.yaml\nrobot: " + ROMIE_SOURCE_DIR +
                                                  "/robot/romie.yaml\nsites: " + ROMIE_DATA_DIR + "/ity/ity_20.csv\n");
  EXPECT_THROW(load_scenario(geo), InputError);
}

// the targets of the Ity scenarios: a few minutes of simulated driving each, about a minute of
// wall time in a Release build (the sanitizer run leaves them out: ctest -E Long)
TEST(MissionLong, Ity20OpenDrillsEverySite) {
  const Scenario s = load_scenario(kScenarios + "/ity-20-open.yaml");
  const RunRecord r = run_mission(s, s.seed);
  EXPECT_TRUE(met_its_expectations(r));
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.metrics.drill_stops, 20);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_EQ(r.metrics.sites_skipped(), 0);
  // the robot drives about the planned route: not much longer, never shorter than its straight legs allow
  EXPECT_LT(r.metrics.distance_driven_m, 1.05 * r.metrics.planned_length_m);
}

TEST(MissionLong, Ity20BouldersDrillsEverySiteWithoutCollision) {
  const Scenario s = load_scenario(kScenarios + "/ity-20-boulders.yaml");
  const RunRecord r = run_mission(s, s.seed);
  EXPECT_TRUE(met_its_expectations(r));
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.metrics.drill_stops, 20);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_EQ(r.metrics.sites_skipped(), 0);
}

TEST(MissionLong, DenseBoulderFieldWithoutCollision) {
  const Scenario s = load_scenario(kScenarios + "/boulder-field.yaml");
  const RunRecord r = run_mission(s, s.seed);
  EXPECT_TRUE(met_its_expectations(r));
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.metrics.drill_stops, 7);
  EXPECT_EQ(r.metrics.collisions, 0);
}

}  // namespace
}  // namespace romie::sim

namespace romie::sim {
namespace {

// with only the level lidar ring (0.75 m up) the low boulders of the dense field are invisible:
// the robot runs into them, and the stuck detector and recoveries must bring every leg to an end
TEST(Mission, BlindToLowBouldersTheRobotRecoversOrSkipsWithinBounds) {
  testing::TempDir dir;
  std::string text = testing::read_file(kScenarios + "/boulder-field.yaml");
  text.replace(text.find("../worlds"), 9, ROMIE_SOURCE_DIR "/worlds");
  text.replace(text.find("../robot"), 8, ROMIE_SOURCE_DIR "/robot");
  text.replace(text.find("boulder-field.sites.csv"), 23, kScenarios + "/boulder-field.sites.csv");
  text.replace(text.find("mission:"), 8, "sensing: {lidar_layers: 1, lidar_vertical_fov_deg: 0}\nmission:");
  const Scenario s = load_scenario(dir.write("blind.yaml", text));
  ASSERT_EQ(s.robot.lidar.layers, 1);
  const RunRecord r = run_mission(s, s.seed);
  EXPECT_TRUE(r.completed);  // every site drilled or skipped, within the time cap
  EXPECT_GT(count(r, "collision"), 0);
  EXPECT_GT(count(r, "stuck"), 0);
  EXPECT_EQ(count(r, "stuck"), count(r, "recovery"));
  EXPECT_EQ(r.metrics.drill_stops + static_cast<int>(r.metrics.sites_skipped()), 7);
  // at most max_recoveries per leg: a stuck leg that runs out of them is skipped, with that reason
  std::map<int, int> per_site;
  for (const Event& e : r.events)
    if (const auto* recovery = e.as<RecoveryEvent>()) {
      EXPECT_LE(++per_site[recovery->site], s.mission.max_recoveries);
    }
  for (const SiteOutcome& o : r.sites) EXPECT_EQ(o.skip.has_value(), o.status == SiteStatus::Skipped);
}

}  // namespace
}  // namespace romie::sim
