#include "sim/render/top_down.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace romie::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

void colour(const GlFunctions& gl, Rgb8 c, std::uint8_t a = 255) { gl.glColor4ub(c.r, c.g, c.b, a); }

// a filled disc of `r` metres, at least `min_px` pixels
void disc(const GlFunctions& gl, const Eigen::Vector2d& c, double r, int segments = 24) {
  gl.glBegin(GL_TRIANGLE_FAN);
  gl.glVertex2d(c.x(), c.y());
  for (int k = 0; k <= segments; ++k) {
    const double a = 2 * kPi * k / segments;
    gl.glVertex2d(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  gl.glEnd();
}

void ring(const GlFunctions& gl, const Eigen::Vector2d& c, double r, int segments = 24) {
  gl.glBegin(GL_LINE_LOOP);
  for (int k = 0; k < segments; ++k) {
    const double a = 2 * kPi * k / segments;
    gl.glVertex2d(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  gl.glEnd();
}

// a rectangle of half extents (hx, hy) turned by yaw about c
void box(const GlFunctions& gl, const Eigen::Vector2d& c, double hx, double hy, double yaw, GLenum mode) {
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  gl.glBegin(mode);
  for (const auto& [u, v] : {std::pair{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}}) gl.glVertex2d(c.x() + cs * u - sn * v, c.y() + sn * u + cs * v);
  gl.glEnd();
}

double grid_step(double width_m) {
  const double raw = width_m / 10;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

}  // namespace

double grid_step_m(const TopDownView& view) { return grid_step(view.width_m); }

std::string frame_clock(double t) {
  const long s = static_cast<long>(t);
  char out[64];
  std::snprintf(out, sizeof out, "t = %ld:%02ld:%02ld (%.0f s simulated)", s / 3600, s / 60 % 60, s % 60, t);
  return out;
}

void draw_caption(Image& img, const std::string& title, const std::string& detail) {
  const int small = std::max(11, img.height / 60), big = std::max(13, img.height / 45), pad = big / 2;
  const TextPainter label(frame_font(), small), caption(frame_font(), big);
  const int w = std::max(caption.width(title), label.width(detail)) + 2 * pad;
  fill_rect(img, 0, 0, w, pad * 2 + big + small + pad, palette::kPanel, 225);
  caption.draw(img, pad, pad + big, title, palette::kText);
  label.draw(img, pad, pad + big + small + pad / 2, detail, palette::kText);
}

namespace palette {
Rgb8 of_status(const std::string& status) {
  if (status == "drilled") return kDrilled;
  if (status == "skipped") return kSkipped;
  if (status == "not_reached") return kNotReached;
  return kToDo;
}
}  // namespace palette

Eigen::Vector2d TopDownView::pixel(const Eigen::Vector2d& p) const {
  const double mpp = metres_per_px();
  return {(p.x() - centre.x()) / mpp + width_px / 2.0, height_px / 2.0 - (p.y() - centre.y()) / mpp};
}

TopDownView overview_view(const Scene& scene, int width_px, int height_px) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e18), hi = -lo;
  for (const SceneSite& p : scene.sites) lo = lo.cwiseMin(p.xy), hi = hi.cwiseMax(p.xy);
  for (const SceneSample& t : scene.trajectory) lo = lo.cwiseMin(Eigen::Vector2d(t.x, t.y)), hi = hi.cwiseMax(Eigen::Vector2d(t.x, t.y));
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();
  // the field goes where no panel covers it: below the caption, right of the legend, above the
  // scale bar, with room for the labels right of the outermost sites
  const double left = 180, right = 60, top = 70, bottom = 56;
  const double region_w = std::max(64.0, width_px - left - right), region_h = std::max(64.0, height_px - top - bottom);
  const Eigen::Vector2d span = (hi - lo).cwiseMax(Eigen::Vector2d(20, 20));
  const double mpp = std::max(span.x() / region_w, span.y() / region_h) * 1.04;
  const Eigen::Vector2d mid = (lo + hi) / 2;
  const double off_x = (left + region_w / 2) - width_px / 2.0, off_y = (top + region_h / 2) - height_px / 2.0;  // region centre from image centre, px
  TopDownView v;
  v.width_px = width_px, v.height_px = height_px;
  v.width_m = mpp * width_px;
  v.centre = {mid.x() - off_x * mpp, mid.y() + off_y * mpp};
  return v;
}

TopDownView follow_view(const Scene& scene, double t, int width_px, int height_px) {
  const SceneSample p = scene.pose_at(t);
  TopDownView v;
  v.camera = "follow";
  v.width_px = width_px, v.height_px = height_px;
  v.centre = {p.x, p.y};
  v.width_m = 60;
  return v;
}

namespace {

// a site's disc: a metre, or 7 pixels where a metre is less
double site_radius_m(const TopDownView& v) { return std::max(1.0, 7 * v.metres_per_px()); }

std::string metres_text(double m) {
  char out[32];
  if (m >= 1000) std::snprintf(out, sizeof out, "%g km", m / 1000);
  else std::snprintf(out, sizeof out, "%g m", m);
  return out;
}

// caption, site labels, legend and scale bar, drawn into the read-back image
void annotate(Image& img, const Scene& scene, double t, const TopDownView& v, const std::string& title, const SceneOverlay* overlay) {
  const int small = std::max(11, v.height_px / 60), big = std::max(13, v.height_px / 45), pad = big / 2;
  const TextPainter label(frame_font(), small);
  // site labels beside their discs, on a pale patch so lines under them do not hide them
  const double r_px = site_radius_m(v) / v.metres_per_px();
  for (const SceneSite& s : scene.sites) {
    const Eigen::Vector2d p = v.pixel(s.xy);
    const int x = static_cast<int>(p.x() + r_px + 3), base = static_cast<int>(p.y() + small / 2.5);
    if (p.x() < -50 || p.y() < -20 || p.x() > v.width_px + 50 || p.y() > v.height_px + 20) continue;
    fill_rect(img, x - 2, base - small, x + label.width(s.label) + 2, base + small / 4 + 1, palette::kPanel, 170);
    label.draw(img, x, base, s.label, palette::kText);
  }
  // caption: what, when, how far along
  int drilled = 0, skipped = 0;
  for (std::size_t i = 0; i < scene.sites.size(); ++i) {
    const std::string st = scene.status_at(static_cast<int>(i), t);
    drilled += st == "drilled", skipped += st == "skipped";
  }
  draw_caption(img, (title.empty() ? scene.name : title) + " - " + v.camera + " view",
               frame_clock(t) + "   " + std::to_string(drilled) + " of " + std::to_string(scene.sites.size()) + " drilled, " +
                   std::to_string(skipped) + " skipped");
  // legend, bottom left
  std::vector<std::pair<Rgb8, std::string>> keys = {{palette::kToDo, "site to do"},        {palette::kDrilled, "drilled"},
                                                    {palette::kSkipped, "skipped"},        {palette::kNotReached, "not reached"},
                                                    {palette::kRobot, "robot"},            {palette::kObstacle, "obstacle"},
                                                    {palette::kPlanned, "planned (dashed)"}, {palette::kDriven, "driven"}};
  if (overlay && overlay->map) keys.push_back({palette::kMapped, "mapped (OctoMap)"});
  if (overlay && overlay->lidar) keys.push_back({palette::kLidarHit, "lidar: obstacle"}), keys.push_back({palette::kLidarGround, "lidar: ground"});
  int lw = 0;
  for (const auto& k : keys) lw = std::max(lw, label.width(k.second));
  const int row = small + 6, lh = row * static_cast<int>(keys.size()) + pad, top = v.height_px - lh - pad;
  fill_rect(img, pad, top, pad + lw + 3 * small + pad, top + lh, palette::kPanel, 225);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const int y = top + pad / 2 + static_cast<int>(k) * row;
    fill_rect(img, pad + 4, y + 2, pad + 4 + small, y + small - 1, palette::kDriven);
    fill_rect(img, pad + 5, y + 3, pad + 3 + small, y + small - 2, keys[k].first);
    label.draw(img, pad + 8 + small + 4, y + small - 2, keys[k].second, palette::kText);
  }
  // scale bar, bottom right: one grid step
  const double step = grid_step_m(v);
  const int bar = static_cast<int>(step / v.metres_per_px()), bx1 = v.width_px - 2 * pad, bx0 = bx1 - bar, by = v.height_px - 2 * pad;
  const std::string text = metres_text(step) + " (grid)";
  fill_rect(img, bx0 - pad, by - small - 2 * pad, bx1 + pad, by + pad, palette::kPanel, 225);
  fill_rect(img, bx0, by - 3, bx1, by + 1, palette::kDriven);
  label.draw(img, bx0 + (bar - label.width(text)) / 2, by - 6, text, palette::kText);
}

}  // namespace

Image render_top_down(GlContext& ctx, const Scene& scene, double t, const TopDownView& v, const std::string& title,
                      const SceneOverlay* overlay) {
  const GlFunctions& gl = ctx.gl();
  ctx.begin_frame(v.width_px, v.height_px);
  colour(gl, palette::kGround);
  gl.glClearColor(palette::kGround.r / 255.0f, palette::kGround.g / 255.0f, palette::kGround.b / 255.0f, 1);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glDisable(GL_DEPTH_TEST);
  gl.glDisable(GL_LIGHTING);
  gl.glEnable(GL_MULTISAMPLE);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  const double hw = v.width_m / 2, hh = hw * v.height_px / v.width_px, mpp = v.metres_per_px();
  gl.glOrtho(v.centre.x() - hw, v.centre.x() + hw, v.centre.y() - hh, v.centre.y() + hh, -1, 1);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();

  // the metric grid
  const double step = grid_step(v.width_m);
  colour(gl, palette::kGrid);
  gl.glLineWidth(1);
  gl.glBegin(GL_LINES);
  for (double x = std::floor((v.centre.x() - hw) / step) * step; x <= v.centre.x() + hw; x += step)
    gl.glVertex2d(x, v.centre.y() - hh), gl.glVertex2d(x, v.centre.y() + hh);
  for (double y = std::floor((v.centre.y() - hh) / step) * step; y <= v.centre.y() + hh; y += step)
    gl.glVertex2d(v.centre.x() - hw, y), gl.glVertex2d(v.centre.x() + hw, y);
  gl.glEnd();

  // obstacles at their true size, but never under a pixel
  colour(gl, palette::kObstacle);
  for (const SceneObstacle& ob : scene.obstacles) {
    const std::vector<Eigen::Vector2d>& outline = ob.outline;
    Eigen::Vector2d lo = outline[0], hi = outline[0], c = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : outline) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p), c += p;
    c /= static_cast<double>(outline.size());
    if ((hi - lo).maxCoeff() < 2 * mpp) {  // under two pixels: a dot that stays visible
      disc(gl, c, 0.9 * mpp, 8);
      continue;
    }
    gl.glBegin(GL_POLYGON);  // footprints are convex (rectangles, circles' polygons)
    for (const Eigen::Vector2d& p : outline) gl.glVertex2d(p.x(), p.y());
    gl.glEnd();
  }

  // what the robot knew: its map's occupied voxels (at least two pixels), then the scan's returns
  if (overlay && overlay->map) {
    colour(gl, palette::kMapped);
    gl.glBegin(GL_QUADS);
    for (const SceneOverlay::Voxel& c : overlay->occupied) {
      const double h = std::max(c.size, 2 * mpp) / 2;
      gl.glVertex2d(c.centre.x() - h, c.centre.y() - h), gl.glVertex2d(c.centre.x() + h, c.centre.y() - h);
      gl.glVertex2d(c.centre.x() + h, c.centre.y() + h), gl.glVertex2d(c.centre.x() - h, c.centre.y() + h);
    }
    gl.glEnd();
  }
  if (overlay && overlay->lidar) {
    gl.glPointSize(2);
    colour(gl, palette::kLidarGround);
    gl.glBegin(GL_POINTS);
    for (const Eigen::Vector3d& p : overlay->ground_hits) gl.glVertex2d(p.x(), p.y());
    gl.glEnd();
    gl.glPointSize(3);
    colour(gl, palette::kLidarHit);
    gl.glBegin(GL_POINTS);
    for (const Eigen::Vector3d& p : overlay->obstacle_hits) gl.glVertex2d(p.x(), p.y());
    gl.glEnd();
  }

  // the planned route (the first plan), dashed
  if (!scene.planned_order.empty()) {
    colour(gl, palette::kPlanned);
    gl.glLineWidth(2);
    std::vector<Eigen::Vector3d> route;
    for (int k : scene.planned_order) route.emplace_back(scene.sites[k].xy.x(), scene.sites[k].xy.y(), 0);
    gl.glBegin(GL_LINES);
    for (const auto& [a, b] : dashes(route, 12 * mpp, 12 * mpp)) gl.glVertex2d(a.x(), a.y()), gl.glVertex2d(b.x(), b.y());
    gl.glEnd();
  }

  // the driven track up to t
  colour(gl, palette::kDriven);
  gl.glLineWidth(2);
  // thinned to a vertex every half pixel: a 10 Hz track of a 10 h run is 360 000 samples
  gl.glBegin(GL_LINE_STRIP);
  Eigen::Vector2d last(1e300, 1e300);
  const SceneSample* tail = nullptr;
  for (const SceneSample& p : scene.trajectory) {
    if (p.t > t) break;
    tail = &p;
    if (std::abs(p.x - last.x()) + std::abs(p.y - last.y()) < 0.5 * mpp) continue;
    gl.glVertex2d(p.x, p.y);
    last = {p.x, p.y};
  }
  if (tail) gl.glVertex2d(tail->x, tail->y);
  gl.glEnd();

  // sites: a disc in the colour of what it was at t, with a dark ring
  const double site_r = site_radius_m(v);
  for (int i = 0; i < static_cast<int>(scene.sites.size()); ++i) {
    const Eigen::Vector2d& c = scene.sites[i].xy;
    const std::string status = scene.status_at(i, t);
    colour(gl, palette::of_status(status));
    disc(gl, c, site_r);
    colour(gl, palette::kDriven);
    gl.glLineWidth(1.5);
    ring(gl, c, site_r);
    if (status == "skipped") {  // a cross: told apart from drilled without colour
      const double d = site_r * 0.55;
      gl.glLineWidth(2);
      gl.glBegin(GL_LINES);
      gl.glVertex2d(c.x() - d, c.y() - d), gl.glVertex2d(c.x() + d, c.y() + d);
      gl.glVertex2d(c.x() - d, c.y() + d), gl.glVertex2d(c.x() + d, c.y() - d);
      gl.glEnd();
    }
  }

  // the robot: its footprint (at least 14 px long) with a white nose towards its heading
  const SceneSample pose = scene.pose_at(t);
  const double scale = std::max(1.0, 14 * mpp / std::max(0.1, scene.front - scene.rear));
  const double hx = (scene.front - scene.rear) / 2 * scale, hy = scene.half_width * scale;
  const Eigen::Vector2d at(pose.x, pose.y);
  colour(gl, palette::kRobot);
  box(gl, at, hx, hy, pose.yaw, GL_QUADS);
  gl.glColor4ub(255, 255, 255, 255);
  const Eigen::Vector2d ahead(std::cos(pose.yaw), std::sin(pose.yaw)), side(-ahead.y(), ahead.x());
  gl.glBegin(GL_TRIANGLES);
  gl.glVertex2d((at + ahead * hx).x(), (at + ahead * hx).y());
  gl.glVertex2d((at + ahead * hx * 0.3 + side * hy * 0.6).x(), (at + ahead * hx * 0.3 + side * hy * 0.6).y());
  gl.glVertex2d((at + ahead * hx * 0.3 - side * hy * 0.6).x(), (at + ahead * hx * 0.3 - side * hy * 0.6).y());
  gl.glEnd();
  gl.glFinish();
  Image img = ctx.read_frame();
  annotate(img, scene, t, v, title, overlay);
  return img;
}

}  // namespace romie::sim
