// Partition crossover of two tours over the same nodes (GPX: Whitley, Hains & Howe 2009). The
// edges only one parent has split the nodes into components, and every edge leaving a component
// is shared. Where both parents run through a component between the same pairs of entry nodes
// (GPX2's test: Tinos, Whitley & Ochoa 2018), the child can take either parent's edges there
// whatever it takes elsewhere, so it takes the cheaper. Other components are offered next, the
// most saving first, each kept only if the child stays one cycle: a difference of one 2-opt move
// is such a component. Used between iterated LK's racing trials, whose tours agree on most edges.
#pragma once

#include <vector>

#include "planner/problem.h"

namespace romie::planner {

struct CrossoverStats {
  int components = 0;   // components of the edges the parents do not share
  int independent = 0;  // of them, those with the same entry pairs in both parents
  int joined = 0;       // the others taken from the longer parent, the child staying one cycle
  int from_other = 0;   // every component taken from the longer parent
};

// the child of two closed tours over all of problem's nodes: the shorter parent, with the other
// parent's edges in the components where they cost less and fit. It costs at most what the
// shorter parent does, and every edge of it is an edge of a parent
std::vector<int> partition_crossover(const Problem& problem, const std::vector<int>& a, const std::vector<int>& b,
                                     CrossoverStats* stats = nullptr);

}  // namespace romie::planner
