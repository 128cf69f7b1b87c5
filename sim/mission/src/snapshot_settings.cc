#include "sim/mission/snapshot_settings.h"

#include <algorithm>

namespace romie::sim {

bool SnapshotSettings::overlay(const std::string& name) const { return std::find(overlays.begin(), overlays.end(), name) != overlays.end(); }

const std::vector<std::string>& camera_names() {
  static const std::vector<std::string> names = {"overview", "follow", "chase"};
  return names;
}

const std::vector<std::string>& overlay_names() {
  static const std::vector<std::string> names = {"map", "lidar"};
  return names;
}

std::string frame_kind(const SnapshotSettings& n, const std::string& type, int drill_stops) {
  if (type == "drill_end" && n.drills > 0 && drill_stops % n.drills == 0) return "drill";
  if (type == "skip" && n.skips) return "skip";
  if (type == "collision" && n.collisions) return "collision";
  return "";
}

}  // namespace romie::sim
