# libFuzzer targets (ROMIE_FUZZ=ON, clang): the input readers on any bytes. tools/fuzz.sh builds
# them, lays out seed corpora from the bundled files and runs each for a given time.
foreach(target fuzz_sites fuzz_world fuzz_scenario fuzz_urdf fuzz_robot_params fuzz_polygon fuzz_sweep)
  add_executable(${target} ${target}.cc)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE romie::planner romie::robot romie::sim)
  target_compile_definitions(${target} PRIVATE ROMIE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
