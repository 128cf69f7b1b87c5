#include "planner/problem.h"

#include <algorithm>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include "common/input_error.h"
#include "planner/request_error.h"

namespace romie::planner {

const char* to_string(Objective o) {
  switch (o) {
    case Objective::Closed: return "closed";
    case Objective::Open: return "open";
    case Objective::Path: return "path";
  }
  return "?";
}

const char* to_string(Metric m) {
  switch (m) {
    case Metric::Geodesic: return "geodesic";
    case Metric::Deg1e5: return "deg1e5";
    case Metric::Planar: return "planar";
  }
  return "?";
}

std::optional<Objective> find_objective(const std::string& s) {
  if (s == "closed") return Objective::Closed;
  if (s == "open") return Objective::Open;
  if (s == "path") return Objective::Path;
  return std::nullopt;
}

Objective parse_objective(const std::string& s) {
  if (const auto o = find_objective(s)) return *o;
  throw RequestError("objective", "unknown objective '" + s + "' (closed, open or path)");
}

Metric parse_metric(const std::string& s) {
  if (s == "geodesic") return Metric::Geodesic;
  if (s == "deg1e5") return Metric::Deg1e5;
  if (s == "planar") return Metric::Planar;
  throw RequestError("metric", "unknown metric '" + s + "' (geodesic or deg1e5; planar for x,y input)");
}

Problem::Problem(const SiteSet& sites, const ProblemSpec& spec) : site_set_(&sites), spec_(spec) {
  sites_ = sites.size();
  if (sites_ < 2) throw InputError(sites.source, 0, "needs at least 2 sites");
  if (!sites.geographic()) {
    if (spec_.metric == Metric::Deg1e5)
      throw RequestError("metric", "deg1e5 needs lat,lon sites; " + sites.source + " has x,y");
    spec_.metric = Metric::Planar;
  } else if (spec_.metric == Metric::Planar) {
    throw RequestError("metric", "planar needs x,y sites; " + sites.source + " has lat,lon");
  }
  if (spec_.start < 0 || spec_.start >= sites_)
    throw RequestError("start", "site " + std::to_string(spec_.start) + " is out of range 0.." +
                                       std::to_string(sites_ - 1));
  if (spec_.objective == Objective::Path) {
    if (spec_.end < 0 || spec_.end >= sites_)
      throw RequestError("end", "objective path needs an end site in 0.." + std::to_string(sites_ - 1) +
                                       (spec_.end < 0 ? "" : ", got " + std::to_string(spec_.end)));
    if (spec_.end == spec_.start) throw RequestError("end", "end equals start; use the closed objective");
  } else if (spec_.end >= 0) {
    throw RequestError("end", "an end site needs the objective path");
  }

  pts_.resize(sites_);
  if (spec_.metric == Metric::Geodesic) {
    // local east-north-up metres around the first site; straight lines here are ellipsoid chords
    GeographicLib::LocalCartesian enu(sites.a[0], sites.b[0], 0.0, GeographicLib::Geocentric::WGS84());
    for (int i = 0; i < sites_; ++i) enu.Forward(sites.a[i], sites.b[i], 0.0, pts_[i].x, pts_[i].y, pts_[i].z);
  } else if (spec_.metric == Metric::Deg1e5) {
    for (int i = 0; i < sites_; ++i) pts_[i] = {sites.b[i] * 1e5, sites.a[i] * 1e5, 0.0};
  } else {
    for (int i = 0; i < sites_; ++i) pts_[i] = {sites.a[i], sites.b[i], 0.0};
  }

  nodes_ = sites_;
  if (spec_.objective == Objective::Open) {
    nodes_ = sites_ + 1;
    fixed_a_ = spec_.start, fixed_b_ = sites_;
  } else if (spec_.objective == Objective::Path) {
    fixed_a_ = spec_.start, fixed_b_ = spec_.end;
  }
  if (fixed_a_ >= 0) {
    // any tour without the tied edge must cost more than any tour with it
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (const Point& p : pts_) {
      const double c[3] = {p.x, p.y, p.z};
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
    }
    const double diameter = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                      (hi[2] - lo[2]) * (hi[2] - lo[2]));
    big_ = 2.0 * (nodes_ + 1) * std::max(diameter, 1.0);
  }
}

double Problem::tour_cost(const std::vector<int>& tour) const {
  double sum = 0;
  for (size_t k = 0; k < tour.size(); ++k) sum += cost(tour[k], tour[(k + 1) % tour.size()]);
  return sum;
}

std::vector<int> Problem::order_from_tour(const std::vector<int>& tour) const {
  const int n = static_cast<int>(tour.size());
  std::vector<int> pos(n);
  for (int k = 0; k < n; ++k) pos[tour[k]] = k;
  const int s = pos[spec_.start];
  // walk away from the tied partner so that it comes last
  int step = 1;
  if (fixed_b_ >= 0 && tour[(s + 1) % n] == fixed_b_) step = n - 1;
  std::vector<int> order;
  order.reserve(sites_);
  for (int k = 0; k < n; ++k) {
    const int c = tour[(s + step * k) % n];
    if (c < sites_) order.push_back(c);
  }
  return order;
}

std::vector<int> Problem::tour_from_order(const std::vector<int>& order) const {
  std::vector<int> tour = order;
  if (has_dummy()) tour.push_back(sites_);
  return tour;
}

double Problem::metric_distance(int i, int j) const {
  if (spec_.metric == Metric::Geodesic) {
    double d = 0;
    GeographicLib::Geodesic::WGS84().Inverse(site_set_->a[i], site_set_->b[i], site_set_->a[j],
                                             site_set_->b[j], d);
    return d;
  }
  const Point& p = pts_[i];
  const Point& q = pts_[j];
  return std::hypot(p.x - q.x, p.y - q.y);
}

double Problem::route_length(const std::vector<int>& order) const {
  double sum = 0;
  for (size_t k = 0; k + 1 < order.size(); ++k) sum += metric_distance(order[k], order[k + 1]);
  if (spec_.objective == Objective::Closed && order.size() > 1) sum += metric_distance(order.back(), order.front());
  return sum;
}

double Problem::route_cost(const std::vector<int>& order) const {
  double sum = 0;
  for (size_t k = 0; k + 1 < order.size(); ++k) sum += distance(order[k], order[k + 1]);
  if (spec_.objective == Objective::Closed && order.size() > 1) sum += distance(order.back(), order.front());
  return sum;
}

const char* Problem::units() const { return spec_.metric == Metric::Deg1e5 ? "deg1e5" : "m"; }

bool is_valid_tour(const Problem& problem, const std::vector<int>& tour) {
  const int n = problem.size();
  if (static_cast<int>(tour.size()) != n) return false;
  std::vector<int> pos(n, -1);
  for (int k = 0; k < n; ++k) {
    if (tour[k] < 0 || tour[k] >= n || pos[tour[k]] >= 0) return false;
    pos[tour[k]] = k;
  }
  if (problem.fixed_a() < 0) return true;
  const int d = std::abs(pos[problem.fixed_a()] - pos[problem.fixed_b()]);
  return d == 1 || d == n - 1;
}

}  // namespace romie::planner
