#include "sim/report/scene_file.h"

#include <cmath>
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

}  // namespace

nlohmann::json scene_json(const Scenario& s, const RunRecord& run) {
  nlohmann::json sites = nlohmann::json::array(), obstacles = nlohmann::json::array();
  for (std::size_t i = 0; i < s.sites_xy.size(); ++i)
    sites.push_back({{"x", to_mm(s.sites_xy[i].x())}, {"y", to_mm(s.sites_xy[i].y())}, {"label", s.sites.label(static_cast<int>(i))}});
  for (const Obstacle& o : run.obstacles) {
    if (o.shape == ShapeKind::Box) {
      nlohmann::json ring = nlohmann::json::array();
      for (const Eigen::Vector2d& p : footprint_outline(o)) ring.push_back({to_mm(p.x()), to_mm(p.y())});
      ring.erase(ring.end() - 1);  // the outline comes closed
      obstacles.push_back({{"polygon", ring}});
    } else {
      obstacles.push_back({{"circle", {to_mm(o.centre.x()), to_mm(o.centre.y()), to_mm(o.footprint_radius())}}});
    }
  }
  const robot::Footprint& f = s.robot.footprint;
  const SnapshotSettings& n = s.snapshots;
  return {{"format", 1},
          {"sites", sites},
          {"obstacles", obstacles},
          {"robot_footprint_m", {{"front", to_mm(f.front)}, {"rear", to_mm(f.rear)}, {"half_width", to_mm(f.half_width())}}},
          {"snapshots",
           {{"cameras", n.cameras}, {"width", n.width}, {"height", n.height}, {"start", n.start}, {"drills", n.drills}, {"skips", n.skips},
            {"collisions", n.collisions}, {"end", n.end}, {"every_s", n.every_s}}}};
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
      std::vector<Eigen::Vector2d> ring;
      if (o.contains("circle")) {
        const double x = o["circle"].at(0).get<double>(), y = o["circle"].at(1).get<double>(), r = o["circle"].at(2).get<double>();
        for (int k = 0; k < 24; ++k) ring.emplace_back(x + r * std::cos(k * M_PI / 12), y + r * std::sin(k * M_PI / 12));
      } else {
        for (const nlohmann::json& p : o.at("polygon")) ring.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
      }
      if (ring.size() < 3) throw InputError(scene_path, 0, "an obstacle's footprint has under 3 points");
      scene.obstacles.push_back(ring);
    }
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
  // the first plan's order
  const std::string events_path = dir + "/events.jsonl";
  std::istringstream events(read_text_file(events_path));
  int line_no = 0;
  for (std::string line; std::getline(events, line);) {
    ++line_no;
    const nlohmann::json e = nlohmann::json::parse(line, nullptr, false);
    if (!e.is_object()) throw InputError(events_path, line_no, "not a JSON object");
    if (e.value("type", nlohmann::json()).is_string() && e["type"] == "plan") {
      field(events_path, line_no, "order", [&] {
        for (const nlohmann::json& k : e.at("order")) {
          const int site = k.get<int>();
          if (site < 0 || site >= static_cast<int>(scene.sites.size())) throw InputError(events_path, line_no, "order: no site " + std::to_string(site));
          scene.planned_order.push_back(site);
        }
        return 0;
      });
      break;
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
  const std::size_t ct = col("t_s"), cx = col("x_m"), cy = col("y_m"), cyaw = col("yaw_rad");
  line_no = 1;
  for (std::string line; std::getline(traj, line);) {
    ++line_no;
    const std::vector<std::string> cells = split(line, ',');
    if (cells.size() < cols.size() - 1) throw InputError(traj_path, line_no, "has " + std::to_string(cells.size()) + " fields, the header " + std::to_string(cols.size()));
    try {
      scene.trajectory.push_back({std::stod(cells.at(ct)), std::stod(cells.at(cx)), std::stod(cells.at(cy)), std::stod(cells.at(cyaw))});
    } catch (const std::exception&) {
      throw InputError(traj_path, line_no, "not a number where t_s, x_m, y_m or yaw_rad should be");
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
    if (type == "drill_end" && n.drills > 0 && ++drills % n.drills == 0) out.push_back({t, "drill", site});
    if (type == "skip" && n.skips) out.push_back({t, "skip", site});
    if (type == "collision" && n.collisions) out.push_back({t, "collision", -1});
  }
  if (n.every_s > 0)
    for (double t = n.every_s; t < end; t += n.every_s) out.push_back({t, "every", -1});
  if (n.end) out.push_back({end, "end", -1});
  std::stable_sort(out.begin(), out.end(), [](const FrameTime& a, const FrameTime& b) { return a.t < b.t; });
  return out;
}

}  // namespace romie::sim
