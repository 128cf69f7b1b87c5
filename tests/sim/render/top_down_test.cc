// Frames read back as pixels: the robot's colour where its pose projects, the ground's where
// nothing is, each site's status colour at its place; the same records give the same PNG bytes;
// both GL backends draw; an unknown backend is an error, not a fallback; a run's frames are
// listed and readable.
#include "sim/render/top_down.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/render/chase.h"
#include "sim/render/png_file.h"
#include "sim/report/map_geojson.h"
#include "sim/report/overlay_file.h"
#include "sim/report/run_directory.h"
#include "sim/report/scene_file.h"
#include "temp_files.h"

namespace romie::sim {
namespace {

bool is(const Image& img, const Eigen::Vector2d& px, Rgb8 c, int tol = 12) {
  const int x = static_cast<int>(std::floor(px.x())), y = static_cast<int>(std::floor(px.y()));
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return false;
  const std::uint8_t* p = img.at(x, y);
  return std::abs(p[0] - c.r) <= tol && std::abs(p[1] - c.g) <= tol && std::abs(p[2] - c.b) <= tol;
}

std::string rgb(const Image& img, const Eigen::Vector2d& px) {
  const std::uint8_t* p = img.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
  return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]);
}

// blocked-site run once into a directory, with its frames (osmesa)
struct BlockedRun {
  testing::TempDir dir;
  std::string run_dir = dir.path("blocked");
  Scenario scenario = load_scenario(ROMIE_SOURCE_DIR "/scenarios/blocked-site.yaml");
  RunRecord run = run_to_directory(scenario, 1, run_dir, {}, "--out", nullptr, "osmesa");
  Scene scene = read_scene(run_dir);
};

const BlockedRun& blocked() {
  static const BlockedRun r;
  return r;
}

TEST(Frames, PixelsShowTheRobotTheGroundAndEachSitesStatus) {
  const BlockedRun& b = blocked();
  auto ctx = make_gl_context("osmesa");
  EXPECT_NE(ctx->renderer().find("llvmpipe"), std::string::npos) << ctx->renderer();
  const double end = b.scene.end_t;
  const TopDownView view = overview_view(b.scene, 1280, 720);
  const Image img = render_top_down(*ctx, b.scene, end, view);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);
  const SceneSample pose = b.scene.pose_at(end);
  EXPECT_TRUE(is(img, view.pixel({pose.x, pose.y}), palette::kRobot)) << rgb(img, view.pixel({pose.x, pose.y}));
  // the ground: the first grid cell's middle that is far from every site, the track and the panels
  const double step = grid_step_m(view);
  bool found = false;
  for (double y = view.centre.y() - 3 * step; y <= view.centre.y() + 3 * step && !found; y += step)
    for (double x = view.centre.x() - 5 * step; x <= view.centre.x() + 5 * step && !found; x += step) {
      const Eigen::Vector2d c((std::floor(x / step) + 0.5) * step, (std::floor(y / step) + 0.5) * step);
      bool clear = true;
      for (const SceneSite& s : b.scene.sites) clear = clear && (s.xy - c).norm() > step / 2;
      for (const SceneSample& t : b.scene.trajectory) clear = clear && (Eigen::Vector2d(t.x, t.y) - c).norm() > step / 2;
      for (const auto& o : b.scene.obstacles) clear = clear && (o.outline[0] - c).norm() > step;
      const Eigen::Vector2d px = view.pixel(c);
      if (!clear || px.y() < 100 || px.y() > 500 || px.x() < 300 || px.x() > 1000) continue;
      found = true;
      EXPECT_TRUE(is(img, px, palette::kGround, 2)) << rgb(img, px);
    }
  EXPECT_TRUE(found);
  // at the end: site 3 skipped, the rest drilled (the robot stands on the last one)
  for (int i = 0; i < static_cast<int>(b.scene.sites.size()); ++i) {
    if ((b.scene.sites[i].xy - Eigen::Vector2d(pose.x, pose.y)).norm() < 20 * view.metres_per_px()) continue;
    const Eigen::Vector2d at = view.pixel(b.scene.sites[i].xy) + Eigen::Vector2d(0, 4);  // off the skip cross
    EXPECT_TRUE(is(img, at, i == 3 ? palette::kSkipped : palette::kDrilled)) << "site " << i << ": " << rgb(img, at);
  }
  // at the start every site is still to do
  const Image start = render_top_down(*ctx, b.scene, 0, view);
  for (int i = 1; i < static_cast<int>(b.scene.sites.size()); ++i)
    EXPECT_TRUE(is(start, view.pixel(b.scene.sites[i].xy) + Eigen::Vector2d(0, 4), palette::kToDo)) << "site " << i;
}

