// Edge assembly crossover's parts (EAX: Nagata & Kobayashi 1997), for two tours that differ in
// entangled ways partition crossover cannot separate. The edges only one tour has form AB-cycles
// (alternately an edge of a and an edge of b); applying one to a swaps its a-edges for its b-edges,
// which leaves a set of subtours, and these are joined by the cheapest 2-exchanges between them
// (EAX's single strategy). The child is a tour near a that carries one piece of b's structure.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/problem.h"

namespace romie::planner {

// the AB-cycles of closed tours a and b over the same nodes, each as nodes c0 c1 ... c(2k-1)
// with (c0,c1), (c2,c3), ... edges of a and (c1,c2), ..., (c(2k-1),c0) edges of b. Every edge in
// exactly one of the tours lies on exactly one cycle; where the walk may go two ways, `seed`
// chooses
std::vector<std::vector<int>> ab_cycles(const std::vector<int>& a, const std::vector<int>& b, std::uint64_t seed);

// a with `cycle`'s a-edges replaced by its b-edges and the subtours this leaves joined, each join
// the cheapest exchange of one edge of the smallest subtour and one edge of another (over
// `candidates`, or every node when no candidate reaches another subtour); tied edges are never
// removed. False, leaving `child` alone, when a lacks one of the cycle's a-edges or has one of its
// b-edges already (a has changed since the cycles were found). `touched` gets the nodes whose
// edges changed
bool assemble(const Problem& problem, const std::vector<std::vector<int>>& candidates, const std::vector<int>& a,
              const std::vector<int>& cycle, std::vector<int>* child, std::vector<int>* touched);

}  // namespace romie::planner
