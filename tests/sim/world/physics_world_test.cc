#include "sim/world/physics_world.h"

#include <cmath>

#include <gtest/gtest.h>

#include "robot/raycast_robot.h"
#include "temp_files.h"

namespace romie::sim {
namespace {

const robot::RobotDescription& romie() {
  static const robot::RobotDescription r = robot::load_robot(ROMIE_SOURCE_DIR "/robot/romie.yaml");
  return r;
}

Obstacle box(const Eigen::Vector3d& size, const Eigen::Vector2d& at, const std::string& name) {
  Obstacle o;
  o.name = name;
  o.shape = ShapeKind::Box;
  o.size = size;
  o.centre = {at.x(), at.y(), 0.5 * size.z()};
  return o;
}

// drive `seconds` at a fixed command
void drive(PhysicsWorld* w, robot::Twist command, double seconds) {
  w->command(command);
  const long steps = std::lround(seconds / w->clock().step_s());
  for (long i = 0; i < steps; ++i) w->step();
}

// every drive and contact test runs on both robot models: the ray-cast wheels are held to the
// multibody's behaviour (issue 36's fidelity oracle, the drive half)
class FlatGround : public ::testing::TestWithParam<robot::RobotModelKind> {
 protected:
  PhysicsSettings settings() const {
    PhysicsSettings s;
    s.robot_model = GetParam();
    return s;
  }
  WorldDescription world;
  std::vector<Obstacle> none;
};

std::string model_label(const ::testing::TestParamInfo<robot::RobotModelKind>& info) { return robot::model_name(info.param); }

TEST_P(FlatGround, RestsOnItsWheels) {
  PhysicsWorld w(world, none, romie(), {0, 0, 0}, settings());
  drive(&w, {0, 0}, 1.0);
  const BaseState s = w.base_state();
  EXPECT_NEAR(s.position.z(), 0.20, 0.005);  // base_link at axle height
  EXPECT_NEAR(s.roll, 0, 1e-3);
  EXPECT_NEAR(s.pitch, 0, 1e-3);
  EXPECT_NEAR(s.position.head<2>().norm(), 0, 1e-3);
  EXPECT_EQ(w.clock().steps(), 100);
  EXPECT_EQ(w.clock().now_us(), 1000000);
}

TEST_P(FlatGround, DrivesStraightAtTheCommandedSpeed) {
  PhysicsWorld w(world, none, romie(), {0, 0, 0}, settings());
  // 0.5 m/s^2 ramp: 2 s and 1 m to reach 1 m/s, then 9 s more: 10 m in all
  drive(&w, {1.0, 0}, 11.0);
  const BaseState s = w.base_state();
  EXPECT_NEAR(s.v, 1.0, 0.05);
  EXPECT_NEAR(s.position.x(), 10.0, 0.5);
  EXPECT_NEAR(s.position.y(), 0.0, 0.1);
  EXPECT_NEAR(s.yaw, 0.0, 0.01);
}

TEST_P(FlatGround, DrivesStraightAlongAnyHeading) {
  for (const double heading : {M_PI / 4, 2.0, -2.5}) {
    PhysicsWorld w(world, none, romie(), {0, 0, heading}, settings());
    drive(&w, {1.0, 0}, 11.0);
    const BaseState s = w.base_state();
    EXPECT_NEAR(s.position.head<2>().norm(), 10.0, 0.5) << heading;
    EXPECT_NEAR(std::remainder(s.yaw - heading, 2 * M_PI), 0.0, 0.01) << heading;
  }
}

TEST_P(FlatGround, TurnsInPlaceAtNearlyTheCommandedRateAtAnyHeading) {
  std::vector<double> drift;
  for (const double heading : {0.0, M_PI / 4, M_PI / 2}) {
    PhysicsWorld w(world, none, romie(), {0, 0, heading}, settings());
    drive(&w, {0, 0.5}, 2.0);  // settle into the turn
    const double yaw0 = w.base_state().yaw;
    drive(&w, {0, 0.5}, 4.0);
    const double turned = std::remainder(w.base_state().yaw - yaw0, 2 * M_PI);
    EXPECT_NEAR(turned / 4.0, 0.5, 0.05) << heading;  // measured 0.47
    // the heavier rear (auger, analyser) pulls the turning centre back: base_link circles it,
    // the same way at every heading
    drift.push_back(w.base_state().position.head<2>().norm());
    EXPECT_LT(drift.back(), 1.0) << heading;
    EXPECT_NEAR(drift.back(), drift.front(), 0.01) << heading;
  }
}

TEST_P(FlatGround, StopsWhenCommanded) {
  PhysicsWorld w(world, none, romie(), {0, 0, 0}, settings());
  drive(&w, {1.0, 0.3}, 5.0);
  drive(&w, {0, 0}, 3.0);  // 1 m/s at 0.5 m/s^2: stopped after 2 s
  const BaseState s = w.base_state();
  EXPECT_NEAR(s.v, 0, 0.01);
  EXPECT_NEAR(s.omega, 0, 0.01);
  const Eigen::Vector3d p = s.position;
  drive(&w, {0, 0}, 2.0);
  EXPECT_LT((w.base_state().position - p).norm(), 0.01);
}

TEST_P(FlatGround, HonoursTheSpeedLimits) {
  PhysicsWorld w(world, none, romie(), {0, 0, 0}, settings());
  double fastest = 0, fastest_turn = 0;
  w.command({5.0, 0});
  for (int i = 0; i < 800; ++i) w.step(), fastest = std::max(fastest, w.base_state().v);
  w.command({0, 4.0});
  for (int i = 0; i < 800; ++i) w.step(), fastest_turn = std::max(fastest_turn, std::abs(w.base_state().omega));
  EXPECT_NEAR(w.drive().applied().omega, romie().limits.max_yaw_rate, 1e-12);
  EXPECT_LE(fastest, romie().limits.max_speed * 1.02);
  EXPECT_GT(fastest, romie().limits.max_speed * 0.95);
  EXPECT_LE(fastest_turn, romie().limits.max_yaw_rate * 1.1);
}

TEST_P(FlatGround, HoldAdvancesTheClockWithoutPhysics) {
  PhysicsWorld w(world, none, romie(), {0, 0, 0}, settings());
  drive(&w, {1.0, 0}, 3.0);
  const Eigen::Vector3d p = w.base_state().position;
  const auto steps = w.clock().steps();
  w.hold(45.0);
  EXPECT_EQ(w.clock().steps(), steps);
  EXPECT_EQ(w.clock().now_us(), 48000000);
  EXPECT_EQ(w.base_state().position, p);
  EXPECT_EQ(w.drive().applied().v, 0.0);  // the ramp starts again from rest
}

TEST_P(FlatGround, AugerFeedsToItsStrokeWithoutLiftingTheRobot) {
  PhysicsWorld w(world, none, romie(), {0, 0, 0}, settings());
  w.robot().set_auger_target(10.0);  // clamped to the stroke
  drive(&w, {0, 0}, 7.0);            // 0.55 m at 0.1 m/s
  EXPECT_NEAR(w.robot().auger_extension(), romie().auger.stroke_m, 0.005);
  EXPECT_NEAR(w.base_state().position.z(), 0.20, 0.005);  // the auger goes into the soil, not onto it
  w.robot().place_auger(0);
  EXPECT_NEAR(w.robot().auger_extension(), 0.0, 1e-9);
}

using Contacts = FlatGround;
using Determinism = FlatGround;

TEST_P(Contacts, DrivingIntoABoxIsOneCollisionEpisode) {
  WorldDescription world;
  const std::vector<Obstacle> obstacles{box({1, 4, 1}, {5, 0}, "crate")};
  PhysicsWorld w(world, obstacles, romie(), {0, 0, 0}, settings());
  drive(&w, {1.0, 0}, 12.0);  // reaches it after ~4.5 s and keeps pushing
  ASSERT_EQ(w.contacts().collisions(), 1);
  const CollisionEpisode& e = w.contacts().episodes()[0];
  EXPECT_EQ(e.obstacle_name, "crate");
  EXPECT_GT(e.start_s, 3.5);
  EXPECT_LT(e.start_s, 6.0);
  EXPECT_LT(w.contacts().min_clearance_m(), 0.01);
  EXPECT_LT(w.base_state().position.x(), 5.0 - 0.5 - 0.55);  // held back by the box
}

TEST_P(Contacts, PassingAtOneMetreIsNoCollision) {
  WorldDescription world;
  // the robot's widest part is its wheels, 0.58 m either side of the centre line
  const std::vector<Obstacle> obstacles{box({1, 1, 1}, {6, 0.58 + 1.0 + 0.5}, "crate")};
  PhysicsWorld w(world, obstacles, romie(), {0, 0, 0}, settings());
  drive(&w, {1.0, 0}, 14.0);
  EXPECT_GT(w.base_state().position.x(), 10);
  EXPECT_EQ(w.contacts().collisions(), 0);
  EXPECT_NEAR(w.contacts().min_clearance_m(), 1.0, 0.03);
}

TEST_P(Contacts, TouchingTheSameObstacleAgainSoonContinuesTheEpisode) {
  WorldDescription world;
  const std::vector<Obstacle> obstacles{box({1, 4, 1}, {3, 0}, "crate"), box({1, 4, 1}, {-4, 0}, "bin")};
  PhysicsWorld w(world, obstacles, romie(), {0, 0, 0}, settings());
  drive(&w, {1.0, 0}, 6.0);   // into the crate
  drive(&w, {-1.0, 0}, 0.2);  // bounce back a little and in again: same episode
  drive(&w, {1.0, 0}, 1.0);

  EXPECT_EQ(w.contacts().collisions(), 1);
  drive(&w, {-1.0, 0}, 12.0);  // all the way back into the bin: a second episode
  ASSERT_EQ(w.contacts().collisions(), 2);
  EXPECT_EQ(w.contacts().episodes()[1].obstacle_name, "bin");
  EXPECT_EQ(w.contacts().episodes()[1].robot_part, "auger");  // it sticks out behind
}

// a wheel that meets a low boulder drives up it on either model (the multibody's wheel spins; the
// ray-cast chassis' wheel shape drives on it through a surface velocity): measured pitch 0.53 and
// 0.49 rad, base_link 0.42 and 0.39 m up; and the chassis never sinks through the ground
TEST_P(Contacts, AWheelDrivesUpALowBoulderOnEitherModel) {
  Obstacle rock;
  rock.name = "rock";
  rock.shape = ShapeKind::Sphere;
  rock.size = {0.3, 0, 0};
  rock.centre = {3, 0.5, 0.3 - 0.6 * 0.3};  // sunk by 30 % of its diameter, under the left wheels' track
  const std::vector<Obstacle> obstacles{rock};  // a PhysicsWorld keeps a reference: it must outlive it
  PhysicsWorld w(world, obstacles, romie(), {0, 0, 0}, settings());
  drive(&w, {1.0, 0}, 10.0);
  const BaseState s = w.base_state();
  EXPECT_EQ(w.contacts().collisions(), 1);
  EXPECT_GT(std::abs(s.pitch), 0.3);
  EXPECT_LT(std::abs(s.pitch), 0.7);
  EXPECT_GT(s.position.z(), 0.3);
  EXPECT_LT(s.position.z(), 0.5);
}

TEST(RaycastWheels, CarryTheRobotsWeightTheHeavierRearMore) {
  WorldDescription world;
  PhysicsSettings settings;
  settings.robot_model = robot::RobotModelKind::Raycast;
  const std::vector<Obstacle> none;
  PhysicsWorld w(world, none, romie(), {0, 0, 0}, settings);
  drive(&w, {0, 0}, 2.0);
  const std::vector<double> loads = dynamic_cast<const robot::RaycastRobot&>(w.robot()).wheel_loads();
  ASSERT_EQ(loads.size(), 4u);  // front left, rear left, front right, rear right
  double total = 0;
  for (double n : loads) total += n;
  EXPECT_NEAR(total, romie().total_mass() * 9.81, 0.005 * total);
  EXPECT_GT(loads[1], 1.05 * loads[0]);  // the auger and analyser sit behind the rear axle
  EXPECT_GT(loads[3], 1.05 * loads[2]);
  EXPECT_NEAR(w.base_state().position.z(), 0.20, 0.002);  // preloaded springs: at the multibody's height
}

TEST_P(Determinism, SameWorldAndCommandsGiveBitIdenticalPoses) {
  WorldDescription world;
  world.fields.push_back(ObstacleField{});
  ObstacleField& f = world.fields.back();
  f.name = "boulder";
  f.count = 40;
  f.area_min = {-20, -20};
  f.area_max = {20, 20};
  f.keep_out_m = 1.5;
  const std::vector<Obstacle> obstacles = place_obstacles(world, {{0, 0}});
  auto run = [&] {
    PhysicsWorld w(world, obstacles, romie(), {0, 0, 0.3}, settings());
    for (int i = 0; i < 3000; ++i) {
      w.command({1.0, 0.5 * std::sin(i * 0.003)});
      w.step();
    }
    return std::make_pair(w.robot().base_link_pose(), w.contacts().collisions());
  };
  const auto a = run(), b = run();
  EXPECT_EQ(a.first.matrix(), b.first.matrix());
  EXPECT_EQ(a.second, b.second);
}

TEST(OtherRobots, AUsersOwnUrdfWithTheSameConventionsDrives) {
  testing::TempDir dir;
  std::string wheels;
  for (const auto& [name, x, y] : {std::tuple{"fl", 0.25, 0.3}, {"rl", -0.25, 0.3}, {"fr", 0.25, -0.3}, {"rr", -0.25, -0.3}})
    wheels += std::string("<link name=\"w_") + name + "\"><inertial><mass value=\"2\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial>"
              "<collision><geometry><sphere radius=\"0.12\"/></geometry></collision></link>"
              "<joint name=\"j_" + name + "\" type=\"continuous\"><parent link=\"chassis\"/><child link=\"w_" + name + "\"/>"
              "<origin xyz=\"" + std::to_string(x) + " " + std::to_string(y) + " 0\"/><axis xyz=\"0 1 0\"/><limit effort=\"30\" velocity=\"10\"/></joint>";
  dir.write("scout.urdf", "<robot name=\"scout\"><link name=\"chassis\"><inertial><mass value=\"30\"/>"
                          "<inertia ixx=\"0.5\" ixy=\"0\" ixz=\"0\" iyy=\"0.8\" iyz=\"0\" izz=\"1.0\"/></inertial>"
                          "<collision><origin xyz=\"0 0 0.1\"/><geometry><box size=\"0.7 0.4 0.2\"/></geometry></collision></link>" +
                              wheels +
                              "<link name=\"scanner\"/><joint name=\"scan_mount\" type=\"fixed\"><parent link=\"chassis\"/><child link=\"scanner\"/><origin xyz=\"0.3 0 0.3\"/></joint>"
                              "<link name=\"probe\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>"
                              "<joint name=\"probe_feed\" type=\"prismatic\"><parent link=\"chassis\"/><child link=\"probe\"/><origin xyz=\"-0.3 0 0\"/>"
                              "<axis xyz=\"0 0 -1\"/><limit lower=\"0\" upper=\"0.3\" effort=\"100\" velocity=\"0.05\"/></joint></robot>");
  const std::string params = dir.write("scout.yaml", R"(
urdf: scout.urdf
base_link: chassis
wheels: {left: [j_fl, j_rl], right: [j_fr, j_rr]}
drive: {max_speed_mps: 0.8, max_accel_mps2: 1.0, max_yaw_rate_radps: 1.0, max_yaw_accel_radps2: 2.0}
lidar: {link: scanner}
auger: {joint: probe_feed}
)");
  const robot::RobotDescription scout = robot::load_robot(params);
  EXPECT_DOUBLE_EQ(scout.geometry.wheel_radius, 0.12);
  EXPECT_NEAR(scout.geometry.track_width, 0.6, 1e-12);
  EXPECT_NEAR(scout.lidar.mount.translation().z(), 0.3, 1e-12);
  WorldDescription world;
  for (const robot::RobotModelKind model : {robot::RobotModelKind::Multibody, robot::RobotModelKind::Raycast}) {
    PhysicsSettings settings;
    settings.robot_model = model;
    const std::vector<Obstacle> none;
    PhysicsWorld w(world, none, scout, {0, 0, 0}, settings);
    drive(&w, {0.8, 0}, 5.0);
    EXPECT_NEAR(w.base_state().v, 0.8, 0.04) << robot::model_name(model);
    EXPECT_NEAR(w.base_state().position.x(), 0.8 * 5.0 - 0.32, 0.2) << robot::model_name(model);  // less the 0.8 s ramp's 0.32 m
  }
}

INSTANTIATE_TEST_SUITE_P(Models, FlatGround, ::testing::Values(robot::RobotModelKind::Multibody, robot::RobotModelKind::Raycast), model_label);
INSTANTIATE_TEST_SUITE_P(Models, Contacts, ::testing::Values(robot::RobotModelKind::Multibody, robot::RobotModelKind::Raycast), model_label);
INSTANTIATE_TEST_SUITE_P(Models, Determinism, ::testing::Values(robot::RobotModelKind::Multibody, robot::RobotModelKind::Raycast), model_label);

}  // namespace
}  // namespace romie::sim
