#include "sim/report/scene_file.h"

#include <cmath>

#include <Eigen/Geometry>
#include <sstream>

#include "common/input_error.h"
#include "common/rounding.h"
#include "common/text_file.h"
#include "sim/report/map_geojson.h"

namespace romie::sim {

namespace {

nlohmann::json parse_json(const std::string& path) {
  nlohmann::json j = nlohmann::json::parse(read_text_file(path), nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError(path, 0, "not a JSON object (the run directory is damaged)");
  return j;
}

template <class F>
auto field(const std::string& path, int line, const std::string& what, F read) {
  try {
    return read();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, line, what + ": " + e.what());
  }
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string cell; std::getline(in, cell, sep);) out.push_back(cell);
  return out;
}

// the robot's shapes in base_link with the joints at zero, base_link raised so the lowest shape
// stands on the ground
nlohmann::json robot_shapes(const robot::RobotDescription& r) {
  std::vector<Eigen::Isometry3d> body_in_root(r.bodies.size(), Eigen::Isometry3d::Identity());
  for (std::size_t i = 1; i < r.bodies.size(); ++i) body_in_root[i] = body_in_root[r.bodies[i].parent] * r.bodies[i].joint_origin;
  const Eigen::Isometry3d root_in_base = r.base_in_body.inverse();
  struct Placed {
    const robot::CollisionPrimitive* shape;
    Eigen::Isometry3d pose;
    bool auger;
  };
  std::vector<Placed> placed;
  double lowest = 1e9;
  for (std::size_t i = 0; i < r.bodies.size(); ++i)
    for (const robot::CollisionPrimitive& c : r.bodies[i].shapes) {
      const Eigen::Isometry3d pose = root_in_base * body_in_root[i] * c.origin;
      const double reach = c.kind == robot::CollisionPrimitive::Kind::Box ? (pose.linear().cwiseAbs() * c.size / 2).z()
                           : c.kind == robot::CollisionPrimitive::Kind::Sphere ? c.size.x()
                                                                                : std::abs(pose.linear()(2, 2)) * c.size.y() / 2 + c.size.x() * std::hypot(pose.linear()(2, 0), pose.linear()(2, 1));
      const bool auger = static_cast<int>(i) == r.auger.body;
      if (!auger) lowest = std::min(lowest, pose.translation().z() - reach);
      placed.push_back({&c, pose, auger});
    }
  nlohmann::json out = nlohmann::json::array();
  for (const Placed& p : placed) {
    const Eigen::Quaterniond q(p.pose.linear());
    const Eigen::Vector3d at = p.pose.translation() - Eigen::Vector3d(0, 0, lowest < 1e9 ? lowest : 0);
    const char* kind = p.shape->kind == robot::CollisionPrimitive::Kind::Box ? "box" : p.shape->kind == robot::CollisionPrimitive::Kind::Cylinder ? "cylinder" : "sphere";
    out.push_back({{"kind", kind},
                   {"size", {to_mm(p.shape->size.x()), to_mm(p.shape->size.y()), to_mm(p.shape->size.z())}},
                   {"pose", {to_mm(at.x()), to_mm(at.y()), to_mm(at.z()), rounded(q.w(), 1e6), rounded(q.x(), 1e6), rounded(q.y(), 1e6), rounded(q.z(), 1e6)}},
                   {"auger", p.auger}});
  }
  return out;
}

}  // namespace

nlohmann::json scene_json(const Scenario& s, const RunRecord& run) {
  nlohmann::json sites = nlohmann::json::array(), obstacles = nlohmann::json::array();
  for (std::size_t i = 0; i < s.sites_xy.size(); ++i)
    sites.push_back({{"x", to_mm(s.sites_xy[i].x())}, {"y", to_mm(s.sites_xy[i].y())}, {"label", s.sites.label(static_cast<int>(i))}});
  for (const Obstacle& o : run.obstacles) {
    nlohmann::json ob = {{"top", to_mm(o.top())}};
    if (o.shape == ShapeKind::Box) {
      nlohmann::json ring = nlohmann::json::array();
      for (const Eigen::Vector2d& p : footprint_outline(o)) ring.push_back({to_mm(p.x()), to_mm(p.y())});
      ring.erase(ring.end() - 1);  // the outline comes closed
      ob["polygon"] = ring;
    } else {
      ob["circle"] = {to_mm(o.centre.x()), to_mm(o.centre.y()), to_mm(o.footprint_radius())};
      if (o.shape == ShapeKind::Sphere) ob["sphere"] = {to_mm(o.centre.z()), to_mm(o.size.x())};
    }
    obstacles.push_back(ob);
  }
  const robot::Footprint& f = s.robot.footprint;
  const SnapshotSettings& n = s.snapshots;
  return {{"format", 1},
          {"robot_shapes", robot_shapes(s.robot)},
          {"auger_drop_m", to_mm(s.robot.auger.stroke_m)},
          {"auger_feed_s", to_ms(s.robot.auger.feed_time_s())},
          {"sites", sites},
          {"obstacles", obstacles},
          {"robot_footprint_m", {{"front", to_mm(f.front)}, {"rear", to_mm(f.rear)}, {"half_width", to_mm(f.half_width())}}},
          {"snapshots",
           {{"cameras", n.cameras}, {"width", n.width}, {"height", n.height}, {"start", n.start}, {"drills", n.drills}, {"skips", n.skips},
            {"collisions", n.collisions}, {"end", n.end}, {"every_s", n.every_s}, {"overlays", n.overlays}}}};
}

