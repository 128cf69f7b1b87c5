#include "sim/perception/lidar.h"

#include <cmath>

#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <gtest/gtest.h>

#include "sim/world/physics_world.h"

namespace romie::sim {
namespace {

const robot::RobotDescription& romie() {
  static const robot::RobotDescription r = robot::load_robot(ROMIE_SOURCE_DIR "/robot/romie.yaml");
  return r;
}

Obstacle box_at(const Eigen::Vector3d& size, const Eigen::Vector2d& xy) {
  Obstacle o;
  o.name = "box";
  o.shape = ShapeKind::Box;
  o.size = size;
  o.centre = {xy.x(), xy.y(), 0.5 * size.z()};
  return o;
}

Eigen::Isometry3d sensor_at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

robot::LidarParams params(int beams, int layers, double vfov, double noise) {
  robot::LidarParams p;
  p.beams = beams;
  p.layers = layers;
  p.vertical_fov_deg = vfov;
  p.max_range_m = 12;
  p.range_noise_m = noise;
  return p;
}

class LidarWorld : public ::testing::Test {
 protected:
  WorldDescription world;
  // a 1 m thick, 4 m wide, 2 m tall box whose near face is 4.5 m ahead of the sensor
  std::vector<Obstacle> obstacles{box_at({1, 4, 2}, {5, 0})};
  // the robot parked well away, behind the sensor: rays must not see it
  PhysicsWorld physics{world, obstacles, romie(), {-30, 0, 0}, {}};
  std::mt19937_64 rng{7};
};

TEST_F(LidarWorld, ABeamHitsAKnownBoxAtTheRightRange) {
  Lidar lidar(params(360, 1, 0, 0.0));
  LidarScan scan;
  lidar.scan(physics.sensing(), sensor_at(0, 0, 0.75), kObstacleGroup, rng, &scan);
  ASSERT_EQ(scan.returns.size(), 360u);
  // beam 180 points along +x (azimuths start at -180 degrees)
  const LidarReturn& ahead = scan.returns[180];
  EXPECT_TRUE(ahead.obstacle);
  EXPECT_NEAR(ahead.range, 4.5, 1e-6);
  EXPECT_NEAR(ahead.point.x(), 4.5, 1e-6);
  // 20 degrees off: still the face (4.5 / cos 20 = 4.79 m); 30 degrees off: past its 2 m half-width
  EXPECT_NEAR(scan.returns[200].range, 4.5 / std::cos(20 * M_PI / 180), 1e-6);
  EXPECT_FALSE(scan.returns[210].obstacle);
  EXPECT_DOUBLE_EQ(scan.returns[210].range, 12.0);
  EXPECT_FALSE(scan.returns[0].obstacle);  // behind: nothing within range
  // the face spans atan(2 / 4.5) = 23.96 degrees either side: beams 157..203 hit
  EXPECT_EQ(scan.obstacle_hits, 47);
}

TEST_F(LidarWorld, BeamsAlongAFaceFromCloseByHitOnlyTheBoxItself) {
  // beside the box's far face (x = 5.5), 0.4 m out: beams that run nearly along the face's plane
  // once came back as hits on that plane metres past the box's end (Bullet's default subsimplex
  // ray cast); every return must lie on the box
  Lidar lidar(params(3600, 1, 0, 0.0));
  LidarScan scan;
  lidar.scan(physics.sensing(), sensor_at(5.9, 0.2, 0.75), kObstacleGroup, rng, &scan);
  int hits = 0;
  for (const LidarReturn& r : scan.returns) {
    if (!r.obstacle) continue;
    ++hits;
    EXPECT_TRUE(r.point.x() > 4.5 - 1e-3 && r.point.x() < 5.5 + 1e-3 && std::abs(r.point.y()) < 2 + 1e-3)
        << "a return off the box at (" << r.point.x() << ", " << r.point.y() << ")";
  }
  EXPECT_GT(hits, 1000);  // the face fills most of the half-circle towards it
}

TEST_F(LidarWorld, TiltedRingsMeetTheGroundAndSeeLowObstacles) {
  Lidar lidar(params(360, 4, 15, 0.0));
  LidarScan scan;
  lidar.scan(physics.sensing(), sensor_at(0, 0, 0.75), kObstacleGroup, rng, &scan);
  ASSERT_EQ(scan.returns.size(), 4u * 360u);
  // the -15 degree ring, looking back (beam 0): meets the ground 0.75 / sin 15 = 2.9 m out
  const LidarReturn& down = scan.returns[0];
  EXPECT_FALSE(down.obstacle);
  EXPECT_NEAR(down.range, 0.75 / std::sin(15 * M_PI / 180), 1e-9);
  EXPECT_NEAR(down.point.z(), 0.0, 1e-9);
  // the -5 degree ring ahead hits the box at 4.5 m horizontally, 0.39 m above the ground
  const LidarReturn& low = scan.returns[2 * 360 + 180];
  EXPECT_TRUE(low.obstacle);
  EXPECT_NEAR(low.point.x(), 4.5, 1e-6);
  EXPECT_NEAR(low.point.z(), 0.75 - 4.5 * std::tan(5 * M_PI / 180), 1e-6);
}

TEST_F(LidarWorld, NoiseIsSeeded) {
  Lidar lidar(params(360, 1, 0, 0.02));
  LidarScan a, b, c;
  std::mt19937_64 r1(3), r2(3), r3(4);
  lidar.scan(physics.sensing(), sensor_at(0, 0, 0.75), kObstacleGroup, r1, &a);
  lidar.scan(physics.sensing(), sensor_at(0, 0, 0.75), kObstacleGroup, r2, &b);
  lidar.scan(physics.sensing(), sensor_at(0, 0, 0.75), kObstacleGroup, r3, &c);
  EXPECT_EQ(a.returns[180].range, b.returns[180].range);
  EXPECT_NE(a.returns[180].range, c.returns[180].range);
  EXPECT_NEAR(a.returns[180].range, 4.5, 0.1);
  EXPECT_NE(a.returns[180].range, 4.5);
}

TEST_F(LidarWorld, TheRobotDoesNotSeeItself) {
  Lidar lidar(params(360, 4, 15, 0.0));
  LidarScan scan;
  const Eigen::Isometry3d pose = physics.robot().base_link_pose() * romie().lidar.mount;
  lidar.scan(physics.sensing(), pose, kObstacleGroup, rng, &scan);
  for (const LidarReturn& r : scan.returns) EXPECT_GT(r.range, 1.0);  // the chassis and mast are closer than that
}

}  // namespace
}  // namespace romie::sim
