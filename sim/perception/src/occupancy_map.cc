#include "sim/perception/occupancy_map.h"

#include <cmath>

#include <octomap/OcTree.h>

namespace romie::sim {

OccupancyMap::OccupancyMap(const MappingSettings& settings)
    : settings_(settings), tree_(std::make_unique<octomap::OcTree>(settings.resolution_m)) {}

OccupancyMap::~OccupancyMap() = default;

bool OccupancyMap::occupied(const Eigen::Vector3d& p) const {
  // through a float point, as the inserted clouds are: a point on a cell boundary then keys the same way
  const octomap::OcTreeNode* n = tree_->search(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  return n && tree_->isNodeOccupied(n);
}

bool OccupancyMap::offer(const LidarScan& scan, const Eigen::Isometry3d& sensor_pose) {
  int fresh = 0;
  for (const LidarReturn& r : scan.returns)
    if (r.obstacle && r.point.z() >= settings_.min_obstacle_z_m && !occupied(r.point) && ++fresh >= settings_.min_new_cells) break;
  const bool news = fresh >= settings_.min_new_cells || (!any_ && fresh > 0);
  if (!news && any_) {
    const double travel = (sensor_pose.translation() - last_pose_.translation()).norm();
    const double turn = Eigen::AngleAxisd(last_pose_.linear().transpose() * sensor_pose.linear()).angle();
    if (travel < settings_.refresh_travel_m && turn < settings_.refresh_turn_rad) return false;
  }
  if (scan.obstacle_hits == 0 && any_) {
    last_pose_ = sensor_pose;
    return false;
  }
  insert(scan);
  last_pose_ = sensor_pose;
  any_ = true;
  return true;
}

void OccupancyMap::insert(const LidarScan& scan) {
  octomap::Pointcloud cloud;
  cloud.reserve(static_cast<std::size_t>(scan.obstacle_hits));
  for (const LidarReturn& r : scan.returns)
    if (r.obstacle && r.point.z() >= settings_.min_obstacle_z_m) cloud.push_back(r.point.x(), r.point.y(), r.point.z());
  if (cloud.size() == 0) return;
  // discretize: one ray per end cell (beams that end in the same cell are inserted once)
  tree_->insertPointCloud(cloud, octomap::point3d(scan.origin.x(), scan.origin.y(), scan.origin.z()), -1.0, false, true);
  ++insertions_;
}

}  // namespace romie::sim
