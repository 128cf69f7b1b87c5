add_library(romie_tools bench_physics.cc bench_plan.cc plan_output.cc run_output.cc world_summary.cc)
target_include_directories(romie_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(romie_tools PUBLIC romie::planner romie::robot romie::sim nlohmann_json::nlohmann_json)

add_executable(romie romie.cc)
target_link_libraries(romie PRIVATE romie_tools CLI11::CLI11)
