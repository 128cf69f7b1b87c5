// Eigen <-> Bullet conversions (the project's geometry is Eigen; Bullet has its own types).
#pragma once

#include <Eigen/Geometry>
#include <LinearMath/btTransform.h>

namespace romie {

inline btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d from_bt(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

inline btQuaternion to_bt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
inline Eigen::Quaterniond from_bt(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }

inline btTransform to_bt(const Eigen::Isometry3d& t) {
  return btTransform(to_bt(Eigen::Quaterniond(t.linear()).normalized()), to_bt(Eigen::Vector3d(t.translation())));
}
inline Eigen::Isometry3d from_bt(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = from_bt(t.getRotation()).normalized().toRotationMatrix();
  out.translation() = from_bt(t.getOrigin());
  return out;
}

}  // namespace romie
