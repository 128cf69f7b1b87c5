#include "sim/render/scene.h"

#include <algorithm>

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

}  // namespace romie::sim
