#include "sim/perception/occupancy_map.h"

#include <cmath>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

namespace romie::sim {
namespace {

// a scan of a wall x = 5 (|y| <= 2) from (0, 0, 0.75), built by hand: 41 returns on its face
LidarScan wall_scan() {
  LidarScan s;
  s.origin = {0, 0, 0.75};
  for (int i = -20; i <= 20; ++i) {
    LidarReturn r;
    r.point = {5.0, 0.1 * i, 0.75};
    r.range = r.point.head<2>().norm();
    r.obstacle = true;
    s.returns.push_back(r);
    ++s.obstacle_hits;
  }
  LidarReturn ground;  // a ground return: must not become an obstacle
  ground.point = {-2.9, 0, 0.0};
  s.returns.push_back(ground);
  return s;
}

TEST(OccupancyMap, AScannedWallBecomesOccupiedCellsAndTheWayToItFree) {
  OccupancyMap map(MappingSettings{});
  const LidarScan scan = wall_scan();
  EXPECT_TRUE(map.offer(scan, Eigen::Isometry3d(Eigen::Translation3d(scan.origin))));
  for (int i = -20; i <= 20; ++i) EXPECT_TRUE(map.occupied({5.0, 0.1 * i, 0.75})) << i;
  // between the sensor and the wall: known and free
  const octomap::OcTreeNode* free = map.tree().search(2.5, 0.0, 0.75);
  ASSERT_NE(free, nullptr);
  EXPECT_FALSE(map.tree().isNodeOccupied(free));
  // behind the wall and where the ground return fell: unknown
  EXPECT_EQ(map.tree().search(7.0, 0.0, 0.75), nullptr);
  EXPECT_EQ(map.tree().search(-2.9, 0.0, 0.0), nullptr);
  EXPECT_EQ(map.insertions(), 1);
}

TEST(OccupancyMap, TheSameScanFromTheSamePlaceIsNotInsertedAgain) {
  OccupancyMap map(MappingSettings{});
  const LidarScan scan = wall_scan();
  const Eigen::Isometry3d pose(Eigen::Translation3d(scan.origin));
  EXPECT_TRUE(map.offer(scan, pose));
  EXPECT_FALSE(map.offer(scan, pose));  // nothing new, robot has not moved
  // after moving past the refresh distance it is inserted again, to refresh free space
  LidarScan moved = scan;
  moved.origin.x() = -1.5;
  EXPECT_TRUE(map.offer(moved, Eigen::Isometry3d(Eigen::Translation3d(moved.origin))));
  // one or two returns in new cells are range noise at a cell edge: not inserted ...
  LidarScan more = moved;
  more.returns[0].point = {5.05, 3.55, 0.75};
  more.returns[1].point = {5.05, 3.65, 0.75};
  EXPECT_FALSE(map.offer(more, Eigen::Isometry3d(Eigen::Translation3d(more.origin))));
  // ... three are an obstacle coming into view: inserted at once
  more.returns[2].point = {5.05, 3.75, 0.75};
  EXPECT_TRUE(map.offer(more, Eigen::Isometry3d(Eigen::Translation3d(more.origin))));
  EXPECT_TRUE(map.occupied({5.05, 3.75, 0.75}));
  EXPECT_EQ(map.insertions(), 3);
}

}  // namespace
}  // namespace romie::sim
