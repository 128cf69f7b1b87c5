// Pieces both robot models build from a RobotDescription: a body's principal-axes frame (Bullet
// wants a diagonal inertia) and a collision primitive as a Bullet shape.
#pragma once

#include <memory>

#include <Eigen/Geometry>

#include "robot/robot_description.h"

class btCollisionShape;

namespace romie::robot::detail {

// the centre-of-mass frame in which `inertia` (about `com`, in the given axes) is diagonal, and
// that diagonal; the given axes are kept when the inertia is already diagonal in them
Eigen::Isometry3d principal_frame(const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia, Eigen::Vector3d* diagonal);

std::unique_ptr<btCollisionShape> make_primitive(const CollisionPrimitive& p);

}  // namespace romie::robot::detail
