#include <stdexcept>

#include "planner/src/construction/construction.h"

namespace romie::planner {

RouteEnds route_ends(const Problem& problem) {
  switch (problem.objective()) {
    case Objective::Closed: return {problem.start(), problem.size(), true};
    case Objective::Open: return {problem.start(), problem.sites(), false};
    case Objective::Path: return {problem.start(), problem.end(), false};
  }
  throw std::logic_error("unknown objective");
}

double arc(const Problem& problem, const RouteEnds& ends, int i, int j) {
  if (i == problem.size()) i = ends.start;
  if (j == problem.size()) j = ends.start;
  if (i >= problem.sites() || j >= problem.sites()) return 0.0;
  return problem.distance(i, j);
}

std::vector<int> walk_links(const std::vector<std::array<int, 2>>& links, int start) {
  std::vector<int> seq{start};
  for (int prev = -1, cur = start;;) {
    const int nxt = links[cur][0] != prev ? links[cur][0] : links[cur][1];
    if (nxt < 0 || nxt == start) break;
    seq.push_back(nxt);
    prev = cur, cur = nxt;
  }
  return seq;
}

std::vector<int> tour_from_route(const Problem& problem, const RouteEnds& ends, const std::vector<int>& route) {
  std::vector<int> tour;
  tour.reserve(problem.size());
  for (int c : route)
    if (c != problem.size()) tour.push_back(c);
  if (static_cast<int>(tour.size()) != problem.size() || tour.front() != ends.start)
    throw std::logic_error("construction produced an incomplete route");
  return tour;
}

}  // namespace romie::planner