SnapshotSettings read_snapshot_settings(const std::string& dir) {
  const std::string path = dir + "/scene.json";
  const nlohmann::json j = parse_json(path);
  return field(path, 0, "snapshots", [&] {
    const nlohmann::json& n = j.at("snapshots");
    SnapshotSettings s;
    s.cameras = n.at("cameras").get<std::vector<std::string>>();
    s.width = n.at("width").get<int>(), s.height = n.at("height").get<int>();
    s.start = n.at("start").get<bool>(), s.drills = n.at("drills").get<int>(), s.skips = n.at("skips").get<bool>();
    s.collisions = n.at("collisions").get<bool>(), s.end = n.at("end").get<bool>(), s.every_s = n.at("every_s").get<double>();
    s.overlays = n.value("overlays", std::vector<std::string>{});
    return s;
  });
}

Scene read_scene(const std::string& dir) {
  Scene scene;
  const std::string scene_path = dir + "/scene.json", metrics_path = dir + "/metrics.json";
  const nlohmann::json sj = parse_json(scene_path), m = parse_json(metrics_path);
  field(scene_path, 0, "sites, obstacles or robot_footprint_m", [&] {
    for (const nlohmann::json& s : sj.at("sites")) scene.sites.push_back({{s.at("x").get<double>(), s.at("y").get<double>()}, s.at("label").get<std::string>(), "", 0});
    for (const nlohmann::json& o : sj.at("obstacles")) {
      SceneObstacle ob;
      ob.top = o.at("top").get<double>();
      if (o.contains("circle")) {
        const double x = o["circle"].at(0).get<double>(), y = o["circle"].at(1).get<double>(), r = o["circle"].at(2).get<double>();
        for (int k = 0; k < 24; ++k) ob.outline.emplace_back(x + r * std::cos(k * M_PI / 12), y + r * std::sin(k * M_PI / 12));
        if (o.contains("sphere")) {
          ob.sphere = true;
          ob.centre = {x, y, o["sphere"].at(0).get<double>()};
          ob.radius = o["sphere"].at(1).get<double>();
        }
      } else {
        for (const nlohmann::json& p : o.at("polygon")) ob.outline.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
      }
      if (ob.outline.size() < 3) throw InputError(scene_path, 0, "an obstacle's footprint has under 3 points");
      scene.obstacles.push_back(ob);
    }
    for (const nlohmann::json& r : sj.at("robot_shapes")) {
      SceneShape sh;
      const std::string kind = r.at("kind").get<std::string>();
      sh.kind = kind == "box" ? SceneShape::Kind::Box : kind == "cylinder" ? SceneShape::Kind::Cylinder : SceneShape::Kind::Sphere;
      sh.size = {r.at("size").at(0).get<double>(), r.at("size").at(1).get<double>(), r.at("size").at(2).get<double>()};
      const nlohmann::json& p = r.at("pose");
      sh.pose = Eigen::Translation3d(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()) *
                Eigen::Quaterniond(p.at(3).get<double>(), p.at(4).get<double>(), p.at(5).get<double>(), p.at(6).get<double>()).normalized();
      sh.auger = r.at("auger").get<bool>();
      scene.robot.push_back(sh);
    }
    scene.auger_drop_m = sj.at("auger_drop_m").get<double>();
    scene.auger_feed_s = sj.value("auger_feed_s", 0.0);  // scene.json before it: the auger drops at once
    const nlohmann::json& f = sj.at("robot_footprint_m");
    scene.front = f.at("front").get<double>(), scene.rear = f.at("rear").get<double>(), scene.half_width = f.at("half_width").get<double>();
    return 0;
  });
  field(metrics_path, 0, "scenario, sim_time_s or sites", [&] {
    scene.name = m.at("scenario").get<std::string>();
    scene.end_t = m.at("sim_time_s").get<double>();
    const nlohmann::json& sites = m.at("sites");
    if (sites.size() != scene.sites.size()) throw InputError(metrics_path, 0, "sites: " + std::to_string(sites.size()) + " here, " + std::to_string(scene.sites.size()) + " in scene.json");
    for (std::size_t i = 0; i < sites.size(); ++i) {
      scene.sites[i].status = sites[i].at("status").get<std::string>();
      scene.sites[i].t_done = sites[i].at("t").is_null() ? scene.end_t : sites[i].at("t").get<double>();
    }
    return 0;
  });
  // the first plan's order, and the drill stops' times
  const std::string events_path = dir + "/events.jsonl";
  std::istringstream events(read_text_file(events_path));
  int line_no = 0;
  for (std::string line; std::getline(events, line);) {
    ++line_no;
    const nlohmann::json e = nlohmann::json::parse(line, nullptr, false);
    if (!e.is_object()) throw InputError(events_path, line_no, "not a JSON object");
    const nlohmann::json type = e.value("type", nlohmann::json());
    if ((type == "drill_start" || type == "drill_end") && e.value("t", nlohmann::json()).is_number()) {
      if (type == "drill_start") scene.drill_stops.emplace_back(e["t"].get<double>(), scene.end_t);
      else if (!scene.drill_stops.empty()) scene.drill_stops.back().second = e["t"].get<double>();
    }
    if (type == "plan" && scene.planned_order.empty()) {
      field(events_path, line_no, "order", [&] {
        for (const nlohmann::json& k : e.at("order")) {
          const int site = k.get<int>();
          if (site < 0 || site >= static_cast<int>(scene.sites.size())) throw InputError(events_path, line_no, "order: no site " + std::to_string(site));
          scene.planned_order.push_back(site);
        }
        return 0;
      });
    }
  }
  // the trajectory: t_s, x_m, y_m, yaw_rad by their header's names
  const std::string traj_path = dir + "/trajectory.csv";
  std::istringstream traj(read_text_file(traj_path));
  std::string header;
  std::getline(traj, header);
  const std::vector<std::string> cols = split(header, ',');
  const auto col = [&](const std::string& name) {
    for (std::size_t k = 0; k < cols.size(); ++k)
      if (cols[k] == name) return k;
    throw InputError(traj_path, 1, "no column " + name);
  };
  const std::size_t ct = col("t_s"), cx = col("x_m"), cy = col("y_m"), cyaw = col("yaw_rad"), cv = col("v_mps"), cleg = col("leg"),
                    cphase = col("phase");
  line_no = 1;
  for (std::string line; std::getline(traj, line);) {
    ++line_no;
    const std::vector<std::string> cells = split(line, ',');
    if (cells.size() < cols.size() - 1) throw InputError(traj_path, line_no, "has " + std::to_string(cells.size()) + " fields, the header " + std::to_string(cols.size()));
    try {
      scene.trajectory.push_back({std::stod(cells.at(ct)), std::stod(cells.at(cx)), std::stod(cells.at(cy)), std::stod(cells.at(cyaw)),
                                  std::stod(cells.at(cv)), std::stoi(cells.at(cleg)), cells.at(cphase)});
    } catch (const std::exception&) {
      throw InputError(traj_path, line_no, "not a trajectory sample (t_s, x_m, y_m, yaw_rad, v_mps, leg, phase)");
    }
  }
  return scene;
}