TEST(Frames, TheSameRecordsGiveTheSamePngBytesOnEitherBackend) {
  const BlockedRun& b = blocked();
  const double t = b.scene.end_t / 2;
  auto osmesa = make_gl_context("osmesa");
  const TopDownView follow = follow_view(b.scene, t, 640, 360);
  const std::string first = png_bytes(render_top_down(*osmesa, b.scene, t, follow));
  EXPECT_EQ(png_bytes(render_top_down(*osmesa, b.scene, t, follow)), first);
  auto egl = make_gl_context("egl");
  EXPECT_EQ(egl->backend(), "egl");
  EXPECT_NE(egl->renderer().find("llvmpipe"), std::string::npos) << egl->renderer();
  const Image e = render_top_down(*egl, b.scene, t, follow);
  EXPECT_EQ(e.width, 640);
  // the PNG reads back as the image it was made of
  testing::TempDir dir;
  write_png(dir.path("f.png"), e);
  EXPECT_EQ(read_png(dir.path("f.png")).rgb, e.rgb);
  EXPECT_THROW(read_png(dir.write("bad.png", "not a png")), RenderError);
}

TEST(Frames, ARunWritesItsScheduleOfFramesAndListsThem) {
  const BlockedRun& b = blocked();
  const nlohmann::json index = nlohmann::json::parse(testing::read_file(b.run_dir + "/frames/frames.json"));
  // start, five drill stops, one skip, the end
  ASSERT_EQ(index.size(), 8u) << index.dump(1);
  std::map<std::string, int> kinds;
  for (const auto& f : index) {
    ++kinds[f["kind"]];
    const Image img = read_png(b.run_dir + "/" + f["file"].get<std::string>());
    EXPECT_EQ(img.width, 1280);
    EXPECT_EQ(img.height, 720);
  }
  EXPECT_EQ(kinds["start"], 1);
  EXPECT_EQ(kinds["drill"], 5);
  EXPECT_EQ(kinds["skip"], 1);
  EXPECT_EQ(kinds["end"], 1);
  EXPECT_TRUE(std::filesystem::exists(b.run_dir + "/frames/000-start-overview.png"));
  const nlohmann::json m = nlohmann::json::parse(testing::read_file(b.run_dir + "/metrics.json"));
  EXPECT_EQ(m["renderer"]["backend"], "osmesa");
  EXPECT_NE(m["renderer"]["gl_renderer"].get<std::string>().find("llvmpipe"), std::string::npos);
}

TEST(Frames, TheChaseCameraSeesTheRobotAndTheSitesInTheirColours) {
  const BlockedRun& b = blocked();
  auto ctx = make_gl_context("osmesa");
  // on the way to site 2, with sites 0 and 1 drilled behind and site 2 ahead still to do
  const double t = (b.scene.sites[1].t_done + b.scene.sites[2].t_done) / 2 - 20;
  const Image img = render_chase(*ctx, b.scene, t, 1280, 720);
  const SceneSample pose = b.scene.pose_at(t);
  // the chassis' top, in the middle of base_link's footprint
  const double top = [&] {
    double z = 0;
    for (const SceneShape& s : b.scene.robot)
      if (s.kind == SceneShape::Kind::Box && !s.auger) z = std::max(z, s.pose.translation().z());
    return z;
  }();
  const Eigen::Vector2d robot = chase_pixel(b.scene, t, 1280, 720, {pose.x, pose.y, top});
  EXPECT_NEAR(robot.x(), 640, 40);  // the camera follows it
  int magenta = 0;
  for (int dy = -6; dy <= 6; ++dy)
    for (int dx = -6; dx <= 6; ++dx) magenta += is(img, robot + Eigen::Vector2d(dx, dy), palette::kRobot, 60);
  EXPECT_GT(magenta, 40) << rgb(img, robot);
  // the ground ahead and to the side, where nothing stands
  const Eigen::Vector3d ahead(std::cos(pose.yaw), std::sin(pose.yaw), 0), side(-ahead.y(), ahead.x(), 0);
  const Eigen::Vector3d empty = Eigen::Vector3d(pose.x, pose.y, 0) + 3 * ahead + 2.5 * side;
  bool clear = true;
  for (const SceneSite& s : b.scene.sites) clear = clear && (s.xy - empty.head<2>()).norm() > 2;
  for (const SceneObstacle& o : b.scene.obstacles) clear = clear && (o.outline[0] - empty.head<2>()).norm() > 4;
  if (clear) {
    const Eigen::Vector2d px = chase_pixel(b.scene, t, 1280, 720, empty);
    EXPECT_TRUE(is(img, px, palette::kGround, 3) || is(img, px, palette::kGrid, 3)) << rgb(img, px);
  }
  // the same records give the same bytes
  EXPECT_EQ(png_bytes(render_chase(*ctx, b.scene, t, 1280, 720)), png_bytes(img));
}

