// The command-line contract of DESIGN.md: JSON fields, output files and exit codes.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace {

struct Result {
  int code;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// romie with `args`, run by the shell after `prefix` (a wrapper such as timeout)
Result romie_via(const std::string& prefix, const std::string& args) {
  // ctest runs tests in parallel processes: name the capture files after this test
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string stem = ::testing::TempDir() + "/romie_" + info->test_suite_name() + "_" + info->name();
  const std::string out = stem + ".out", err = stem + ".err";
  const std::string cmd = prefix + std::string(ROMIE_BINARY) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

Result romie(const std::string& args) { return romie_via("", args); }

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/cli_" + name;
  std::ofstream(path) << text;
  return path;
}

const std::string kIty20 = std::string(ROMIE_DATA_DIR) + "/ity/ity_20.csv";

TEST(CliPlan, PrintsTheContractFields) {
  const Result r = romie("plan " + kIty20);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"solver", "objective", "metric", "n", "order", "length_m", "lower_bound_m", "time_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["n"], 20);
  EXPECT_EQ(j["order"].size(), 20u);
  EXPECT_EQ(j["order"][0], 0);
  EXPECT_EQ(j["objective"], "closed");
  EXPECT_EQ(j["solver"], "ITERATED_LIN_KERNIGHAN");
  // the optimum of ity_20 (data/ity/reference.csv, geodesic)
  EXPECT_NEAR(j["length_m"].get<double>(), 13315.048, 0.01);
  EXPECT_LE(j["lower_bound_m"].get<double>(), j["length_m"].get<double>());
  EXPECT_TRUE(j["time_limit_s"].is_null());  // the default solver's budget is a kick count
  EXPECT_EQ(j["hit_time_limit"], false);
}

// the default solver's racing trials run on --threads (0, the default: every core the process
// may use); the route and the kicks counted are the same on one thread as on three
TEST(CliPlan, TheRouteIsTheSameOnAnyNumberOfThreads) {
  const std::string ity200 = std::string(ROMIE_DATA_DIR) + "/ity/ity_200.csv";
  const auto one = nlohmann::json::parse(romie("plan " + ity200 + " --objective open --no-bound --threads 1").out);
  const auto three = nlohmann::json::parse(romie("plan " + ity200 + " --objective open --no-bound --threads 3").out);
  EXPECT_EQ(one["threads"], 1);
  EXPECT_EQ(three["threads"], 3);
  EXPECT_EQ(one["order"], three["order"]);
  EXPECT_EQ(one["iterations"], three["iterations"]);
  EXPECT_GE(nlohmann::json::parse(romie("plan " + kIty20).out)["threads"].get<int>(), 1);
}

TEST(CliPlan, IterativeSolversGetADefaultCapAndSayWhenTheyHitIt) {
  const auto gls = nlohmann::json::parse(romie("plan " + kIty20 + " --solver GLS").out);
  EXPECT_EQ(gls["time_limit_s"], 150.0);
  EXPECT_EQ(gls["hit_time_limit"], false);
  // a tabu walk of a million iterations cannot finish in a tenth of a second
  const Result r = romie("plan " + std::string(ROMIE_DATA_DIR) + "/ity/ity_200.csv --solver TS --effort 1000000 --time-limit 0.1");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto ts = nlohmann::json::parse(r.out);
  EXPECT_EQ(ts["hit_time_limit"], true);
  EXPECT_EQ(ts["status"], "time_limit");
  EXPECT_LT(ts["iterations"].get<long>(), 1000000);
}

TEST(CliPlan, HonoursObjectiveStartEndAndSolver) {
  const Result r = romie("plan " + kIty20 + " --solver SAVINGS --objective path --start 4 --end 11");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["solver"], "SAVINGS");
  EXPECT_EQ(j["order"].front(), 4);
  EXPECT_EQ(j["order"].back(), 11);
  EXPECT_EQ(j["end"], 11);
}

