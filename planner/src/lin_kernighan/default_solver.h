// The default solver (ITERATED_LIN_KERNIGHAN): exact for tiny sets; otherwise iterated LK on
// alpha-nearness candidates from the Held-Karp ascent (widened by the linear programme's support
// where the ascent stalls), from the greedy-edge tour, until its kicks are spent, the tour meets
// the proven bound, or the time limit passes.
#pragma once

#include "planner/src/solve_context.h"

namespace romie::planner {

SolveResult solve_default(const Problem& problem, const SolveOptions& options, SolveContext& context);

}  // namespace romie::planner
