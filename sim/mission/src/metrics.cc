#include "sim/mission/metrics.h"

namespace romie::sim {

std::size_t Metrics::sites_skipped() const {
  std::size_t k = 0;
  for (const SiteOutcome& s : sites) k += s.status == SiteStatus::Skipped;
  return k;
}

nlohmann::json Metrics::to_json() const {
  nlohmann::json skipped = nlohmann::json::array(), in_order = nlohmann::json::array();
  for (const SiteOutcome& r : sites) {
    if (r.status == SiteStatus::Skipped) skipped.push_back({{"site", r.site}, {"reason", r.skip ? r.skip->text() : ""}, {"t", r.time_s}});
    in_order.push_back({{"site", r.site}, {"outcome", to_string(r.status)}, {"t", r.time_s}});
  }
  const WallTimes& w = wall_breakdown;
  return {
      {"scenario", scenario},
      {"seed", seed},
      {"completed", completed},
      {"end_reason", end.text()},
      {"time_to_complete_s", time_to_complete_s},
      {"drill_stops", drill_stops},
      {"sites_total", sites_total},
      {"sites_skipped", skipped.size()},
      {"skipped", skipped},
      {"sites_in_order", in_order},
      {"distance_driven_m", distance_driven_m},
      {"planned_length_m", planned_length_m},
      {"solver", solver},
      {"collisions", collisions},
      {"min_clearance_m", min_clearance_m},
      {"replans", replans},
      {"recoveries", recoveries},
      {"local_plans", local_plans},
      {"lidar_scans", lidar_scans},
      {"map_insertions", map_insertions},
      {"physics_steps", physics_steps},
      {"driving_time_s", driving_time_s},
      {"obstacles", obstacles},
      {"wall_time_s", wall_time_s},
      {"real_time_factor", real_time_factor()},
      {"wall_time_breakdown_s",
       {{"physics", w.physics}, {"lidar", w.lidar}, {"mapping", w.mapping}, {"local_planning", w.local_planning},
        {"control", w.control}, {"route_planning", w.route_planning}}},
  };
}

}  // namespace romie::sim
