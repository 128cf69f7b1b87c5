#include "sim/render/scene.h"

#include <algorithm>
#include <cmath>

namespace romie::sim {

SceneSample Scene::pose_at(double t) const {
  if (trajectory.empty()) return {};
  const auto it = std::upper_bound(trajectory.begin(), trajectory.end(), t, [](double x, const SceneSample& s) { return x < s.t; });
  return it == trajectory.begin() ? trajectory.front() : *(it - 1);
}

std::string Scene::status_at(int i, double t) const {
  const SceneSite& s = sites[i];
  if (s.status.empty() || t < s.t_done) return "to_do";
  return s.status;
}

double Scene::auger_extension(double t) const {
  for (const auto& [start, end] : drill_stops) {
    if (t < start || t > end) continue;
    if (!(auger_feed_s > 0)) return auger_drop_m;
    return auger_drop_m * std::clamp(std::min(t - start, end - t) / auger_feed_s, 0.0, 1.0);
  }
  return 0;
}

std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> dashes(const std::vector<Eigen::Vector3d>& line, double dash, double gap) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  if (!(dash > 0) || !(gap >= 0)) return out;
  bool on = true;         // in a dash (or in a gap)
  double left = dash;     // of the current dash or gap
  for (std::size_t k = 1; k < line.size(); ++k) {
    const Eigen::Vector3d a = line[k - 1], d = line[k] - a;
    const double len = d.norm();
    double s = 0;
    while (len - s > 0) {
      const double step = std::min(left, len - s);
      if (on) out.emplace_back(a + d * (s / len), a + d * ((s + step) / len));
      s += step;
      left -= step;
      if (left <= 0) on = !on, left = on ? dash : gap;
    }
  }
  return out;
}

}  // namespace romie::sim
