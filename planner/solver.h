// The solver interface and the registry that finds solvers by the names users type.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/learning_params.h"
#include "planner/problem.h"

namespace romie::planner {

class SolveContext;  // planner/src/solve_context.h: what the solvers share
struct SolveResult;

struct SolveOptions {
  std::uint64_t seed = 1;
  // wall-clock cap; solvers stop early when it passes (results then depend on the machine)
  double time_limit_s = std::numeric_limits<double>::infinity();
  // solver-specific effort (kicks, moves, penalty rounds, episodes); <= 0 means the solver's default
  long effort = 0;
  // threads the default solver's racing trials may use; the answer is the same for any number
  // unless the time limit binds
  int threads = 1;
  // the Q-learners' hyper-parameters and episodes (learning_params.h); the others ignore them
  QLearningParams learning;
};

enum class SolverFamily { FirstSolution, Metaheuristic, ReinforcementLearning, Exact, LinKernighan };
const char* to_string(SolverFamily f);

using SolveFn = std::function<SolveResult(const Problem&, const SolveOptions&, SolveContext&)>;

struct SolverInfo {
  std::string name;                  // the study's (OR-Tools enum) name
  std::vector<std::string> aliases;  // short names
  SolverFamily family;
  bool stochastic;                   // results depend on the seed
  std::string summary;
  SolveFn solve;
};

// every registered solver, in the study's table order, the default last
const std::vector<SolverInfo>& solvers();
// by name or alias, case-insensitive; nullptr if unknown
const SolverInfo* find_solver(const std::string& name);
// the solver used when none is named
const SolverInfo& default_solver();
// true if `name` (a name or alias; empty: the default solver) is a Q-learner, the solvers a
// learning setting applies to
bool is_q_learner(const std::string& name);

}  // namespace romie::planner
