#include "sim/mission/route_planning.h"

#include "planner/plan.h"
#include "planner/request_error.h"

namespace romie::sim {

namespace {

// the planner's answer, its refusals named by the scenario's key (planner.solver: ...)
planner::PlanResult plan_for(const Scenario& s, const planner::SiteSet& sites, const planner::PlanRequest& request) {
  try {
    return planner::plan(sites, request);
  } catch (const planner::RequestError& e) {
    throw InputError(s.path, 0, "planner." + e.field() + ": " + e.message());
  }
}

// what every plan of the mission asks: the scenario's solver and learning setting, no bound
planner::PlanRequest mission_request(const Scenario& s, std::uint64_t seed) {
  planner::PlanRequest req;
  req.solver = s.mission.solver;
  req.options.seed = seed;
  req.options.learning = s.mission.learning;
  req.lower_bound = false;
  return req;
}

}  // namespace

RoutePlan plan_route(const Scenario& s, std::uint64_t seed) {
  planner::PlanRequest req = mission_request(s, seed);
  req.spec.objective = s.mission.objective;
  req.spec.metric = s.sites.geographic() ? planner::Metric::Geodesic : planner::Metric::Planar;
  req.spec.start = s.mission.start_site;
  const planner::PlanResult r = plan_for(s, s.sites, req);
  RoutePlan p{r.order, r.length, r.solver, std::nullopt};
  if (r.learning) p.learning = planner::describe(*r.learning);
  return p;
}

Replan replan_route(const Scenario& s, std::uint64_t seed, int replans, const Eigen::Vector2d& from, const std::vector<int>& remaining) {
  const bool back = s.mission.returns_to_start();
  if (remaining.size() == 1 && !back) return {remaining, std::nullopt};
  // the robot's position, the remaining sites, and the start again when the route ends there
  planner::SiteSet set;
  set.source = "replan";
  set.kind = planner::CoordinateKind::Planar;
  auto add = [&](const Eigen::Vector2d& p) {
    set.a.push_back(p.x());
    set.b.push_back(p.y());
    set.line.push_back(0);
  };
  add(from);
  for (int site : remaining) add(s.sites_xy[site]);
  if (back) add(s.sites_xy[s.mission.start_site]);
  planner::PlanRequest req = mission_request(s, seed + static_cast<std::uint64_t>(replans));
  req.spec.metric = planner::Metric::Planar;
  req.spec.start = 0;
  req.spec.objective = back ? planner::Objective::Path : planner::Objective::Open;
  if (back) req.spec.end = set.size() - 1;
  const planner::PlanResult r = plan_for(s, set, req);
  Replan out;
  for (int k : r.order)
    if (k > 0 && k <= static_cast<int>(remaining.size())) out.order.push_back(remaining[k - 1]);
  out.length_m = r.length;
  return out;
}

}  // namespace romie::sim
