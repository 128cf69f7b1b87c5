add_library(romie_robot
  src/bullet_robot.cc
  src/raycast_robot.cc
  src/rigid_parts.cc
  src/robot_model.cc
  src/drive_model.cc
  src/robot_description.cc
  src/urdf_tree.cc
)
add_library(romie::robot ALIAS romie_robot)
target_include_directories(romie_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(romie_robot
  PUBLIC romie::common Bullet::Bullet Eigen3::Eigen
  PRIVATE urdfdom::urdfdom)
