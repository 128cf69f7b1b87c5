// A scenario's sites given as a field polygon: read, gridded and placed like a site file's, with
// errors that name the scenario's line and key (or the GeoJSON file and member).
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/mission/scenario.h"
#include "temp_files.h"

namespace romie::sim {
namespace {

const std::string kHead = std::string("name: grid\nworld: ") + ROMIE_SOURCE_DIR + "/worlds/test-wall.yaml\nrobot: " + ROMIE_SOURCE_DIR +
                          "/robot/romie.yaml\n";

TEST(SiteGridScenario, InlineXyPolygonWithAHoleAndAKeepOut) {
  testing::TempDir dir;
  const Scenario s = load_scenario(dir.write("s.yaml", kHead + R"(sites:
  polygon:
    xy: [[0, 0], [40, 0], [40, 40], [0, 40]]
    holes: [[[10, 10], [20, 10], [20, 20], [10, 20]]]
  spacing_m: 10
  keep_out:
    - xy: [[30, 30], [40, 30], [40, 40], [30, 40]]
)"));
  EXPECT_TRUE(s.sites_from_grid);
  EXPECT_EQ(s.sites.size(), 14);  // 16 cells, one in the hole, one in the keep-out
  ASSERT_EQ(s.sites_xy.size(), 14u);
  for (const Eigen::Vector2d& p : s.sites_xy) {
    EXPECT_FALSE(p.x() == 15 && p.y() == 15);
    EXPECT_FALSE(p.x() == 35 && p.y() == 35);
  }
}

TEST(SiteGridScenario, AGeoJsonFieldIsAnInputWithItsHash) {
  const Scenario s = load_scenario(std::string(ROMIE_SOURCE_DIR) + "/scenarios/ity-grid.yaml");
  EXPECT_TRUE(s.sites.geographic());
  EXPECT_EQ(s.sites.size(), 20);
  bool polygon = false;
  for (const InputFile& f : s.inputs) polygon = polygon || (f.role == "sites_polygon" && f.sha256.size() == 64);
  EXPECT_TRUE(polygon);
}

TEST(SiteGridScenario, MistakesNameTheScenarioLineAndKey) {
  testing::TempDir dir;
  struct Case {
    std::string sites, expect;
    int line;
  };
  const std::vector<Case> cases = {
      {"sites:\n  polygon: {xy: [[0, 0], [40, 0], [40, 40]]}\n", "sites.spacing_m: missing", 5},
      {"sites:\n  polygon: {xy: [[0, 0], [40, 0]]}\n  spacing_m: 10\n", "sites.polygon.xy: expected a list of at least 3 vertices", 5},
      {"sites:\n  polygon: {xy: [[0, 0], [4, 0], [4, 4], [0, 4]]}\n  spacing_m: 10\n", "too small for one site at 10 m spacing", 5},
      {"sites:\n  polygon: {xy: [[0, 0], [40, 40], [40, 0], [0, 40]]}\n  spacing_m: 10\n", "not a valid polygon", 5},
      {"sites:\n  polygon: {xy: [[0, 0], [40, 0], [40, x]]}\n  spacing_m: 10\n", "expected a number, got 'x'", 5},
      {"sites:\n  polygon: nowhere.geojson\n  spacing_m: 10\n", "nowhere.geojson: cannot open", 5},
      {"sites:\n  polygon: {lat_lon: [[6.87, -8.1], [6.871, -8.1], [6.871, -8.09]]}\n  spacing_m: 10\n", "lat/lon sites need a world with an origin", 5},
      {"sites:\n  polygon: {xy: [[0, 0], [40, 0], [40, 40]]}\n  spacing: 10\n", "unknown key", 6},
  };
  for (const Case& c : cases) {
    try {
      load_scenario(dir.write("s.yaml", kHead + c.sites));
      ADD_FAILURE() << c.sites;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what() << "\nfor:\n" << c.sites;
      EXPECT_EQ(e.line(), c.line) << e.what();
    }
  }
}

}  // namespace
}  // namespace romie::sim
