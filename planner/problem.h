// The immutable instance every solver sees: a symmetric closed tour over size() nodes.
//
// All three objectives are one closed-tour problem (DESIGN.md, "one solver core serves all three"):
//   closed  the sites themselves;
//   open    the sites plus one dummy node that costs 0 to every site, tied to the start;
//   path    the sites, with the edge start-end tied.
// A tied ("fixed") edge costs -big(), so no improving move removes it and every 1-tree holds it.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "planner/sites.h"

namespace romie::planner {

enum class Objective { Closed, Open, Path };
// geodesic: WGS84 metres. deg1e5: Euclidean on (lat, lon) degrees x 1e5, the study's Q-learning
// unit. planar: Euclidean on x,y metres (the only metric for planar input).
enum class Metric { Geodesic, Deg1e5, Planar };

const char* to_string(Objective o);
const char* to_string(Metric m);
// by name (closed, open, path); nullopt for another
std::optional<Objective> find_objective(const std::string& s);
Objective parse_objective(const std::string& s);  // throws RequestError naming the field objective
Metric parse_metric(const std::string& s);        // throws RequestError naming the field metric

struct ProblemSpec {
  Objective objective = Objective::Closed;
  Metric metric = Metric::Geodesic;
  int start = 0;
  int end = -1;  // only for Objective::Path
};

class Problem {
 public:
  // Validates the spec against the sites (start/end range, metric vs. coordinate kind); throws
  // InputError naming the option.
  Problem(const SiteSet& sites, const ProblemSpec& spec);

  int size() const { return nodes_; }   // tour nodes, including the dummy
  int sites() const { return sites_; }  // real sites
  int start() const { return spec_.start; }
  int end() const { return spec_.end; }
  Objective objective() const { return spec_.objective; }
  Metric metric() const { return spec_.metric; }
  bool has_dummy() const { return nodes_ > sites_; }
  int fixed_a() const { return fixed_a_; }  // -1 when no edge is tied
  int fixed_b() const { return fixed_b_; }
  double big() const { return big_; }

  // optimisation cost of edge i-j: straight-line metres between the sites (the chord through the
  // ellipsoid for geodesic input, within 1e-7 relative of the geodesic below 10 km; exact for the
  // other metrics), 0 to the dummy, -big() for the tied edge
  double cost(int i, int j) const {
    if ((i == fixed_a_ && j == fixed_b_) || (i == fixed_b_ && j == fixed_a_)) return -big_;
    if (i >= sites_ || j >= sites_) return 0.0;
    return distance(i, j);
  }
  // straight-line optimisation distance between two real sites (no tie, no dummy)
  double distance(int i, int j) const {
    const Point& p = pts_[i];
    const Point& q = pts_[j];
    const double dx = p.x - q.x, dy = p.y - q.y, dz = p.z - q.z;
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  bool is_fixed(int i, int j) const {
    return (i == fixed_a_ && j == fixed_b_) || (i == fixed_b_ && j == fixed_a_);
  }
  // planar position of a site in the optimisation frame (east, north for geographic input)
  double x(int i) const { return pts_[i].x; }
  double y(int i) const { return pts_[i].y; }

  // total optimisation cost of a closed tour over all nodes (tied edges count -big())
  double tour_cost(const std::vector<int>& tour) const;
  // the site order (start first, dummy removed, path end last) described by a closed tour
  std::vector<int> order_from_tour(const std::vector<int>& tour) const;
  // the closed tour over all nodes that visits the sites in `order`
  std::vector<int> tour_from_order(const std::vector<int>& order) const;
  // length of a site order in the chosen metric (exact geodesic for Geodesic), closing the loop
  // only for Objective::Closed
  double route_length(const std::vector<int>& order) const;
  // length of a site order in optimisation costs, same closing rule
  double route_cost(const std::vector<int>& order) const;
  // distance between two sites in the chosen metric
  double metric_distance(int i, int j) const;
  // "m" or "deg1e5 units"
  const char* units() const;

  const SiteSet& site_set() const { return *site_set_; }

 private:
  struct Point {
    double x, y, z;
  };
  const SiteSet* site_set_;
  ProblemSpec spec_;
  int sites_ = 0;
  int nodes_ = 0;
  int fixed_a_ = -1, fixed_b_ = -1;
  double big_ = 0.0;
  std::vector<Point> pts_;
};

// true when `tour` is a permutation of 0..problem.size()-1 holding the tied edge (if any)
bool is_valid_tour(const Problem& problem, const std::vector<int>& tour);

}  // namespace romie::planner
