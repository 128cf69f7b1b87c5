// Held-Karp 1-tree bound with subgradient ascent (Held & Karp 1970/71), and the alpha-nearness
// candidate sets built from the same penalties (Helsgaun 2000): build once, use twice.
#pragma once

#include <limits>
#include <utility>
#include <vector>

#include "planner/problem.h"

namespace romie::planner {

// a sparse set of plausible tour edges: quadrant neighbours (each site's `nearest` nearest and 2
// per quadrant), the minimum spanning tree, every dummy edge and the tied edge; adjacency holds
// (node, cost)
struct CandidateGraph {
  std::vector<std::vector<std::pair<int, double>>> adjacency;
};
CandidateGraph build_candidate_graph(const Problem& problem, int nearest);

// a minimum 1-tree under penalties pi: a spanning tree plus one more edge at the special node
struct OneTree {
  std::vector<int> parent;  // tree parent of each node, -1 at the root
  std::vector<int> order;   // nodes in the order they joined the tree (parents first)
  int special = -1;         // the leaf that carries the extra edge
  int special_partner = -1;
  std::vector<int> degree;
  double weight = 0;        // sum over its edges of cost + pi_i + pi_j
};
// over the candidate graph (fast; used inside the ascent)
OneTree one_tree(const CandidateGraph& graph, const std::vector<double>& pi);
// over the complete graph (O(n^2); its value is a proven lower bound)
OneTree one_tree(const Problem& problem, const std::vector<double>& pi);

struct AscentOptions {
  int max_iterations = 1500;  // enough for every set up to 2000 sites; caps the cost on larger ones
  int max_initial_period = 400;
  // wall-clock cap on the iterations (the best penalties so far are kept; the bound stays proven)
  double time_limit_s = std::numeric_limits<double>::infinity();
};

struct AscentResult {
  std::vector<double> pi;  // the best penalties found
  OneTree tree;            // the complete-graph 1-tree under pi
  double bound = 0;        // proven lower bound on Problem::tour_cost of any tour
  bool tree_is_tour = false;
  int iterations = 0;
  bool hit_time_limit = false;  // stopped by AscentOptions::time_limit_s
};

// subgradient ascent on the candidate graph with the step schedule of LKH; the returned bound is
// recomputed on the complete graph, so it is valid whatever the candidate graph missed
AscentResult held_karp_ascent(const Problem& problem, const CandidateGraph& graph,
                              const AscentOptions& options = {});

// the lower bound on the route length (metres, or deg1e5 units) that an ascent proves
double route_lower_bound(const Problem& problem, const AscentResult& ascent);

// for each node, its k candidate-graph neighbours of least alpha-nearness (ties by cost)
std::vector<std::vector<int>> alpha_nearest(const Problem& problem, const CandidateGraph& graph,
                                            const AscentResult& ascent, int k);

}  // namespace romie::planner
