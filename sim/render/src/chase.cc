#include "sim/render/chase.h"

#include <cmath>
#include <cstdio>

#include "sim/render/text.h"
#include "sim/render/top_down.h"

namespace romie::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kViewRange = 120;  // what lies further from the robot is not drawn

const Eigen::Vector3d kLight = Eigen::Vector3d(-0.4, -0.5, 0.77).normalized();

void shaded(const GlFunctions& gl, Rgb8 c, const Eigen::Vector3d& normal) {
  const double k = 0.55 + 0.45 * std::max(0.0, normal.normalized().dot(kLight));
  gl.glColor4ub(static_cast<GLubyte>(c.r * k), static_cast<GLubyte>(c.g * k), static_cast<GLubyte>(c.b * k), 255);
}

void vertex(const GlFunctions& gl, const Eigen::Vector3d& p) { gl.glVertex3d(p.x(), p.y(), p.z()); }

// a prism: the outline extruded from z0 to z1, sides and top
void prism(const GlFunctions& gl, const std::vector<Eigen::Vector3d>& outline, double z0, double z1, Rgb8 c) {
  const std::size_t n = outline.size();
  gl.glBegin(GL_QUADS);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d a = outline[k], b = outline[(k + 1) % n];
    const Eigen::Vector3d side = (b - a).cross(Eigen::Vector3d::UnitZ());
    shaded(gl, c, side);
    vertex(gl, {a.x(), a.y(), z0}), vertex(gl, {b.x(), b.y(), z0}), vertex(gl, {b.x(), b.y(), z1}), vertex(gl, {a.x(), a.y(), z1});
  }
  gl.glEnd();
  shaded(gl, c, Eigen::Vector3d::UnitZ());
  gl.glBegin(GL_POLYGON);
  for (const Eigen::Vector3d& p : outline) vertex(gl, {p.x(), p.y(), z1});
  gl.glEnd();
}

void sphere(const GlFunctions& gl, const Eigen::Vector3d& c, double r, Rgb8 colour, int slices = 12, int stacks = 6) {
  for (int i = 0; i < stacks; ++i) {
    const double a0 = kPi * i / stacks - kPi / 2, a1 = kPi * (i + 1) / stacks - kPi / 2;
    gl.glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double b = 2 * kPi * j / slices;
      const Eigen::Vector3d n0(std::cos(a0) * std::cos(b), std::cos(a0) * std::sin(b), std::sin(a0));
      const Eigen::Vector3d n1(std::cos(a1) * std::cos(b), std::cos(a1) * std::sin(b), std::sin(a1));
      shaded(gl, colour, n0 + n1);
      vertex(gl, c + r * n0), vertex(gl, c + r * n1);
    }
    gl.glEnd();
  }
}

// one of the robot's shapes, placed by `pose` (base_link in the world times the shape in base_link)
void robot_shape(const GlFunctions& gl, const SceneShape& s, const Eigen::Isometry3d& pose, Rgb8 c) {
  if (s.kind == SceneShape::Kind::Sphere) return sphere(gl, pose.translation(), s.size.x(), c);
  std::vector<Eigen::Vector3d> ring;
  double h = 0;
  if (s.kind == SceneShape::Kind::Box) {
    const Eigen::Vector3d e = s.size / 2;
    for (const auto& [u, v] : {std::pair{e.x(), -e.y()}, {e.x(), e.y()}, {-e.x(), e.y()}, {-e.x(), -e.y()}}) ring.emplace_back(u, v, 0);
    h = e.z();
  } else {
    for (int k = 0; k < 16; ++k) ring.emplace_back(s.size.x() * std::cos(k * kPi / 8), s.size.x() * std::sin(k * kPi / 8), 0);
    h = s.size.y() / 2;
  }
  // sides and both caps, each face shaded by its normal in the world
  const std::size_t n = ring.size();
  gl.glBegin(GL_QUADS);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d a = ring[k], b = ring[(k + 1) % n];
    shaded(gl, c, pose.linear() * (b - a).cross(Eigen::Vector3d::UnitZ()));
    vertex(gl, pose * Eigen::Vector3d(a.x(), a.y(), -h)), vertex(gl, pose * Eigen::Vector3d(b.x(), b.y(), -h));
    vertex(gl, pose * Eigen::Vector3d(b.x(), b.y(), h)), vertex(gl, pose * Eigen::Vector3d(a.x(), a.y(), h));
  }
  gl.glEnd();
  for (double z : {h, -h}) {
    shaded(gl, c, pose.linear() * Eigen::Vector3d(0, 0, z));
    gl.glBegin(GL_POLYGON);
    for (const Eigen::Vector3d& p : ring) vertex(gl, pose * Eigen::Vector3d(p.x(), p.y(), z));
    gl.glEnd();
  }
}

