// Geometric neighbour lists of the real sites (the dummy node has no position).
#pragma once

#include <vector>

#include "planner/problem.h"

namespace romie::planner {

// the k nearest other sites of every site, nearest first (ties by index)
std::vector<std::vector<int>> nearest_neighbours(const Problem& problem, int k);

// the k nearest plus, in each of the four quadrants around a site, its `per_quadrant` nearest;
// quadrant neighbours keep clustered fields connected across their gaps
std::vector<std::vector<int>> quadrant_neighbours(const Problem& problem, int k, int per_quadrant);

// the edges of a minimum spanning tree of the complete graph on the real sites (dense Prim),
// as parent[i] (-1 for the root 0)
std::vector<int> minimum_spanning_tree(const Problem& problem);

}  // namespace romie::planner
