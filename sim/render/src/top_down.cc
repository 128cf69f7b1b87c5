#include "sim/render/top_down.h"

#include <algorithm>
#include <cmath>

namespace romie::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

void colour(const GlFunctions& gl, palette::Rgb c, std::uint8_t a = 255) { gl.glColor4ub(c.r, c.g, c.b, a); }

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

// what each site was at time t
palette::Rgb site_colour(const RunRecord& run, int site, double t) {
  for (const SiteOutcome& o : run.sites) {
    if (o.site != site) continue;
    if (o.status == SiteStatus::NotReached) return o.time_s <= t ? palette::kNotReached : palette::kPending;
    if (o.time_s > t) return palette::kPending;
    return o.status == SiteStatus::Drilled ? palette::kDrilled : palette::kSkipped;
  }
  return palette::kPending;
}

}  // namespace

double grid_step_m(const TopDownView& view) { return grid_step(view.width_m); }

Eigen::Vector2d TopDownView::pixel(const Eigen::Vector2d& p) const {
  const double mpp = metres_per_px();
  return {(p.x() - centre.x()) / mpp + width_px / 2.0, height_px / 2.0 - (p.y() - centre.y()) / mpp};
}

TopDownView overview_view(const Scenario& s, const RunRecord& run, int width_px, int height_px) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e18), hi = -lo;
  for (const Eigen::Vector2d& p : s.sites_xy) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  for (const TrajectorySample& t : run.trajectory) lo = lo.cwiseMin(Eigen::Vector2d(t.x, t.y)), hi = hi.cwiseMax(Eigen::Vector2d(t.x, t.y));
  TopDownView v;
  v.width_px = width_px, v.height_px = height_px;
  v.centre = (lo + hi) / 2;
  const Eigen::Vector2d span = (hi - lo).cwiseMax(Eigen::Vector2d(20, 20)) * 1.12;  // a margin round the outermost site
  v.width_m = std::max(span.x(), span.y() * width_px / height_px);
  return v;
}

TopDownView follow_view(const RunRecord& run, double t, int width_px, int height_px) {
  const TrajectorySample p = pose_at(run, t);
  TopDownView v;
  v.width_px = width_px, v.height_px = height_px;
  v.centre = {p.x, p.y};
  v.width_m = 60;
  return v;
}

TrajectorySample pose_at(const RunRecord& run, double t) {
  if (run.trajectory.empty()) return {0, 0, 0, 0, 0};
  const auto it = std::upper_bound(run.trajectory.begin(), run.trajectory.end(), t, [](double x, const TrajectorySample& s) { return x < s.t; });
  return it == run.trajectory.begin() ? run.trajectory.front() : *(it - 1);
}

Image render_top_down(GlContext& ctx, const Scenario& s, const RunRecord& run, double t, const TopDownView& v) {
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
  for (const Obstacle& o : run.obstacles) {
    const Eigen::Vector2d c = o.centre.head<2>();
    if (o.shape == ShapeKind::Box && std::max(o.size.x(), o.size.y()) > 2 * mpp)
      box(gl, c, o.size.x() / 2, o.size.y() / 2, o.yaw, GL_QUADS);
    else
      disc(gl, c, std::max(o.footprint_radius(), 0.75 * mpp), 12);
  }

  // the planned route (the first plan), dashed
  if (!run.planned_order.empty()) {
    colour(gl, palette::kPlanned);
    gl.glLineWidth(2);
    gl.glEnable(GL_LINE_STIPPLE);
    gl.glLineStipple(3, 0xF0F0);
    gl.glBegin(GL_LINE_STRIP);
    for (int k : run.planned_order) gl.glVertex2d(s.sites_xy[k].x(), s.sites_xy[k].y());
    gl.glEnd();
    gl.glDisable(GL_LINE_STIPPLE);
  }

  // the driven track up to t
  colour(gl, palette::kDriven);
  gl.glLineWidth(2);
  gl.glBegin(GL_LINE_STRIP);
  for (const TrajectorySample& p : run.trajectory) {
    if (p.t > t) break;
    gl.glVertex2d(p.x, p.y);
  }
  gl.glEnd();

  // sites: a disc in the colour of what it was at t, with a dark ring
  const double site_r = std::max(1.0, 7 * mpp);
  for (int i = 0; i < static_cast<int>(s.sites_xy.size()); ++i) {
    colour(gl, site_colour(run, i, t));
    disc(gl, s.sites_xy[i], site_r);
    colour(gl, palette::kDriven);
    gl.glLineWidth(1.5);
    ring(gl, s.sites_xy[i], site_r);
  }

  // the robot: its footprint (at least 14 px long) with a white nose towards its heading
  const TrajectorySample pose = pose_at(run, t);
  const robot::Footprint& f = s.robot.footprint;
  const double scale = std::max(1.0, 14 * mpp / std::max(0.1, f.front - f.rear));
  const double hx = (f.front - f.rear) / 2 * scale, hy = std::max(f.left, -f.right) * scale;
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
  return ctx.read_frame();
}

}  // namespace romie::sim
