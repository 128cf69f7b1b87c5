add_library(romie_sim
  src/contact_monitor.cc
  src/grid_planner.cc
  src/lidar.cc
  src/local_grid.cc
  src/mission.cc
  src/obstacle_field.cc
  src/occupancy_map.cc
  src/path_follower.cc
  src/physics_world.cc
  src/scenario_file.cc
  src/sim_clock.cc
  src/world_file.cc
)
add_library(romie::sim ALIAS romie_sim)
target_include_directories(romie_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(romie_sim PUBLIC romie::robot romie::planner Bullet::Bullet Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE octomap::octomap GeographicLib::GeographicLib yaml-cpp)
