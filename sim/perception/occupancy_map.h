// The robot's map: an OctoMap (octomap::OcTree) fed with lidar scans, each inserted as a point
// cloud with its sensor origin so free space along the beams is carved too. What is inserted, and
// when, is the cost that matters (every 360-beam scan at 10 Hz, naively, caps the whole loop near
// 20x real time): only obstacle returns are inserted (ground returns and empty beams carry no
// obstacle), and only when they show a cell not yet occupied or the robot has moved or turned
// enough since the last insertion to refresh free space.
#pragma once

#include <memory>

#include <Eigen/Geometry>

#include "sim/perception/lidar.h"
#include "sim/perception/mapping_settings.h"

namespace octomap {
class OcTree;
}

namespace romie::sim {

class OccupancyMap {
 public:
  explicit OccupancyMap(const MappingSettings& settings);
  ~OccupancyMap();
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  // insert the scan if it brings something new (see above); returns whether it was inserted
  bool offer(const LidarScan& scan, const Eigen::Isometry3d& sensor_pose);
  // insert the scan's obstacle returns unconditionally
  void insert(const LidarScan& scan);

  const octomap::OcTree& tree() const { return *tree_; }
  // true if the cell holding p is known and occupied
  bool occupied(const Eigen::Vector3d& p) const;
  long insertions() const { return insertions_; }
  long version() const { return insertions_; }  // changes whenever the map does
  const MappingSettings& settings() const { return settings_; }

 private:
  MappingSettings settings_;
  std::unique_ptr<octomap::OcTree> tree_;
  Eigen::Isometry3d last_pose_ = Eigen::Isometry3d::Identity();
  bool any_ = false;
  long insertions_ = 0;
};

}  // namespace romie::sim