constexpr double kNear = 0.5, kFar = 400, kFovY = 50 * kPi / 180;

// gluLookAt's matrix
Eigen::Matrix4d look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& at) {
  const Eigen::Vector3d f = (at - eye).normalized(), s = f.cross(Eigen::Vector3d::UnitZ()).normalized(), u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose(), m.block<1, 3>(1, 0) = u.transpose(), m.block<1, 3>(2, 0) = -f.transpose();
  m.block<3, 1>(0, 3) = -(m.block<3, 3>(0, 0) * eye);
  return m;
}

// the camera: 9 m behind the robot and 5 m up, looking at a point 4 m ahead of it
Eigen::Matrix4d camera(const SceneSample& pose) {
  const Eigen::Vector3d robot(pose.x, pose.y, 0), ahead(std::cos(pose.yaw), std::sin(pose.yaw), 0);
  return look_at(robot - 9 * ahead + Eigen::Vector3d(0, 0, 5), robot + 4 * ahead + Eigen::Vector3d(0, 0, 0.5));
}

}  // namespace

Image render_chase(GlContext& ctx, const Scene& scene, double t, int w, int h, const std::string& title, const SceneOverlay* overlay) {
  const GlFunctions& gl = ctx.gl();
  ctx.begin_frame(w, h);
  gl.glClearColor(0.80f, 0.86f, 0.93f, 1);  // sky
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LEQUAL);
  gl.glDisable(GL_LIGHTING);
  gl.glEnable(GL_MULTISAMPLE);
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadIdentity();
  const double top = kNear * std::tan(kFovY / 2);
  gl.glFrustum(-top * w / h, top * w / h, -top, top, kNear, kFar);
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();
  const SceneSample pose = scene.pose_at(t);
  const Eigen::Matrix4d view = camera(pose);
  gl.glMultMatrixd(view.data());

  // the ground out to the view's range, with its 10 m grid
  gl.glColor4ub(palette::kGround.r, palette::kGround.g, palette::kGround.b, 255);
  gl.glBegin(GL_QUADS);
  for (const auto& [u, v] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) gl.glVertex3d(pose.x + u * 3 * kViewRange, pose.y + v * 3 * kViewRange, 0);
  gl.glEnd();
  gl.glColor4ub(palette::kGrid.r, palette::kGrid.g, palette::kGrid.b, 255);
  gl.glLineWidth(1);
  gl.glBegin(GL_LINES);
  const double x0 = std::floor((pose.x - kViewRange) / 10) * 10, y0 = std::floor((pose.y - kViewRange) / 10) * 10;
  for (double x = x0; x <= pose.x + kViewRange; x += 10) gl.glVertex3d(x, pose.y - kViewRange, 0.01), gl.glVertex3d(x, pose.y + kViewRange, 0.01);
  for (double y = y0; y <= pose.y + kViewRange; y += 10) gl.glVertex3d(pose.x - kViewRange, y, 0.01), gl.glVertex3d(pose.x + kViewRange, y, 0.01);
  gl.glEnd();

  // route and track just above the ground
  gl.glLineWidth(3);
  if (!scene.planned_order.empty()) {
    gl.glColor4ub(palette::kPlanned.r, palette::kPlanned.g, palette::kPlanned.b, 255);
    std::vector<Eigen::Vector3d> route;
    for (int k : scene.planned_order) route.emplace_back(scene.sites[k].xy.x(), scene.sites[k].xy.y(), 0.03);
    gl.glBegin(GL_LINES);
    for (const auto& [a, b] : dashes(route, 1.5, 1.0)) vertex(gl, a), vertex(gl, b);
    gl.glEnd();
  }
  gl.glColor4ub(palette::kDriven.r, palette::kDriven.g, palette::kDriven.b, 255);
  gl.glBegin(GL_LINE_STRIP);
  Eigen::Vector2d last(1e300, 1e300);
  for (const SceneSample& p : scene.trajectory) {
    if (p.t > t) break;
    if ((Eigen::Vector2d(p.x, p.y) - last).norm() < 0.2) continue;
    gl.glVertex3d(p.x, p.y, 0.04);
    last = {p.x, p.y};
  }
  gl.glVertex3d(pose.x, pose.y, 0.04);
  gl.glEnd();

  // sites: discs on the ground with a post, so they are seen from afar
  for (int i = 0; i < static_cast<int>(scene.sites.size()); ++i) {
    const Eigen::Vector2d& c = scene.sites[i].xy;
    if ((c - Eigen::Vector2d(pose.x, pose.y)).norm() > kViewRange) continue;
    const Rgb8 col = palette::of_status(scene.status_at(i, t));
    gl.glColor4ub(col.r, col.g, col.b, 255);
    gl.glBegin(GL_TRIANGLE_FAN);
    gl.glVertex3d(c.x(), c.y(), 0.05);
    for (int k = 0; k <= 24; ++k) gl.glVertex3d(c.x() + 0.8 * std::cos(k * kPi / 12), c.y() + 0.8 * std::sin(k * kPi / 12), 0.05);
    gl.glEnd();
    if ((c - Eigen::Vector2d(pose.x, pose.y)).norm() < 2) continue;  // no post through the robot drilling there
    std::vector<Eigen::Vector3d> post;
    for (int k = 0; k < 6; ++k) post.emplace_back(c.x() + 0.08 * std::cos(k * kPi / 3), c.y() + 0.08 * std::sin(k * kPi / 3), 0);
    prism(gl, post, 0, 1.5, col.r + col.g + col.b > 600 ? palette::kDriven : col);
  }

  // obstacles within range, as solids
  for (const SceneObstacle& o : scene.obstacles) {
    if ((o.outline[0] - Eigen::Vector2d(pose.x, pose.y)).norm() > kViewRange) continue;
    if (o.sphere) {
      sphere(gl, o.centre, o.radius, palette::kObstacle);
      continue;
    }
    std::vector<Eigen::Vector3d> ring;
    for (const Eigen::Vector2d& p : o.outline) ring.emplace_back(p.x(), p.y(), 0);
    prism(gl, ring, 0, o.top, palette::kObstacle);
  }

  // the robot from its shapes; the auger as far down as it is at t
  const Eigen::Isometry3d base = Eigen::Translation3d(pose.x, pose.y, 0) * Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ());
  for (const SceneShape& s : scene.robot) {
    const Eigen::Isometry3d drop = Eigen::Isometry3d(Eigen::Translation3d(0, 0, s.auger ? -scene.auger_extension(t) : 0));
    const Rgb8 c = s.auger ? Rgb8{70, 70, 80} : s.kind == SceneShape::Kind::Cylinder ? Rgb8{40, 40, 40} : palette::kRobot;
    robot_shape(gl, s, base * drop * s.pose, c);
  }
  // what the robot knew: its map's voxels as cubes, then the scan's returns (seen from the
  // sensor, so drawn over what stands behind them)
  if (overlay && overlay->map)
    for (const SceneOverlay::Voxel& v : overlay->occupied) {
      if ((v.centre.head<2>() - Eigen::Vector2d(pose.x, pose.y)).norm() > kViewRange) continue;
      const double r = v.size / 2;
      const Eigen::Vector3d& c = v.centre;
      prism(gl, {{c.x() - r, c.y() - r, 0}, {c.x() + r, c.y() - r, 0}, {c.x() + r, c.y() + r, 0}, {c.x() - r, c.y() + r, 0}}, c.z() - r, c.z() + r,
            palette::kMapped);
    }
  if (overlay && overlay->lidar) {
    gl.glDisable(GL_DEPTH_TEST);
    gl.glPointSize(3);
    gl.glColor4ub(palette::kLidarGround.r, palette::kLidarGround.g, palette::kLidarGround.b, 255);
    gl.glBegin(GL_POINTS);
    for (const Eigen::Vector3d& p : overlay->ground_hits) vertex(gl, p);
    gl.glEnd();
    gl.glColor4ub(palette::kLidarHit.r, palette::kLidarHit.g, palette::kLidarHit.b, 255);
    gl.glBegin(GL_POINTS);
    for (const Eigen::Vector3d& p : overlay->obstacle_hits) vertex(gl, p);
    gl.glEnd();
    gl.glEnable(GL_DEPTH_TEST);
  }
  gl.glFinish();
  Image img = ctx.read_frame();

  draw_caption(img, (title.empty() ? scene.name : title) + " - chase view", frame_clock(t) + (pose.drilling() ? "   drilling" : ""));
  return img;
}

Eigen::Vector2d chase_pixel(const Scene& scene, double t, int w, int h, const Eigen::Vector3d& point) {
  const Eigen::Vector4d eye = camera(scene.pose_at(t)) * point.homogeneous();
  const double f = 1 / std::tan(kFovY / 2), aspect = static_cast<double>(w) / h;
  const double ndc_x = f / aspect * eye.x() / -eye.z(), ndc_y = f * eye.y() / -eye.z();
  return {(ndc_x + 1) / 2 * w, (1 - ndc_y) / 2 * h};
}

}  // namespace romie::sim