std::vector<FrameTime> frame_times(const SnapshotSettings& n, const std::string& dir) {
  const std::string events_path = dir + "/events.jsonl";
  const nlohmann::json m = parse_json(dir + "/metrics.json");
  const double end = field(dir + "/metrics.json", 0, "sim_time_s", [&] { return m.at("sim_time_s").get<double>(); });
  std::vector<FrameTime> out;
  if (n.start) out.push_back({0, "start", -1});
  std::istringstream events(read_text_file(events_path));
  int drills = 0, line_no = 0;
  for (std::string line; std::getline(events, line);) {
    ++line_no;
    const nlohmann::json e = nlohmann::json::parse(line, nullptr, false);
    if (!e.is_object() || !e.contains("type") || !e["type"].is_string() || !e.contains("t") || !e["t"].is_number())
      throw InputError(events_path, line_no, "not an event (type and t)");
    const std::string type = e["type"].get<std::string>();
    const double t = e["t"].get<double>();
    const int site = e.contains("site") && e["site"].is_number_integer() ? e["site"].get<int>() : -1;
    drills += type == "drill_end";
    const std::string kind = frame_kind(n, type, drills);
    if (!kind.empty()) out.push_back({t, kind, kind == "collision" ? -1 : site});
  }
  if (n.every_s > 0)
    for (long k = 1; every_frame_time(n, k) < end; ++k) out.push_back({every_frame_time(n, k), "every", -1});
  if (n.end) out.push_back({end, "end", -1});
  std::stable_sort(out.begin(), out.end(), [](const FrameTime& a, const FrameTime& b) { return a.t < b.t; });
  return out;
}

}  // namespace romie::sim
