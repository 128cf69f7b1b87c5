#include "sim/mission/site_checks.h"

#include <cmath>
#include <cstdio>

namespace romie::sim {

std::vector<SiteConflict> sites_against_obstacles(const Scenario& s, const std::vector<Obstacle>& obstacles) {
  std::vector<SiteConflict> out;
  const double reach = s.robot.footprint.half_width();
  for (int i = 0; i < static_cast<int>(s.sites_xy.size()); ++i)
    for (const Obstacle& o : obstacles) {
      const double d = o.footprint_distance(s.sites_xy[i]);
      if (d >= reach) continue;
      const int line = i < static_cast<int>(s.sites.line.size()) ? s.sites.line[i] : 0;
      std::string where = s.sites.source + (line > 0 ? ":" + std::to_string(line) : "") + ": site " + std::to_string(i);
      if (!s.sites.id.empty() && !s.sites.id[i].empty()) where += " (" + s.sites.id[i] + ")";
      char gap[64];
      std::snprintf(gap, sizeof gap, "%.2f", d);
      const std::string what = d <= 0 ? " lies inside obstacle '" : " lies " + std::string(gap) + " m from obstacle '";
      out.push_back({i, o.id, d, where + what + o.name + "' (" + s.world.path + ":" + std::to_string(o.line) + ")"});
    }
  return out;
}

}  // namespace romie::sim
