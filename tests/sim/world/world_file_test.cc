#include "sim/world/world_description.h"

#include <cmath>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "planner/sites.h"
#include "temp_files.h"

namespace romie::sim {
namespace {

const std::string kWorlds = ROMIE_SOURCE_DIR "/worlds";

std::vector<Eigen::Vector2d> ity_sites(const WorldDescription& w, int n) {
  const planner::SiteSet s = planner::load_sites(ROMIE_DATA_DIR "/ity/ity_" + std::to_string(n) + ".csv");
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < s.size(); ++i) out.push_back(w.to_local(s.a[i], s.b[i]));
  return out;
}

double gap(const Obstacle& o, const Eigen::Vector2d& p) { return (o.centre.head<2>() - p).norm() - o.footprint_radius(); }

TEST(WorldFile, ItyOpenHasAnOriginAndNoObstacles) {
  const WorldDescription w = load_world(kWorlds + "/ity-open.yaml");
  ASSERT_TRUE(w.origin.has_value());
  EXPECT_TRUE(place_obstacles(w, {}).empty());
  EXPECT_DOUBLE_EQ(w.ground_max.x() - w.ground_min.x(), 4000);
  // every Ity site lies on the ground, within 1.7 km of the origin
  for (const Eigen::Vector2d& p : ity_sites(w, 1000)) {
    EXPECT_TRUE(w.inside_ground(p));
    EXPECT_LT(p.cwiseAbs().maxCoeff(), 1700);
  }
  const Eigen::Vector2d back = w.to_geodetic(w.to_local(6.88, -8.11));
  EXPECT_NEAR(back.x(), 6.88, 1e-9);  // 0.1 mm: the tangent plane sits a few mm off the ellipsoid here
  EXPECT_NEAR(back.y(), -8.11, 1e-9);
}

TEST(WorldFile, ItyBouldersKeepsClearOfTheScenarioSites) {
  const WorldDescription w = load_world(kWorlds + "/ity-boulders.yaml");
  const std::vector<Eigen::Vector2d> sites = ity_sites(w, 100);
  const std::vector<Obstacle> obstacles = place_obstacles(w, sites);
  ASSERT_EQ(obstacles.size(), 6u + 300u + 60u);
  for (std::size_t i = 0; i < obstacles.size(); ++i) EXPECT_EQ(obstacles[i].id, static_cast<int>(i));
  EXPECT_EQ(obstacles[0].name, "drill-rig");
  for (std::size_t i = 6; i < obstacles.size(); ++i)
    for (const Eigen::Vector2d& s : sites) ASSERT_GE(gap(obstacles[i], s), 3.0) << obstacles[i].name;
  // the equipment stands well away from every Ity site (it is not kept clear by the generator)
  for (int i = 0; i < 6; ++i)
    for (const Eigen::Vector2d& s : ity_sites(w, 1000)) ASSERT_GT(gap(obstacles[i], s), 50.0) << obstacles[i].name;
}

TEST(WorldFile, LayoutIsAFunctionOfTheSeed) {
  testing::TempDir dir;
  const std::string text = testing::read_file(kWorlds + "/ity-boulders.yaml");
  const WorldDescription a = load_world(kWorlds + "/ity-boulders.yaml");
  std::string reseeded = text;
  reseeded.replace(reseeded.find("seed: 1"), 7, "seed: 9");
  const WorldDescription b = load_world(dir.write("w.yaml", reseeded));
  const auto first = place_obstacles(a, {}), again = place_obstacles(a, {}), other = place_obstacles(b, {});
  ASSERT_EQ(first.size(), other.size());
  int moved = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].centre, again[i].centre);
    EXPECT_EQ(first[i].size, again[i].size);
    moved += first[i].centre != other[i].centre;
  }
  EXPECT_EQ(moved, 300);  // the boulders (seed 1 -> 9) moved; the rocks (seed 2) and equipment did not
}

TEST(WorldFile, DensityAroundSitesAndExplicitShapes) {
  testing::TempDir dir;
  const std::string path = dir.write("w.yaml", R"(
name: pads
ground: {size_m: [400, 400], friction: 0.6}
start: {xy: [1, 2], yaw_deg: 90}
obstacles:
  - {name: tank, cylinder: [1.5, 2.5], xy: [50, 50]}
  - {sphere: 0.8, xy: [-50, 20], z: 0.2}
generate:
  - {name: scatter, shape: box, density_per_ha: 2, size: [0.5, 1.0], height: [0.5, 1.0], keep_out_m: 4}
  - {name: debris, shape: cylinder, count: 40, size: [0.1, 0.3], keep_out_m: 3, around_sites_m: 15, seed: 4}
)");
  const WorldDescription w = load_world(path);
  EXPECT_DOUBLE_EQ(w.ground_friction, 0.6);
  ASSERT_TRUE(w.start.has_value());
  EXPECT_NEAR((*w.start)[2], M_PI / 2, 1e-12);
  EXPECT_EQ(w.fields[0].count, 32);  // 2 per hectare over 16 ha
  const std::vector<Eigen::Vector2d> sites{{100, 100}, {-100, -80}, {1, 2}};
  const auto obstacles = place_obstacles(w, sites);
  ASSERT_EQ(obstacles.size(), 2u + 32u + 40u);
  EXPECT_DOUBLE_EQ(obstacles[0].centre.z(), 1.25);  // a cylinder rests on the ground
  EXPECT_DOUBLE_EQ(obstacles[1].centre.z(), 0.2);
  for (std::size_t i = 34; i < obstacles.size(); ++i) {
    double nearest = 1e9;
    for (const auto& s : sites) nearest = std::min(nearest, (obstacles[i].centre.head<2>() - s).norm());
    EXPECT_LE(nearest, 15.0);
    for (const auto& s : sites) EXPECT_GE(gap(obstacles[i], s), 3.0);
  }
}