TEST(Frames, TheAugerGoesDownAndUpAtItsFeedSpeedDuringEachDrillStop) {
  const BlockedRun& b = blocked();
  const Scene& s = b.scene;
  ASSERT_EQ(s.drill_stops.size(), 5u);  // five drilled, one skipped
  const double stroke = s.auger_drop_m, feed = s.auger_feed_s;
  ASSERT_GT(stroke, 0);
  ASSERT_NEAR(feed, b.scenario.robot.auger.stroke_m / b.scenario.robot.auger.feed_speed_mps, 1e-3);
  const auto [start, end] = s.drill_stops[0];
  EXPECT_NEAR(end - start, 2 * feed + b.scenario.mission.drill_time_s, 1e-3);
  EXPECT_EQ(s.auger_extension(start - 1), 0);
  EXPECT_NEAR(s.auger_extension(start + feed / 2), stroke / 2, 1e-6);
  EXPECT_NEAR(s.auger_extension((start + end) / 2), stroke, 1e-9);
  EXPECT_NEAR(s.auger_extension(end - feed / 4), stroke / 4, 1e-6);
  EXPECT_EQ(s.auger_extension(end + 1), 0);
  // the chase camera draws it where it is: the same moment with the auger up (no drill stops
  // known) is the same frame at the stop's start and another one mid-drill
  auto ctx = make_gl_context("osmesa");
  Scene up = s;
  up.drill_stops.clear();
  EXPECT_EQ(png_bytes(render_chase(*ctx, s, start, 640, 360)), png_bytes(render_chase(*ctx, up, start, 640, 360)));
  EXPECT_NE(png_bytes(render_chase(*ctx, s, (start + end) / 2, 640, 360)), png_bytes(render_chase(*ctx, up, (start + end) / 2, 640, 360)));
}

// a point clear of what is drawn over the overlays at t: the driven track (2 px), the sites'
// discs and the robot
bool clear_of_track_and_sites(const Scene& s, double t, const Eigen::Vector2d& p) {
  for (const SceneSample& q : s.trajectory)
    if (q.t <= t && (Eigen::Vector2d(q.x, q.y) - p).norm() < 0.3) return false;
  for (const SceneSite& site : s.sites)
    if ((site.xy - p).norm() < 2) return false;
  const SceneSample r = s.pose_at(t);
  return (Eigen::Vector2d(r.x, r.y) - p).norm() > 1.5;
}

