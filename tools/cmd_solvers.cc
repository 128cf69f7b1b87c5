// romie solvers: every solver's name, aliases, family and one line on what it does.
#include <iostream>

#include "planner/solver.h"
#include "tools/cli_options.h"

namespace romie::tools {

namespace {

int list_solvers() {
  for (const auto& s : planner::solvers()) {
    std::cout << s.name;
    for (const auto& al : s.aliases) std::cout << (&al == &s.aliases.front() ? " (" : ", ") << al;
    if (!s.aliases.empty()) std::cout << ")";
    std::cout << "  [" << planner::to_string(s.family) << (s.stochastic ? ", seeded" : "") << "] " << s.summary
              << (&s == &planner::default_solver() ? "  <- default" : "") << "\n";
  }
  return 0;
}

}  // namespace

Command add_solvers_command(CLI::App& app) { return {app.add_subcommand("solvers", "list the solvers and their aliases"), list_solvers}; }

}  // namespace romie::tools