TEST(CliPlan, NamesTheBoundAndLetsTheAscentAloneBeChosen) {
  const std::string ity50 = std::string(ROMIE_DATA_DIR) + "/ity/ity_50.csv";
  const auto best = nlohmann::json::parse(romie("plan " + ity50).out);
  const auto ascent = nlohmann::json::parse(romie("plan " + ity50 + " --bound ascent").out);
  EXPECT_EQ(best["bound_method"], "subtour_lp");
  EXPECT_EQ(ascent["bound_method"], "one_tree_ascent");
  EXPECT_GT(best["lower_bound_m"].get<double>(), ascent["lower_bound_m"].get<double>());
  EXPECT_LE(best["lower_bound_m"].get<double>(), 18680.027);  // the optimum (data/ity/reference.csv)
}

TEST(CliPlan, WritesJsonCsvAndGeoJson) {
  const std::string dir = ::testing::TempDir();
  for (const std::string ext : {".json", ".csv", ".geojson"}) {
    const std::string path = dir + "/cli_plan_out" + ext;
    std::remove(path.c_str());
    const Result r = romie("plan " + kIty20 + " --objective open --out " + path);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string text = slurp(path);
    ASSERT_FALSE(text.empty()) << ext;
    if (ext == ".csv") {
      EXPECT_EQ(text.rfind("seq,site,lat,lon\n0,0,", 0), 0u);
      EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 21);  // header + 20 sites, open: no return
    } else if (ext == ".geojson") {
      const auto j = nlohmann::json::parse(text);
      EXPECT_EQ(j["features"][0]["geometry"]["type"], "LineString");
      EXPECT_EQ(j["features"][0]["geometry"]["coordinates"].size(), 20u);
    } else {
      EXPECT_EQ(nlohmann::json::parse(text)["order"].size(), 20u);
    }
  }
}

