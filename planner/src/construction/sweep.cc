// SWEEP (Gillett & Miller 1974) for one vehicle: sites by polar angle around the start.
#include <algorithm>
#include <cmath>

#include "planner/src/construction/construction.h"

namespace romie::planner {

std::vector<int> sweep(const Problem& problem) {
  const RouteEnds ends = route_ends(problem);
  const int s = ends.start;
  std::vector<std::pair<double, int>> by_angle;
  for (int v = 0; v < problem.sites(); ++v) {
    if (v == s || (!ends.closed && v == ends.terminal)) continue;
    by_angle.emplace_back(std::atan2(problem.y(v) - problem.y(s), problem.x(v) - problem.x(s)), v);
  }
  std::vector<int> route{s};
  if (!by_angle.empty()) {
    std::sort(by_angle.begin(), by_angle.end());
    // begin just after the widest empty wedge, so the sweep does not cross it
    size_t begin = 0;
    double widest = -1;
    for (size_t k = 0; k < by_angle.size(); ++k) {
      const double next = k + 1 < by_angle.size() ? by_angle[k + 1].first : by_angle[0].first + 2 * M_PI;
      if (next - by_angle[k].first > widest) widest = next - by_angle[k].first, begin = (k + 1) % by_angle.size();
    }
    for (size_t k = 0; k < by_angle.size(); ++k) route.push_back(by_angle[(begin + k) % by_angle.size()].second);
  }
  route.push_back(ends.terminal);
  return tour_from_route(problem, ends, route);
}

}  // namespace romie::planner
