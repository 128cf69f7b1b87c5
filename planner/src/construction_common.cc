#include <stdexcept>

#include "planner/construction.h"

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