TEST(CliPlan, BadInputExitsWithTwoAndSaysWhere) {
  const std::string nan_file = write_temp("nan.csv", "lat,lon\n6.8,-8.1\nNaN,-8.2\n");
  struct Bad {
    std::string args, message;
  } cases[] = {
      {"plan /no/such/file.csv", "/no/such/file.csv: cannot open file"},
      {"plan " + write_temp("empty.csv", ""), "file is empty"},
      {"plan " + write_temp("noheader.csv", "6.8,-8.1\n6.9,-8.2\n"), ":1: header must name"},
      {"plan " + nan_file, nan_file + ":3: field 'lat' is not finite"},
      {"plan " + write_temp("lat.csv", "lat,lon\n6.8,-8.1\n96,-8.2\n"), ":3: lat 96"},
      {"plan " + write_temp("one.csv", "lat,lon\n6.8,-8.1\n"), "needs at least 2 sites"},
      {"plan " + kIty20 + " --solver NOPE", "--solver: unknown solver 'NOPE'"},
      {"plan " + kIty20 + " --start 20", "--start: site 20 is out of range 0..19"},
      {"plan " + kIty20 + " --objective path --end 99", "--end: objective path needs an end site in 0..19"},
      {"plan " + kIty20 + " --objective loop", "--objective: unknown objective 'loop'"},
      {"plan " + kIty20 + " --out plan.txt", "--out: unknown output type"},
      {"plan " + kIty20 + " --time-limit 0", "--time-limit: must be a positive"},
      {"plan " + kIty20 + " --effort -5", "--effort: must be 0 (the default) or more"},
      {"plan " + kIty20 + " --time-limit 1e400", "--time-limit: must be a finite number, got 1e400"},
      {"plan " + kIty20 + " --seed -1", "--seed: must be a whole number, 0 or more, got -1"},
      {"plan " + kIty20 + " --seed 18446744073709551616", "--seed: must be at most 18446744073709551615"},
      {"bench-plan " + kIty20 + " --seed 1.5", "--seed: must be a whole number, 0 or more, got 1.5"},
      {"bench-plan " + kIty20 + " --time-limit inf", "--time-limit: must be a finite number, got inf"},
      {"run scenarios/none.yaml --seed -3", "--seed: must be a whole number, 0 or more, got -3"},
      {"bench-physics --seconds 1e300", "--seconds: must be a positive number of simulated seconds, at most 1e6"},
      {"bench-plan " + kIty20 + " --solvers ,", "--solvers: names no solver"},
      {"bench-plan " + kIty20 + " --solvers PCA --reference /no/such/reference.csv",
       "/no/such/reference.csv: cannot open file (--reference)"},
      {"plan " + write_temp("commas.csv", "lat,lon\n6,88,-8,10\n6,87,-8,09\n"), ":2: expected 2 fields, found 4"},
      {"plan " + kIty20 + " --bound lp", "--bound: must be best or ascent, not 'lp'"},
      {"plan " + kIty20 + " --threads -2", "--threads: must be 0 (every core this process may use) or more"},
      {"bench-plan " + kIty20 + " --threads -1", "--threads: must be 0 (every core this process may use) or more"},
      {"plan " + kIty20 + " --solver QL --alpha 0", "--alpha: must be in (0, 1], got 0"},
      {"plan " + kIty20 + " --solver QL --alpha nan", "--alpha: must be a finite number, got nan"},
      {"plan " + kIty20 + " --solver DQL --epsilon-decay 1.5", "--epsilon-decay: must be in (0, 1], got 1.5"},
      {"plan " + kIty20 + " --solver QL --rl-params paper", "--rl-params: must be study-text or study-code, not 'paper'"},
      {"plan " + kIty20 + " --solver GLS --rl-params study-code", "applies to Q_LEARNING and DOUBLE_Q_LEARNING, not GUIDED"},
      {"plan " + kIty20 + " --gamma 0.5", "--gamma: the Q-learners' setting applies to Q_LEARNING and DOUBLE_Q_LEARNING, not the default"},
      {"bench-plan " + kIty20 + " --solvers ILK --epsilon 0.5", "--epsilon: the Q-learners' setting needs Q_LEARNING or DOUBLE_Q_LEARNING"},
      {"plan", "SITES is required"},
      {"fly", "subcommand"},
  };
  for (const auto& c : cases) {
    const Result r = romie(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

// an answer that could not be written is refused before the work, not after it
TEST(CliPlan, UnwritableOutputsAreRefusedBeforeTheWork) {
  const Result plan = romie("plan " + kIty20 + " --solver QL --out /no/such/folder/route.json");
  EXPECT_EQ(plan.code, 2);
  EXPECT_NE(plan.err.find("--out: cannot write /no/such/folder/route.json: no folder /no/such/folder"), std::string::npos)
      << plan.err;
  const Result xy = romie("plan " + write_temp("xy.csv", "x,y\n0,0\n100,0\n0,100\n") + " --out route.geojson");
  EXPECT_EQ(xy.code, 2);
  EXPECT_NE(xy.err.find("--out: GeoJSON needs lat,lon sites"), std::string::npos) << xy.err;
  EXPECT_TRUE(xy.out.empty());
  const Result bench = romie("bench-plan " + kIty20 + " --solvers PCA --markdown /no/such/folder/table.md");
  EXPECT_EQ(bench.code, 2);
  EXPECT_NE(bench.err.find("--markdown: cannot write /no/such/folder/table.md"), std::string::npos) << bench.err;
  EXPECT_EQ(bench.err.find("bench-plan: ity_20"), std::string::npos) << "ran before refusing:\n" << bench.err;
  EXPECT_TRUE(bench.out.empty());
}

TEST(CliPlan, DuplicatesAreAllowedButReported) {
  const std::string path = write_temp("dups.csv", "x,y\n0,0\n100,0\n0,0\n100,100\n");
  const Result r = romie("plan " + path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find(":4: site 2 repeats site 0"), std::string::npos) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["duplicates"].size(), 1u);
}

// the Q-learners' setting: named (the study's text by default, or its published code), any value
// overridden, and reported with the answer and in the benchmark's rows
TEST(CliPlan, TheLearnersSettingIsChosenAndReported) {
  const Result r = romie("plan " + kIty20 + " --solver QL --metric deg1e5 --objective open --rl-params study-code --no-bound");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["learning"]["setting"], "study-code");
  EXPECT_EQ(j["learning"]["alpha"], 0.9);
  EXPECT_EQ(j["learning"]["epsilon_decay"], 0.999);
  EXPECT_EQ(j["learning"]["episodes"], 2000);
  EXPECT_EQ(j["iterations"], 2000);
  EXPECT_NEAR(j["length_m"].get<double>(), 11096.19, 0.01);
  const Result custom = romie("plan " + kIty20 + " --solver DQL --objective open --rl-params study-code --alpha 0.5 --effort 300 --no-bound");
  ASSERT_EQ(custom.code, 0) << custom.err;
  const auto c = nlohmann::json::parse(custom.out);
  EXPECT_EQ(c["learning"]["setting"], "alpha 0.5, gamma 0.95, epsilon 0.7, decay 0.999, floor 0.01");
  EXPECT_EQ(c["learning"]["episodes"], 300);
  const Result text = romie("plan " + kIty20 + " --solver QL --objective open --effort 100 --no-bound");
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_EQ(nlohmann::json::parse(text.out)["learning"]["setting"], "study-text");
  const Result none = romie("plan " + kIty20 + " --solver PCA --no-bound");
  EXPECT_FALSE(nlohmann::json::parse(none.out).contains("learning"));
  const Result bench = romie("bench-plan " + kIty20 + " --solvers QL,PCA --objective open --metric deg1e5 --rl-params study-code --repeats 1");
  ASSERT_EQ(bench.code, 0) << bench.err;
  EXPECT_NE(bench.out.find("| Q_LEARNING (study-code) | 1 | 11096.2 |"), std::string::npos) << bench.out;
  EXPECT_NE(bench.out.find("| PATH_CHEAPEST_ARC | 1 |"), std::string::npos) << bench.out;
}

TEST(CliBenchPlan, PrintsOneRowPerSolverWithGaps) {
  const Result r = romie("bench-plan " + kIty20 + " --solvers PCA,EXACT,ILK --objective both --repeats 2");
  ASSERT_EQ(r.code, 0) << r.err;
  // header, separator, 3 solvers x 2 objectives
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 8);
  EXPECT_NE(r.out.find("| ity_20 | 20 | closed | geodesic | EXACT | 1 | 13315.0 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| ity_20 | 20 | open | geodesic | ITERATED_LIN_KERNIGHAN | 2 | 12226.5 |"), std::string::npos) << r.out;
}

