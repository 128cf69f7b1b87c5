add_library(romie_planner
  src/christofides.cc
  src/construction_arc.cc
  src/construction_common.cc
  src/construction_insertion.cc
  src/construction_path.cc
  src/exact.cc
  src/held_karp_bound.cc
  src/lin_kernighan.cc
  src/local_search.cc
  src/metaheuristics.cc
  src/neighbours.cc
  src/plan.cc
  src/problem.cc
  src/q_learning.cc
  src/registry.cc
  src/savings.cc
  src/sites.cc
  src/solve_context.cc
  src/sweep.cc
)
add_library(romie::planner ALIAS romie_planner)
target_include_directories(romie_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(romie_planner
  PUBLIC GeographicLib::GeographicLib
  PRIVATE LEMON::lemon nlohmann_json::nlohmann_json)
