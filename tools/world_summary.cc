#include "tools/world_summary.h"

#include <map>

#include "common/input_error.h"
#include "planner/sites.h"

namespace romie::tools {

namespace {

const char* shape_name(sim::ShapeKind k) {
  switch (k) {
    case sim::ShapeKind::Box: return "box";
    case sim::ShapeKind::Cylinder: return "cylinder";
    case sim::ShapeKind::Sphere: return "sphere";
  }
  return "?";
}

nlohmann::json xyz(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

nlohmann::json describe_world(const sim::WorldDescription& world, const std::vector<sim::Obstacle>& obstacles) {
  nlohmann::json j;
  j["world"] = world.name;
  j["file"] = world.path;
  if (world.origin) j["origin"] = {{"lat", (*world.origin)[0]}, {"lon", (*world.origin)[1]}, {"height_m", (*world.origin)[2]}};
  j["ground"] = {{"min_xy", {world.ground_min.x(), world.ground_min.y()}},
                 {"max_xy", {world.ground_max.x(), world.ground_max.y()}},
                 {"friction", world.ground_friction}};
  std::map<std::string, int> by_shape;
  double tallest = 0;
  for (const sim::Obstacle& o : obstacles) ++by_shape[shape_name(o.shape)], tallest = std::max(tallest, o.top());
  j["obstacles"] = obstacles.size();
  j["obstacles_by_shape"] = by_shape;
  j["explicit_obstacles"] = world.obstacles.size();
  j["tallest_obstacle_m"] = tallest;
  nlohmann::json fields = nlohmann::json::array();
  for (const sim::ObstacleField& f : world.fields)
    fields.push_back({{"name", f.name}, {"shape", shape_name(f.shape)}, {"count", f.count}, {"seed", f.seed}, {"keep_out_m", f.keep_out_m}});
  j["generated"] = fields;
  return j;
}

nlohmann::json describe_robot(const robot::RobotDescription& r) {
  nlohmann::json bodies = nlohmann::json::array();
  for (const robot::Body& b : r.bodies)
    bodies.push_back({{"link", b.name}, {"joint", b.joint_name}, {"mass_kg", b.mass}, {"merged", b.merged}, {"shapes", b.shapes.size()}});
  return {{"robot", r.name},
          {"params", r.params_path},
          {"urdf", r.urdf_path},
          {"mass_kg", r.total_mass()},
          {"bodies", bodies},
          {"wheel_radius_m", r.geometry.wheel_radius},
          {"track_width_m", r.geometry.track_width},
          {"track_scale", r.geometry.track_scale},
          {"wheel_max_torque_nm", r.wheel_max_torque},
          {"wheel_max_speed_radps", r.limits.max_wheel_speed},
          {"max_speed_mps", r.limits.max_speed},
          {"max_accel_mps2", r.limits.max_accel},
          {"max_yaw_rate_radps", r.limits.max_yaw_rate},
          {"lidar", {{"link", r.lidar.link}, {"mount_xyz_m", xyz(r.lidar.mount.translation())}, {"beams", r.lidar.beams},
                     {"layers", r.lidar.layers}, {"rate_hz", r.lidar.rate_hz}, {"max_range_m", r.lidar.max_range_m}}},
          {"auger", {{"joint", r.auger.joint}, {"stroke_m", r.auger.stroke_m}, {"feed_speed_mps", r.auger.feed_speed_mps}}}};
}

std::vector<Eigen::Vector2d> sites_in_world(const sim::WorldDescription& world, const std::string& sites_path) {
  const planner::SiteSet s = planner::load_sites(sites_path);
  if (s.geographic() && !world.origin) throw InputError(sites_path, 0, "lat/lon sites need a world with an origin (" + world.path + " is planar)");
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < s.size(); ++i) {
    const Eigen::Vector2d p = s.geographic() ? world.to_local(s.a[i], s.b[i]) : Eigen::Vector2d(s.a[i], s.b[i]);
    if (!world.inside_ground(p)) throw InputError(sites_path, s.line[i], "site " + std::to_string(i) + " is outside the ground of " + world.path);
    out.push_back(p);
  }
  return out;
}

}  // namespace romie::tools