TEST(CliSolvers, ListsEveryStudyName) {
  const Result r = romie("solvers");
  ASSERT_EQ(r.code, 0);
  for (const char* name : {"PATH_CHEAPEST_ARC", "PATH_MOST_CONSTRAINED_ARC", "LOCAL_CHEAPEST_INSERTION", "GLOBAL_CHEAPEST_ARC",
                           "LOCAL_CHEAPEST_ARC", "FIRST_UNBOUND_MIN_VALUE", "SAVINGS", "CHRISTOFIDES",
                           "PARALLEL_CHEAPEST_INSERTION", "SWEEP", "BEST_INSERTION", "GREEDY_DESCENT", "GUIDED_LOCAL_SEARCH",
                           "SIMULATED_ANNEALING", "TABU_SEARCH", "GENERIC_TABU_SEARCH", "Q_LEARNING", "DOUBLE_Q_LEARNING", "EXACT"})
    EXPECT_NE(r.out.find(std::string(name) + " "), std::string::npos) << name;
}

}  // namespace

namespace {

const std::string kSource = ROMIE_SOURCE_DIR;

// the placed field for a GIS: lon/lat polygons on a geodetic world, and never metres in a .geojson
TEST(CliWorld, WritesTheObstaclesAsGeoJsonPolygons) {
  const std::string out = ::testing::TempDir() + "/boulders.geojson";
  const Result r = romie("world " + kSource + "/worlds/ity-boulders.yaml --sites " + std::string(ROMIE_DATA_DIR) + "/ity/ity_20.csv --geojson " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto fc = nlohmann::json::parse(slurp(out));
  ASSERT_EQ(fc["features"].size(), 366u);
  for (const auto& f : fc["features"]) {
    ASSERT_EQ(f["geometry"]["type"], "Polygon");
    const auto& ring = f["geometry"]["coordinates"][0];
    EXPECT_EQ(ring.front(), ring.back());
    EXPECT_NEAR(ring[0][0].get<double>(), -8.10, 0.05);  // longitude first
    EXPECT_NEAR(ring[0][1].get<double>(), 6.87, 0.05);
  }
  const Result planar = romie("world " + kSource + "/worlds/test-wall.yaml --geojson " + ::testing::TempDir() + "/wall.geojson");
  EXPECT_EQ(planar.code, 2);
  EXPECT_NE(planar.err.find("--geojson: "), std::string::npos) << planar.err;
  EXPECT_EQ(romie("world " + kSource + "/worlds/test-wall.yaml --geojson " + ::testing::TempDir() + "/wall_local.json").code, 0);
}

TEST(CliWorld, DescribesAWorldAndARobot) {
  const Result r = romie("world " + kSource + "/worlds/ity-boulders.yaml --robot " + kSource + "/robot/romie.yaml --sites " +
                         std::string(ROMIE_DATA_DIR) + "/ity/ity_20.csv");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["world"], "ity-boulders");
  EXPECT_EQ(j["obstacles"], 366);
  EXPECT_EQ(j["obstacles_by_shape"]["sphere"], 300);
  EXPECT_EQ(j["robot"]["robot"], "romie");
  EXPECT_DOUBLE_EQ(j["robot"]["wheel_radius_m"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["robot"]["auger"]["stroke_m"].get<double>(), 0.55);
}

TEST(CliWorld, BadWorldFileIsExitTwoWithFileAndLine) {
  const std::string path = write_temp("bad_world.yaml", "name: x\nground:\n  size_m: [10, 10]\n  frictoin: 0.5\n");
  const Result r = romie("world " + path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(path + ":4: ground.frictoin: unknown key"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CliWorld, BadRobotFileIsExitTwo) {
  const std::string params = write_temp("bad_robot.yaml", "urdf: " + kSource + "/robot/romie.urdf\nwheels: {left: [nope], right: [nope]}\n");
  const Result r = romie("world " + kSource + "/worlds/ity-open.yaml --robot " + params);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(params + ":2: wheels.left: no moving joint 'nope'"), std::string::npos) << r.err;
}

TEST(CliWorld, LatLonSitesInAPlanarWorldAreBadInput) {
  const Result r = romie("world " + kSource + "/worlds/test-wall.yaml --sites " + kIty20);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("planar"), std::string::npos) << r.err;
}

TEST(CliBenchPhysics, PrintsStepsPerSecond) {
  const Result r = romie("bench-physics --world " + kSource + "/worlds/test-wall.yaml --robot " + kSource + "/robot/romie.yaml --seconds 2");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["steps"], 200);
  EXPECT_GT(j["steps_per_s"].get<double>(), 0);
  EXPECT_DOUBLE_EQ(j["sim_seconds"].get<double>(), 2.0);
  EXPECT_EQ(romie("bench-physics --seconds -1").code, 2);
  EXPECT_EQ(romie("bench-physics --world /nonexistent.yaml").code, 2);
}

}  // namespace

