// EXACT: Held-Karp dynamic programming (Bellman 1962; Held & Karp 1962) over subsets.
#pragma once

#include "planner/src/solve_context.h"

namespace romie::planner {

// the largest number of sites EXACT accepts (its table is 2^(n-1) * (n-1) doubles: 168 MiB at 21)
int exact_max_sites(Objective objective);

// the optimal route; throws InputError naming --solver above exact_max_sites()
SolveResult held_karp_exact(const Problem& problem);

}  // namespace romie::planner
