#include "sim/perception/lidar.h"

#include <cmath>

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>

#include "robot/bullet_math.h"

namespace romie::sim {

namespace {

constexpr double kDeg = M_PI / 180.0;

// obstacles whose bounding boxes overlap the scan volume: the only objects a beam can hit
class CollectInRange final : public btBroadphaseAabbCallback {
 public:
  CollectInRange(std::vector<const btCollisionObject*>* out, int mask) : out_(out), mask_(mask) {}
  bool process(const btBroadphaseProxy* proxy) override {
    if (proxy->m_collisionFilterGroup & mask_) out_->push_back(static_cast<const btCollisionObject*>(proxy->m_clientObject));
    return true;
  }

 private:
  std::vector<const btCollisionObject*>* out_;
  int mask_;
};

}  // namespace

Lidar::Lidar(const robot::LidarParams& params) : params_(params) {
  const bool full_circle = params.fov_deg >= 360 - 1e-9;
  for (int l = 0; l < params.layers; ++l) {
    // layers spread evenly over the vertical field of view, the top one level with the sensor
    const double elevation = params.layers == 1 ? 0.0 : -params.vertical_fov_deg * kDeg * (params.layers - 1 - l) / (params.layers - 1);
    for (int b = 0; b < params.beams; ++b) {
      const double span = params.fov_deg * kDeg;
      const double az = full_circle ? -M_PI + span * b / params.beams
                                    : (params.beams == 1 ? 0.0 : -0.5 * span + span * b / (params.beams - 1));
      directions_.emplace_back(std::cos(elevation) * std::cos(az), std::cos(elevation) * std::sin(az), std::sin(elevation));
      azimuths_.push_back(az);
    }
  }
}

void Lidar::scan(btCollisionWorld& world, const Eigen::Isometry3d& sensor_pose, int obstacle_mask, std::mt19937_64& rng,
                 LidarScan* out) {
  const Eigen::Vector3d origin = sensor_pose.translation();
  const double range = params_.max_range_m;
  out->origin = origin;
  out->returns.resize(directions_.size());
  out->obstacle_hits = 0;

  candidates_.clear();
  CollectInRange collect(&candidates_, obstacle_mask);
  world.getBroadphase()->aabbTest(to_bt(Eigen::Vector3d(origin.array() - range)), to_bt(Eigen::Vector3d(origin.array() + range)), collect);
  // each candidate's horizontal bearing and half-width seen from the sensor, so a beam is cast
  // only against the obstacles in its direction
  struct Sector {
    const btCollisionObject* object;
    double bearing, half_width;
  };
  std::vector<Sector> sectors;
  sectors.reserve(candidates_.size());
  const double sensor_yaw = std::atan2(sensor_pose.linear()(1, 0), sensor_pose.linear()(0, 0));
  for (const btCollisionObject* o : candidates_) {
    btVector3 lo, hi;
    o->getCollisionShape()->getAabb(o->getWorldTransform(), lo, hi);
    const Eigen::Vector3d c = from_bt((lo + hi) * 0.5);
    const double radius = 0.5 * std::hypot(hi.x() - lo.x(), hi.y() - lo.y());
    const double d = std::hypot(c.x() - origin.x(), c.y() - origin.y());
    if (d - radius > range) continue;
    const double half = d <= radius ? M_PI : std::asin(radius / d);
    sectors.push_back({o, std::atan2(c.y() - origin.y(), c.x() - origin.x()) - sensor_yaw, half});
  }
  // a level sensor (flat ground): beam azimuths map to world bearings by the sensor's yaw alone;
  // sectors are widened by the sensor's tilt so a tilted robot misses nothing
  const double tilt = std::acos(std::clamp(sensor_pose.linear()(2, 2), -1.0, 1.0));
  const int beams = params_.beams;
  const std::size_t total = directions_.size();
  lengths_.resize(total);
  fractions_.assign(total, 1.0);
  for (std::size_t i = 0; i < total; ++i) {
    const Eigen::Vector3d dir = sensor_pose.linear() * directions_[i];
    lengths_[i] = range;
    if (dir.z() < -1e-9) lengths_[i] = std::min(range, -origin.z() / dir.z());  // meets the ground first
  }
  // each obstacle is cast against only the beams of its sector (every ring)
  for (const Sector& s : sectors) {
    const double half = s.half_width + tilt + 1e-6;
    auto cast = [&](int b) {
      for (int l = 0; l < params_.layers; ++l) {
        const std::size_t i = static_cast<std::size_t>(l) * beams + b;
        const Eigen::Vector3d dir = sensor_pose.linear() * directions_[i];
        const btVector3 from = to_bt(origin), to = to_bt(Eigen::Vector3d(origin + lengths_[i] * dir));
        btCollisionWorld::ClosestRayResultCallback hit(from, to);
        // GJK, not the default subsimplex cast: that one returns hits on a face's plane metres past
        // the face's edge for beams running nearly along it (phantom obstacles in the map)
        hit.m_flags |= btTriangleRaycastCallback::kF_UseGjkConvexCastRaytest;
        btCollisionWorld::rayTestSingle(btTransform(btQuaternion::getIdentity(), from), btTransform(btQuaternion::getIdentity(), to),
                                        const_cast<btCollisionObject*>(s.object), s.object->getCollisionShape(), s.object->getWorldTransform(), hit);
        if (hit.hasHit() && hit.m_closestHitFraction < fractions_[i]) fractions_[i] = hit.m_closestHitFraction;
      }
    };
    if (half >= M_PI) {
      for (int b = 0; b < beams; ++b) cast(b);
      continue;
    }
    for (int b = 0; b < beams; ++b)  // azimuths are the same for every ring: test them once per beam
      if (std::abs(std::remainder(azimuths_[b] - s.bearing, 2 * M_PI)) <= half) cast(b);
  }
  std::normal_distribution<double> noise(0.0, params_.range_noise_m);
  for (std::size_t i = 0; i < total; ++i) {
    const Eigen::Vector3d dir = sensor_pose.linear() * directions_[i];
    LidarReturn& r = out->returns[i];
    r.obstacle = fractions_[i] < 1.0;
    r.range = fractions_[i] * lengths_[i];
    if (r.obstacle) {
      r.range = std::max(0.0, r.range + (params_.range_noise_m > 0 ? noise(rng) : 0.0));
      ++out->obstacle_hits;
    }
    r.point = origin + r.range * dir;
  }
}

}  // namespace romie::sim
