add_library(romie_planner
  src/christofides.cc
  src/construction_arc.cc
  src/construction_common.cc
  src/construction_insertion.cc
  src/construction_path.cc
  src/edge_assembly.cc
  src/exact.cc
  src/held_karp_bound.cc
  src/kicks.cc
  src/lin_kernighan.cc
  src/local_search.cc
  src/metaheuristics.cc
  src/neighbours.cc
  src/partition_crossover.cc
  src/plan.cc
  src/problem.cc
  src/learning_params.cc
  src/q_learning.cc
  src/registry.cc
  src/savings.cc
  src/sites.cc
  src/solve_context.cc
  src/subtour_bound.cc
  src/sweep.cc
  src/two_level_tour.cc
)
add_library(romie::planner ALIAS romie_planner)
target_include_directories(romie_planner PUBLIC ${PROJECT_SOURCE_DIR})
# vectorised max reductions (Q-learning's greedy choice) without -ffast-math
set_source_files_properties(src/q_learning.cc PROPERTIES COMPILE_OPTIONS "-fopenmp-simd;-O3")
find_package(Threads REQUIRED)
target_link_libraries(romie_planner
  PUBLIC romie::common GeographicLib::GeographicLib
  PRIVATE LEMON::lemon nlohmann_json::nlohmann_json Threads::Threads)
if(ROMIE_SANITIZE)
  # GCC 12 reports a false -Wmaybe-uninitialized inside LEMON's containers when instrumented
  set_source_files_properties(src/christofides.cc PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
endif()
