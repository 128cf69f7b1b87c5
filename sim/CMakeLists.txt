add_library(romie_sim
  src/contact_monitor.cc
  src/obstacle_field.cc
  src/physics_world.cc
  src/sim_clock.cc
  src/world_file.cc
)
add_library(romie::sim ALIAS romie_sim)
target_include_directories(romie_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(romie_sim PUBLIC romie::robot romie::planner Bullet::Bullet Eigen3::Eigen PRIVATE GeographicLib::GeographicLib yaml-cpp)
