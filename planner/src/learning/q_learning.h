// Q_LEARNING and DOUBLE_Q_LEARNING as the study describes them (its Algorithms 1 and 2): state =
// the current site, action = the next site with visited sites masked, reward = minus the distance,
// epsilon-greedy exploration; by default alpha 0.01, gamma 0.95, epsilon 0.99 decayed by 0.995
// after every step down to 0.01 (learning_params.h has the study code's setting too); Q tables
// start at zero. The answer is the shortest route the agent drove,
// its final greedy walk included. Up to 128 sites the greedy choice is read from every row's
// whole order (whole_row_order.h); above, after the first episodes, whose updates reorder every
// row, it is looked up among each row's leading actions (row_leaders.h), and the
// bootstrap's always among kept row maxima (row_max.h), which give the whole-row scans' answers
// at a fraction of their cost; exploration.h makes the random draws. An
// episode's greedy steps along the start of the greedy walk that training has settled (every
// update there maps its entry to itself) are driven without being computed (greedy_prefix.h).
#pragma once

#include "planner/learning_params.h"
#include "planner/src/solve_context.h"

namespace romie::planner {

// the training episodes a learner with `tables` Q tables gets on `sites` sites by default
long default_episodes(int sites, int tables);
// the episodes a learner with `tables` Q tables trains: the effort, else the setting's, else the default
long training_episodes(const SolveOptions& options, const QLearningParams& params, int sites, int tables);
// the episode from which such a learner keeps its rows' leaders by default
long default_lists_from(int sites, int tables);

// largest site count whose Q table(s) the solver will allocate
int q_learning_max_sites();

SolveResult q_learning(const Problem& problem, const SolveOptions& options, const QLearningParams& params);
SolveResult double_q_learning(const Problem& problem, const SolveOptions& options, const QLearningParams& params);

}  // namespace romie::planner
