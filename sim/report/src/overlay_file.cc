#include "sim/report/overlay_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <octomap/OcTree.h>

#include "common/atomic_file.h"
#include "common/input_error.h"
#include "common/text_file.h"

namespace romie::sim {

namespace {

std::string stem(long t_ms) {
  char name[48];
  std::snprintf(name, sizeof name, "overlays/%09ld", t_ms);
  return name;
}

void read_map(const std::string& path, SceneOverlay* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot read it (listed in overlays/overlays.json)");
  octomap::OcTree tree(0.1);  // the file sets the resolution
  if (!tree.readBinary(in)) throw InputError(path, 0, "not an OctoMap binary (.bt) file");
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (tree.isNodeOccupied(*it)) out->occupied.push_back({{it.getX(), it.getY(), it.getZ()}, it.getSize()});
  out->map = true;
}

void read_lidar(const std::string& path, SceneOverlay* out) {
  std::istringstream in(read_text_file(path));
  std::string line;
  if (!std::getline(in, line) || line != "x_m,y_m,z_m,hit") throw InputError(path, 1, "expected the header x_m,y_m,z_m,hit");
  for (int no = 2; std::getline(in, line); ++no) {
    double x, y, z;
    char hit[16] = {};
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%15s", &x, &y, &z, hit) != 4 || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      throw InputError(path, no, "not a lidar return (x_m,y_m,z_m,hit)");
    const std::string h = hit;
    if (h == "obstacle") out->obstacle_hits.emplace_back(x, y, z);
    else if (h == "ground") out->ground_hits.emplace_back(x, y, z);
    else throw InputError(path, no, "hit: expected obstacle or ground, got '" + excerpt(h) + "'");
  }
  out->lidar = true;
}

}  // namespace

void write_overlays(const std::string& dir, const std::vector<OverlayCapture>& captures, const std::string& where) {
  if (captures.empty()) return;
  std::filesystem::create_directories(dir + "/overlays");
  nlohmann::json index = nlohmann::json::array();
  for (const OverlayCapture& c : captures) {
    nlohmann::json e = {{"t", c.t_ms / 1000.0}};
    const std::string s = stem(c.t_ms);
    if (!c.map_bt.empty()) {
      write_file_atomically(dir + "/" + s + "-map.bt", c.map_bt, where);
      e["map"] = s + "-map.bt", e["voxels"] = c.voxels;
    }
    if (!c.lidar_csv.empty()) {
      write_file_atomically(dir + "/" + s + "-lidar.csv", c.lidar_csv, where);
      e["lidar"] = s + "-lidar.csv", e["returns"] = c.returns, e["sensor"] = {c.sensor[0], c.sensor[1], c.sensor[2]};
    }
    index.push_back(e);
  }
  write_file_atomically(dir + "/overlays/overlays.json", index.dump(1) + "\n", where);
}

std::map<long, SceneOverlay> read_overlays(const std::string& dir) {
  std::map<long, SceneOverlay> out;
  const std::string index_path = dir + "/overlays/overlays.json";
  if (!std::filesystem::exists(index_path)) return out;
  const nlohmann::json index = nlohmann::json::parse(read_text_file(index_path), nullptr, false);
  if (!index.is_array()) throw InputError(index_path, 0, "not a JSON list (the run directory is damaged)");
  for (std::size_t k = 0; k < index.size(); ++k) {
    const nlohmann::json& e = index[k];
    const std::string where = "entry " + std::to_string(k + 1);
    if (!e.is_object() || !e.contains("t") || !e["t"].is_number()) throw InputError(index_path, 0, where + ": no time t");
    SceneOverlay o;
    for (const char* file : {"map", "lidar"}) {
      if (!e.contains(file)) continue;
      if (!e[file].is_string() || e[file].get<std::string>().find("..") != std::string::npos)
        throw InputError(index_path, 0, where + ": " + file + " is not a file in overlays/");
      const std::string path = dir + "/" + e[file].get<std::string>();
      if (std::string(file) == "map") read_map(path, &o);
      else read_lidar(path, &o);
    }
    if (o.lidar && e.contains("sensor") && e["sensor"].is_array() && e["sensor"].size() == 3 && e["sensor"][0].is_number())
      o.sensor = {e["sensor"][0].get<double>(), e["sensor"][1].get<double>(), e["sensor"][2].get<double>()};
    out[overlay_key(e["t"].get<double>())] = std::move(o);
  }
  return out;
}

}  // namespace romie::sim