TEST(Frames, OverlaysShowTheMapAndTheScanTheRunRecordedAtEachFrame) {
  const BlockedRun& b = blocked();
  const std::map<long, SceneOverlay> overlays = read_overlays(b.run_dir);
  // one record per frame time (the last drill stop and the end share one), each frame drawn with it
  const nlohmann::json index = nlohmann::json::parse(testing::read_file(b.run_dir + "/frames/frames.json"));
  for (const auto& f : index) {
    EXPECT_EQ(overlays.count(overlay_key(f["t"].get<double>())), 1u) << f;
    EXPECT_EQ(f.value("overlay", false), true) << f;
  }
  EXPECT_EQ(overlays.size(), 7u);
  // at the skip, the map holds the container's faces: every occupied voxel on or by an obstacle
  double skip_t = 0;
  for (const auto& f : index)
    if (f["kind"] == "skip") skip_t = f["t"].get<double>();
  const SceneOverlay& at_skip = overlays.at(overlay_key(skip_t));
  ASSERT_TRUE(at_skip.map && at_skip.lidar);
  ASSERT_GT(at_skip.occupied.size(), 20u);
  for (const SceneOverlay::Voxel& v : at_skip.occupied) {
    bool inside_grown = false;  // within 0.3 m of a footprint's bounding box
    for (const Obstacle& o : b.run.obstacles) {
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = -lo;
      for (const Eigen::Vector2d& p : footprint_outline(o)) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      inside_grown = inside_grown || ((v.centre.head<2>().array() > lo.array() - 0.3).all() && (v.centre.head<2>().array() < hi.array() + 0.3).all());
    }
    EXPECT_TRUE(inside_grown) << "a mapped voxel away from every obstacle at " << v.centre.transpose();
  }
  ASSERT_FALSE(at_skip.obstacle_hits.empty());
  // drawn: a voxel and a lidar hit away from the track and the sites show their colours, which
  // the same frame without the overlay does not have there
  auto ctx = make_gl_context("osmesa");
  const TopDownView view = follow_view(b.scene, skip_t, 1280, 720);
  SceneOverlay map_only = at_skip;
  map_only.lidar = false;
  const Image with_map = render_top_down(*ctx, b.scene, skip_t, view, "", &map_only);
  const Image with_both = render_top_down(*ctx, b.scene, skip_t, view, "", &at_skip);
  const Image without = render_top_down(*ctx, b.scene, skip_t, view);
  // where the bare frame shows the ground or an obstacle and no panel lies over it (the legend
  // grows by the overlays' keys)
  const auto bare = [&](const Eigen::Vector2d& px) {
    return (is(without, px, palette::kGround, 2) || is(without, px, palette::kGrid, 2) || is(without, px, palette::kObstacle, 30)) &&
           !is(with_both, px, palette::kPanel, 40);
  };
  int voxels_seen = 0, hits_seen = 0;
  for (const SceneOverlay::Voxel& v : at_skip.occupied) {
    const Eigen::Vector2d px = view.pixel(v.centre.head<2>());
    if (!clear_of_track_and_sites(b.scene, skip_t, v.centre.head<2>()) || !bare(px)) continue;
    EXPECT_TRUE(is(with_map, px, palette::kMapped, 40)) << rgb(with_map, px);
    EXPECT_FALSE(is(without, px, palette::kMapped, 40)) << rgb(without, px);
    ++voxels_seen;
  }
  for (const Eigen::Vector3d& h : at_skip.obstacle_hits) {
    const Eigen::Vector2d px = view.pixel(h.head<2>());
    if (!clear_of_track_and_sites(b.scene, skip_t, h.head<2>()) || is(with_both, px, palette::kPanel, 40)) continue;
    EXPECT_TRUE(is(with_both, px, palette::kLidarHit, 40)) << rgb(with_both, px);
    ++hits_seen;
  }
  EXPECT_GT(voxels_seen, 5);
  EXPECT_GT(hits_seen, 5);
}

TEST(Frames, DashesCarryTheirPhaseAcrossVerticesAndAlwaysEnd) {
  const auto d = dashes({{0, 0, 0}, {4, 0, 0}, {4, 6, 0}}, 2, 1);
  // along the 10 m: dashes [0,2], [3,5] (round the corner at 4), [6,8], [9,10]
  ASSERT_EQ(d.size(), 5u);
  EXPECT_NEAR(d[0].second.x(), 2, 1e-12);
  EXPECT_NEAR(d[1].first.x(), 3, 1e-12);
  EXPECT_NEAR(d[1].second.x(), 4, 1e-12);  // the dash goes on past the vertex ...
  EXPECT_NEAR(d[2].second.y(), 1, 1e-12);  // ... for its last metre
  EXPECT_NEAR(d[4].first.y(), 5, 1e-12);
  EXPECT_NEAR(d[4].second.y(), 6, 1e-12);
  // lengths that do not add up exactly in floating point still end
  std::vector<Eigen::Vector3d> wiggle;
  for (int k = 0; k < 1000; ++k) wiggle.emplace_back(k * 0.1 + 1e-13 * k, 0.3 * (k % 3), 0);
  EXPECT_FALSE(dashes(wiggle, 0.7, 0.3).empty());
  EXPECT_TRUE(dashes(wiggle, 0, 1).empty());
}

TEST(Frames, AnUnknownBackendIsAnErrorNotAFallback) {
  try {
    make_gl_context("vulkan");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("no GL backend 'vulkan'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("osmesa"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace romie::sim
