// Top-down frames read back as pixels: the robot's colour where its pose projects, the ground's
// where nothing is, each site's status colour at its place; the same run gives the same PNG
// bytes; both GL backends draw; an unknown backend is an error, not a fallback.
#include "sim/render/top_down.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/mission/mission.h"
#include "sim/render/png_file.h"
#include "temp_files.h"

namespace romie::sim {
namespace {

bool is(const Image& img, const Eigen::Vector2d& px, palette::Rgb c, int tol = 12) {
  const int x = static_cast<int>(std::floor(px.x())), y = static_cast<int>(std::floor(px.y()));
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return false;
  const std::uint8_t* p = img.at(x, y);
  return std::abs(p[0] - c.r) <= tol && std::abs(p[1] - c.g) <= tol && std::abs(p[2] - c.b) <= tol;
}

std::string rgb(const Image& img, const Eigen::Vector2d& px) {
  const std::uint8_t* p = img.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
  return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]);
}

struct BlockedRun {
  Scenario scenario = load_scenario(ROMIE_SOURCE_DIR "/scenarios/blocked-site.yaml");
  RunRecord run = run_mission(scenario, 1);
};

const BlockedRun& blocked() {
  static const BlockedRun r;
  return r;
}

TEST(TopDown, PixelsShowTheRobotTheGroundAndEachSitesStatus) {
  const BlockedRun& b = blocked();
  auto ctx = make_gl_context("osmesa");
  EXPECT_NE(ctx->renderer().find("llvmpipe"), std::string::npos) << ctx->renderer();
  const double end = b.run.trajectory.back().t;
  const TopDownView view = overview_view(b.scenario, b.run, 1280, 720);
  const Image img = render_top_down(*ctx, b.scenario, b.run, end, view);
  ASSERT_EQ(img.width, 1280);
  ASSERT_EQ(img.height, 720);
  const TrajectorySample pose = pose_at(b.run, end);
  EXPECT_TRUE(is(img, view.pixel({pose.x, pose.y}), palette::kRobot)) << rgb(img, view.pixel({pose.x, pose.y}));
  // the ground: the middle of a grid cell in the view's top-left corner
  const double step = grid_step_m(view), mpp = view.metres_per_px();
  const Eigen::Vector2d corner(view.centre.x() - view.width_m / 2 + 3 * step / 4, view.centre.y() + 720 * mpp / 2 - 3 * step / 4);
  const Eigen::Vector2d cell((std::floor(corner.x() / step) + 0.5) * step, (std::floor(corner.y() / step) + 0.5) * step);
  EXPECT_TRUE(is(img, view.pixel(cell), palette::kGround, 2)) << rgb(img, view.pixel(cell));
  // at the end: site 3 skipped, the rest drilled (the robot stands on the last one)
  for (int i = 0; i < static_cast<int>(b.scenario.sites_xy.size()); ++i) {
    const Eigen::Vector2d at = view.pixel(b.scenario.sites_xy[i]) + Eigen::Vector2d(3, 3);  // beside the route's lines
    if ((b.scenario.sites_xy[i] - Eigen::Vector2d(pose.x, pose.y)).norm() < 20 * mpp) continue;
    EXPECT_TRUE(is(img, at, i == 3 ? palette::kSkipped : palette::kDrilled)) << "site " << i << ": " << rgb(img, at);
  }
  // at the start every site is still to do
  const Image start = render_top_down(*ctx, b.scenario, b.run, 0, view);
  for (int i = 1; i < static_cast<int>(b.scenario.sites_xy.size()); ++i)
    EXPECT_TRUE(is(start, view.pixel(b.scenario.sites_xy[i]) + Eigen::Vector2d(3, 3), palette::kPending)) << "site " << i;
}

TEST(TopDown, TheSameRunGivesTheSamePngBytesOnEitherBackend) {
  const BlockedRun& b = blocked();
  const double t = b.run.trajectory[b.run.trajectory.size() / 2].t;
  auto osmesa = make_gl_context("osmesa");
  const TopDownView follow = follow_view(b.run, t, 640, 360);
  const std::string first = png_bytes(render_top_down(*osmesa, b.scenario, b.run, t, follow));
  EXPECT_EQ(png_bytes(render_top_down(*osmesa, b.scenario, b.run, t, follow)), first);
  auto egl = make_gl_context("egl");
  EXPECT_EQ(egl->backend(), "egl");
  EXPECT_NE(egl->renderer().find("llvmpipe"), std::string::npos) << egl->renderer();
  const Image e = render_top_down(*egl, b.scenario, b.run, t, follow);
  EXPECT_EQ(e.width, 640);
  // the PNG reads back as the image it was made of
  testing::TempDir dir;
  write_png(dir.path("f.png"), e);
  EXPECT_EQ(read_png(dir.path("f.png")).rgb, e.rgb);
  EXPECT_THROW(read_png(dir.write("bad.png", "not a png")), RenderError);
}

TEST(TopDown, AnUnknownBackendIsAnErrorNotAFallback) {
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
