include(GoogleTest)
add_executable(romie_tests
  planner/sites_test.cc
)
target_link_libraries(romie_tests PRIVATE romie::planner romie_tools GTest::gtest_main)
gtest_discover_tests(romie_tests DISCOVERY_TIMEOUT 60)