namespace {

TEST(CliRun, WritesTheRunDirectory) {
  const std::string out = ::testing::TempDir() + "/cli_run_blocked";
  const Result r = romie("run " + kSource + "/scenarios/blocked-site.yaml --no-render --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto m = nlohmann::json::parse(slurp(out + "/metrics.json"));
  for (const char* key : {"scenario", "seed", "completed", "end_reason", "time_to_complete_s", "drill_stops", "sites_total", "sites_skipped",
                          "distance_driven_m", "planned_length_m", "collisions", "min_clearance_m", "replans", "wall_time_s", "real_time_factor"})
    EXPECT_TRUE(m.contains(key)) << key;
  EXPECT_EQ(m["scenario"], "blocked-site");
  EXPECT_EQ(m["sites_total"], 6);
  EXPECT_EQ(nlohmann::json::parse(r.out)["drill_stops"], m["drill_stops"]);
  std::istringstream events(slurp(out + "/events.jsonl"));
  std::string line;
  int lines = 0, skips = 0;
  while (std::getline(events, line)) {
    const auto e = nlohmann::json::parse(line);
    EXPECT_TRUE(e.contains("t") && e.contains("type")) << line;
    skips += e["type"] == "skip";
    ++lines;
  }
  EXPECT_GT(lines, 10);
  EXPECT_EQ(skips, 1);
  EXPECT_EQ(slurp(out + "/trajectory.csv").substr(0, 12), "t_s,x_m,y_m,");
  const auto route = nlohmann::json::parse(slurp(out + "/route_local.json"));  // a planar world
  EXPECT_EQ(route["type"], "FeatureCollection");
  EXPECT_EQ(route["features"][0]["geometry"]["type"], "LineString");
  EXPECT_EQ(route["features"][0]["geometry"]["coordinates"].size(), 6u);  // the planned order through the six sites
}

TEST(CliRun, SeedOptionAndBadScenario) {
  const std::string out = ::testing::TempDir() + "/cli_run_seed";
  const Result r = romie("run " + kSource + "/scenarios/wall-detour.yaml --no-render --seed 42 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(out + "/metrics.json"))["seed"], 42);
  const std::string bad = write_temp("bad_scenario.yaml", "name: x\nworld: nowhere.yaml\n");
  const Result b = romie("run " + bad + " --no-render --out " + ::testing::TempDir() + "/cli_run_bad");
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("nowhere.yaml"), std::string::npos) << b.err;
}

// a planner refusal is the scenario's: named by its file and key, not by romie plan's options
TEST(CliRun, APlannerRefusalNamesTheScenarioKey) {
  const std::string scenario = write_temp("exact100.yaml", "name: exact100\nworld: " + kSource + "/worlds/ity-open.yaml\nrobot: " + kSource +
                                                               "/robot/romie.yaml\nsites: " + kSource + "/data/ity/ity_100.csv\nplanner: {solver: EXACT}\n");
  const Result r = romie("run " + scenario + " --no-render --out " + ::testing::TempDir() + "/cli_run_exact100");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(scenario + ": planner.solver: EXACT (Held-Karp) holds at most 21 sites"), std::string::npos) << r.err;
}

TEST(CliRun, AnUncompletedMissionExitsOne) {
  const std::string scenario = write_temp("capped.yaml", "name: capped\nworld: " + kSource + "/worlds/test-wall.yaml\nrobot: " + kSource +
                                                             "/robot/romie.yaml\nsites: " + kSource +
                                                             "/scenarios/wall-detour.sites.csv\nmission: {time_cap_s: 5, drill_time_s: 1}\n");
  const Result r = romie("run " + scenario + " --no-render --out " + ::testing::TempDir() + "/cli_run_capped");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["end_reason"], "time_cap");
}

}  // namespace

