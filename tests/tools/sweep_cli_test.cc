// romie sweep: --list names the variants (JSON for a matrix); --run runs a shard of them and skips
// a variant whose record is there for the same inputs, values and build; a record of another
// build runs again; shards merged give the one-process table; merge refuses a mix of a sweep
// and a scenario list.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "temp_files.h"
#include "tools/romie_process.h"

namespace {

namespace fs = std::filesystem;
using romie::testing::read_file;
using romie::testing::romie;
using romie::testing::TempDir;

std::string sweep_file(const TempDir& dir) {
  return dir.write("seeds.sweep.yaml", "scenario: " ROMIE_SOURCE_DIR "/scenarios/wall-detour.yaml\naxes:\n  seed: [1, 2, 3]\n");
}

TEST(CliSweep, RunsShardsSkipsWhatIsRecordedAndMergesToTheOneProcessTable) {
  TempDir dir;
  const std::string sweep = sweep_file(dir);
  const auto list = romie("sweep " + sweep + " --list --json", dir, "l");
  ASSERT_EQ(list.code, 0) << list.err;
  const nlohmann::json variants = nlohmann::json::parse(list.out);
  ASSERT_EQ(variants.size(), 3u);
  EXPECT_EQ(variants[1]["values"]["seed"], "2");

  const auto one = romie("sweep " + sweep + " --run --jobs 2 --out " + dir.path("one"), dir, "one");
  ASSERT_EQ(one.code, 0) << one.out << one.err;
  EXPECT_NE(one.out.find("3 passed, 0 failed"), std::string::npos) << one.out;
  const std::string table = read_file(dir.path("one/sweep.csv"));
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "id,seed,status,completed,sim_time_s,time_to_complete_s,drill_stops,sites_skipped,collisions,distance_driven_m,sites_total");
  for (const auto& v : variants) {
    EXPECT_NE(table.find(v["id"].get<std::string>() + "," + v["values"]["seed"].get<std::string>() + ",passed,true,"), std::string::npos) << table;
    // each run says how to run it again
    const nlohmann::json m = nlohmann::json::parse(read_file(dir.path("one/" + v["id"].get<std::string>() + "/metrics.json")));
    EXPECT_NE(m["command"].get<std::string>().find("--set seed=" + v["values"]["seed"].get<std::string>()), std::string::npos) << m["command"];
  }
  EXPECT_NE(read_file(dir.path("one/report.html")).find("Statistics per axis value"), std::string::npos);

  // run again: all recorded; a record from another build is run again
  const auto again = romie("sweep " + sweep + " --run --out " + dir.path("one"), dir, "again");
  EXPECT_NE(again.out.find("3 variants already had their record"), std::string::npos) << again.out;
  const std::string first = dir.path("one/" + variants[0]["id"].get<std::string>() + "/metrics.json");
  nlohmann::json m = nlohmann::json::parse(read_file(first));
  m["romie"]["version"] = "0.0.1+gother";
  std::ofstream(first) << m.dump(2);
  const auto stale = romie("sweep " + sweep + " --run --out " + dir.path("one"), dir, "stale");
  EXPECT_NE(stale.out.find("2 variants already had their record"), std::string::npos) << stale.out;
  EXPECT_EQ(read_file(dir.path("one/sweep.csv")), table);  // the same run again, the same row

  // two shards merged: the same table
  for (const char* k : {"1", "2"}) ASSERT_LE(romie("sweep " + sweep + " --run --shard " + std::string(k) + "/2 --out " + dir.path(std::string("s") + k), dir, k).code, 1);
  const auto merged = romie("merge " + dir.path("s1") + " " + dir.path("s2") + " --out " + dir.path("merged"), dir, "m");
  ASSERT_EQ(merged.code, 0) << merged.out << merged.err;
  EXPECT_EQ(read_file(dir.path("merged/sweep.csv")), table);
  EXPECT_EQ(read_file(dir.path("merged/sweep-stats.csv")), read_file(dir.path("one/sweep-stats.csv")));
  EXPECT_NE(read_file(dir.path("merged/report.html")).find("<h1>Sweep seeds "), std::string::npos);  // the sweep's name, from check.json

  // a scenario check's results do not merge with a sweep's
  ASSERT_EQ(romie("check " + std::string(ROMIE_SOURCE_DIR) + "/scenarios/wall-detour.yaml --out " + dir.path("c"), dir, "c").code, 0);
  const auto mix = romie("merge " + dir.path("s1") + " " + dir.path("c"), dir, "mix");
  EXPECT_EQ(mix.code, 2);
  EXPECT_NE(mix.err.find("ran a scenario list"), std::string::npos) << mix.err;
}

TEST(CliSweep, ABadSweepIsBadInputBeforeAnythingRuns) {
  TempDir dir;
  const std::string bad = dir.write("bad.sweep.yaml", "scenario: " ROMIE_SOURCE_DIR "/scenarios/wall-detour.yaml\naxes:\n  mission.max_speed_mps: [0.5, 7]\n");
  const auto r = romie("sweep " + bad + " --run --out " + dir.path("o"), dir, "b");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.sweep.yaml:3: axes.mission.max_speed_mps: the value 7 does not load"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path("o")));
  EXPECT_EQ(romie("sweep " + bad + " --list --run", dir, "c").code, 2);
}

}  // namespace