// a world file with one line changed; returns the error it gives
InputError world_error(const std::string& text) {
  testing::TempDir dir;
  const std::string path = dir.write("bad.yaml", text);
  try {
    place_obstacles(load_world(path), {{0, 0}});
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), path);
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("", 0, "");
}

TEST(WorldFile, BadFilesNameTheLineAndKey) {
  struct Case {
    std::string text, expect;
    int line;
  };
  const std::vector<Case> cases = {
      {"name: x\ngound: {size_m: [10, 10]}\n", "unknown key", 2},
      {"name: x\nground: {size_m: [10, -1]}\n", "ground.size_m", 2},
      {"name: x\nground:\n  friction: .nan\n", "finite", 3},
      {"name: x\nobstacles:\n  - {box: [1, 2], xy: [0, 0]}\n", "3 numbers", 3},
      {"name: x\nobstacles:\n  - {box: [1, 1, 1], xy: [0, 0], at: {lat: 1, lon: 2}}\n", "exactly one of", 3},
      {"name: x\nobstacles:\n  - {sphere: 1, at: {lat: 6.8, lon: -8.1}}\n", "origin", 3},
      {"name: x\nobstacles:\n  - {cone: 1, xy: [0, 0]}\n", "unknown key", 3},
      {"name: x\nobstacles:\n  - {box: [1, 1, 1], xy: [900, 0]}\n", "outside the ground", 3},
      {"name: x\ngenerate:\n  - {shape: pyramid, count: 3}\n", "expected sphere, box or cylinder", 3},
      {"name: x\ngenerate:\n  - {count: 3, density_per_ha: 1}\n", "exactly one of count", 3},
      {"name: x\ngenerate:\n  - {count: 3, size: [0.5, 0.2]}\n", "min <= max", 3},
      {"name: x\nground: {size_m: [10, 10]}\ngenerate:\n  - {count: 50, size: [0.5, 0.5], keep_out_m: 20}\n", "placed only 0 of 50", 4},
      {"name: x\norigin: {lat: 95, lon: 0}\n", "lat: must be in [-90, 90]", 2},
      {"name: [unclosed\n", "YAML syntax", 2},
      // sizes capped for the whole world, arithmetic checked before it can overflow
      {"name: x\ngenerate:\n  - {count: 600000}\n  - {count: 600000}\n", "more than 1000000 obstacles", 4},
      {"name: x\nground: {size_m: [100000, 100000]}\ngenerate:\n  - {density_per_ha: 10000}\n", "more than 1000000 obstacles", 4},
      {"name: x\ngenerate:\n  - {count: 3, area: {min_xy: [-1e200, 0], max_xy: [1e200, 10]}}\n", "within the ground", 3},
      {"name: x\nname: y\n", "repeats the key of line 1", 2},
      {"name: x\nsites: nowhere.csv\n", "sites: nowhere.csv: cannot open file", 2},
  };
  for (const Case& c : cases) {
    const InputError e = world_error(c.text);
    EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what() << "\nfor:\n" << c.text;
    EXPECT_EQ(e.line(), c.line) << e.what();
  }
}

TEST(WorldFile, TheItyFieldWith300BouldersInFiveLines) {  // the example of worlds/README.md
  testing::TempDir dir;
  const WorldDescription w = load_world(dir.write("five.yaml", R"(origin: {lat: 6.87484, lon: -8.10309}
ground: {size_m: [4000, 4000]}
generate:
  - {name: boulder, count: 300, size: [0.2, 0.6], area: {min_xy: [-1750, -1750], max_xy: [1750, 1750]}}
)"));
  const auto obstacles = place_obstacles(w, {});
  ASSERT_EQ(obstacles.size(), 300u);
  for (const Obstacle& o : obstacles) {
    EXPECT_EQ(o.shape, ShapeKind::Sphere);
    EXPECT_GE(o.size.x(), 0.2);
    EXPECT_LT(o.size.x(), 0.6);
    EXPECT_LE(o.centre.head<2>().cwiseAbs().maxCoeff(), 1750);
  }
}

TEST(WorldFile, FootprintDistanceOfARotatedBox) {
  Obstacle o;
  o.shape = ShapeKind::Box;
  o.size = {4, 2, 1};
  o.centre = {10, 0, 0.5};
  o.yaw = M_PI / 2;  // its 4 m side now runs along y
  EXPECT_DOUBLE_EQ(o.footprint_distance({10, 1.5}), 0.0);
  EXPECT_NEAR(o.footprint_distance({13, 0}), 2.0, 1e-12);   // 3 m from the centre, 1 m half-width
  EXPECT_NEAR(o.footprint_distance({10, 5}), 3.0, 1e-12);   // 2 m half-length
  EXPECT_NEAR(o.footprint_distance({14, 6}), std::hypot(3.0, 4.0), 1e-12);
}

TEST(WorldFile, MissingFileIsNamed) {
  try {
    load_world("/nonexistent/world.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "/nonexistent/world.yaml");
  }
}

}  // namespace
}  // namespace romie::sim