namespace {

TEST(CliRun, TwoProcessesWithTheSameSeedWriteTheSameRun) {
  const std::string a = ::testing::TempDir() + "/cli_run_twice_a", b = ::testing::TempDir() + "/cli_run_twice_b";
  ASSERT_EQ(romie("run " + kSource + "/scenarios/blocked-site.yaml --no-render --out " + a).code, 0);
  ASSERT_EQ(romie("run " + kSource + "/scenarios/blocked-site.yaml --no-render --out " + b).code, 0);
  EXPECT_EQ(slurp(a + "/events.jsonl"), slurp(b + "/events.jsonl"));
  EXPECT_EQ(slurp(a + "/trajectory.csv"), slurp(b + "/trajectory.csv"));
  auto ma = nlohmann::json::parse(slurp(a + "/metrics.json")), mb = nlohmann::json::parse(slurp(b + "/metrics.json"));
  for (auto* m : {&ma, &mb})
    for (const char* k : {"wall_time_s", "real_time_factor", "wall_time_breakdown_s"}) m->erase(k);
  EXPECT_EQ(ma, mb);
}

}  // namespace

namespace {

// SIGINT ends a run cleanly: exit 1, end_reason interrupted, the directory written with every
// site accounted for (a shell's `timeout -s INT` sends it after 3 s of a 50 s mission)
TEST(CliRun, AnInterruptedRunWritesWhatItDid) {
  const std::string out = ::testing::TempDir() + "/cli_run_interrupted";
  const Result r = romie_via("timeout --preserve-status -s INT 3 ", "run " + kSource + "/scenarios/ity-20-open.yaml --no-render --quiet --out " + out);
  EXPECT_EQ(r.code, 1) << r.err;
  const auto m = nlohmann::json::parse(slurp(out + "/metrics.json"));
  EXPECT_EQ(m["end_reason"], "interrupted");
  EXPECT_FALSE(m["completed"].get<bool>());
  EXPECT_TRUE(m["time_to_complete_s"].is_null());
  EXPECT_GT(m["sites_not_reached"].get<int>(), 0);
  EXPECT_EQ(m["drill_stops"].get<int>() + m["sites_skipped"].get<int>() + m["sites_not_reached"].get<int>(), 20);
}

// --dry-run runs nothing: it checks, places, warns about the site under the container with both
// files' lines, and prints what would run
TEST(CliRun, ADryRunChecksAndSaysWhatWouldRun) {
  const std::string out = ::testing::TempDir() + "/cli_run_dry";
  const Result r = romie("run " + kSource + "/scenarios/blocked-site.yaml --dry-run --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto plan = nlohmann::json::parse(r.out);
  EXPECT_EQ(plan["sites"], 6);
  EXPECT_EQ(plan["sites_against_obstacles"], 1);
  EXPECT_EQ(plan["inputs"].size(), 5u);
  EXPECT_NE(r.err.find("blocked-site.sites.csv:5: site 3 lies inside obstacle 'container' ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("test-blocked.yaml:"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // a scenario with a repeated site is refused, naming both lines
  const std::string sites = write_temp("twice.csv", "x,y\n0,0\n20,0\n0,0\n");
  const std::string twice = write_temp("twice.yaml", "world: " + kSource + "/worlds/test-wall.yaml\nrobot: " + kSource + "/robot/romie.yaml\nsites: " + sites + "\n");
  const Result d = romie("run " + twice + " --dry-run");
  EXPECT_EQ(d.code, 2);
  EXPECT_NE(d.err.find(sites + ":4: site 2 repeats site 0 (line 2)"), std::string::npos) << d.err;
  // and a name that would leave out/
  const std::string escape = write_temp("escape.yaml", "name: ../../etc\nworld: " + kSource + "/worlds/test-wall.yaml\nrobot: " + kSource +
                                                          "/robot/romie.yaml\nsites: " + kSource + "/scenarios/wall-detour.sites.csv\n");
  const Result e = romie("run " + escape + " --dry-run");
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find(escape + ":1: name: '../../etc' is not a run name"), std::string::npos) << e.err;
}

}  // namespace

namespace {

// expectations decide romie run's exit code when a scenario has them: each verdict printed and
// written into metrics.json
TEST(CliRun, ExpectationsArePrintedWrittenAndDecideTheExitCode) {
  const std::string out = ::testing::TempDir() + "/cli_run_expect";
  const Result r = romie("run " + kSource + "/scenarios/blocked-site.yaml --no-render --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("romie run: pass site.3: expected skipped (enclosed), got skipped (enclosed)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("romie run: pass drill_stops: expected == 5, got 5"), std::string::npos) << r.err;
  const auto m = nlohmann::json::parse(slurp(out + "/metrics.json"));
  ASSERT_EQ(m["expectations"].size(), 6u + 1u + 5u);  // six metrics, site 3, the five others
  for (const auto& v : m["expectations"]) EXPECT_TRUE(v["passed"].get<bool>()) << v;
  const std::string head = "world: " + kSource + "/worlds/test-wall.yaml\nrobot: " + kSource + "/robot/romie.yaml\nsites: " + kSource +
                           "/scenarios/wall-detour.sites.csv\nmission: {time_cap_s: 5, drill_time_s: 1}\n";
  // a run that completed but missed an expectation fails ...
  const Result missed = romie("run " + write_temp("missed.yaml", head + "expect: {drill_stops: {eq: 2}}\n") + " --no-render --out " +
                              ::testing::TempDir() + "/cli_run_missed");
  EXPECT_EQ(missed.code, 1) << missed.err;
  EXPECT_NE(missed.err.find("romie run: FAIL drill_stops: expected == 2, got 1"), std::string::npos) << missed.err;
  // ... and a capped run that expects to be capped passes
  const Result capped = romie("run " + write_temp("capped_ok.yaml", head + "expect: {completed: {eq: false}, end_reason: {eq: time_cap}}\n") +
                              " --no-render --out " + ::testing::TempDir() + "/cli_run_capped_ok");
  EXPECT_EQ(capped.code, 0) << capped.err;
}

}  // namespace
