// Sweep files: the product of the axes in file order with stable ids from the values alone,
// exclusions, a seeded sample kept in order, and mistakes named by the sweep file's line and key.
#include "sim/mission/sweep.h"

#include <set>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "temp_files.h"

namespace romie::sim {
namespace {

const std::string kBase = ROMIE_SOURCE_DIR "/scenarios/wall-detour.yaml";

std::string sweep_text(const std::string& rest) { return "scenario: " + kBase + "\n" + rest; }

TEST(SweepFile, TheAxesProductInFileOrderWithIdsFromTheValuesAlone) {
  testing::TempDir dir;
  const Sweep w = load_sweep(dir.write("speeds.sweep.yaml", sweep_text("axes:\n  seed: [1, 2, 3]\n  mission.max_speed_mps: [0.8, 1.0]\n")));
  EXPECT_EQ(w.name, "speeds");
  EXPECT_EQ(w.product, 6u);
  ASSERT_EQ(w.variants.size(), 6u);
  // the last axis varies fastest
  EXPECT_EQ(w.variants[0].values, (std::vector<std::string>{"1", "0.8"}));
  EXPECT_EQ(w.variants[1].values, (std::vector<std::string>{"1", "1.0"}));
  EXPECT_EQ(w.variants[5].values, (std::vector<std::string>{"3", "1.0"}));
  EXPECT_EQ(w.variants[1].overrides[1].text(), "mission.max_speed_mps=1.0");
  std::set<std::string> ids;
  for (const SweepVariant& v : w.variants) {
    EXPECT_EQ(v.id.size(), 11u);
    EXPECT_EQ(v.id[0], 'v');
    ids.insert(v.id);
  }
  EXPECT_EQ(ids.size(), 6u);
  // the same values give the same id in another file with another axis order of values
  const Sweep again = load_sweep(dir.write("other.sweep.yaml", sweep_text("axes:\n  seed: [3, 1]\n  mission.max_speed_mps: [1.0]\n")));
  ASSERT_EQ(again.variants.size(), 2u);
  EXPECT_EQ(again.variants[0].id, w.variants[5].id);  // seed 3, 1.0
  EXPECT_EQ(again.variants[1].id, w.variants[1].id);  // seed 1, 1.0
  // and each variant loads as the base with its values set
  const Scenario s = load_scenario(w.scenario, w.variants[4].overrides);
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.mission.max_speed_mps, 0.8);
}

TEST(SweepFile, ExclusionsLeaveCombinationsOutAndASampleIsSeededAndInOrder) {
  testing::TempDir dir;
  const Sweep w = load_sweep(dir.write("x.sweep.yaml", sweep_text("axes:\n  seed: [1, 2, 3, 4]\n  mission.drill_time_s: [30, 60]\n"
                                                                  "exclude:\n  - {seed: 2, mission.drill_time_s: 60}\n  - {seed: 4}\n")));
  ASSERT_EQ(w.variants.size(), 5u);  // 8, less (2, 60), less both of seed 4
  for (const SweepVariant& v : w.variants) {
    EXPECT_NE(v.values[0], "4");
    EXPECT_FALSE(v.values[0] == "2" && v.values[1] == "60");
  }
  const std::string text = sweep_text("axes:\n  seed: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n  mission.drill_time_s: [30, 60, 90]\nsample: {count: 7, seed: 3}\n");
  const Sweep a = load_sweep(dir.write("a.sweep.yaml", text)), b = load_sweep(dir.write("b.sweep.yaml", text));
  ASSERT_EQ(a.variants.size(), 7u);
  EXPECT_EQ(a.product, 30u);
  for (std::size_t k = 0; k < 7; ++k) EXPECT_EQ(a.variants[k].id, b.variants[k].id);
  for (std::size_t k = 1; k < 7; ++k) EXPECT_LT(a.variants[k - 1].index, a.variants[k].index);  // in the product's order
  const Sweep c = load_sweep(dir.write("c.sweep.yaml", text.substr(0, text.size() - 3) + "4}\n"));
  std::set<std::string> ids_a, ids_c;
  for (std::size_t k = 0; k < 7; ++k) ids_a.insert(a.variants[k].id), ids_c.insert(c.variants[k].id);
  EXPECT_NE(ids_a, ids_c);  // another seed, another sample
}

TEST(SweepFile, MistakesNameTheSweepFilesLineAndKey) {
  testing::TempDir dir;
  struct Case {
    std::string text, expect;
    int line;  // 0: not checked
  };
  const std::vector<Case> cases = {
      {sweep_text("axes:\n  mission.max_speed_mps: [0.8, 9]\n"), "axes.mission.max_speed_mps: the value 9 does not load with", 3},
      {sweep_text("axes:\n  mission.max_sped: [1]\n"), "unknown key", 3},
      {sweep_text("axes:\n  seed: []\n"), "axes.seed: expected a non-empty list of values", 3},
      {sweep_text("axes:\n  seed: [1, 1]\n"), "the value 1 is listed twice", 3},
      {sweep_text("axes: {seed: [1]}\nexclude:\n  - {world_seed: 1}\n"), "exclude.world_seed: is not one of the axes", 4},
      {sweep_text("axes: {seed: [1]}\nexclude:\n  - {seed: 1}\n"), "exclude: leaves no variant", 4},
      {sweep_text("axes: {seed: [1]}\nsample: {count: 0}\n"), "sample.count", 3},
      {sweep_text("axis: {seed: [1]}\n"), "axis: unknown key", 0},
      {sweep_text("name: ../up\naxes: {seed: [1]}\n"), "name: '../up' is not a run name", 2},
      {"scenario: nowhere.yaml\naxes: {seed: [1]}\n", "cannot open", 0},
  };
  for (const Case& c : cases) {
    const std::string path = dir.write("bad.sweep.yaml", c.text);
    try {
      load_sweep(path);
      ADD_FAILURE() << c.text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
      if (c.line > 0) {
        EXPECT_EQ(e.where(), path) << e.what();
        EXPECT_EQ(e.line(), c.line) << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace romie::sim
