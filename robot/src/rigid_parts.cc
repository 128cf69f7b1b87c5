#include "robot/src/rigid_parts.h"

#include <cmath>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <Eigen/Eigenvalues>

#include "robot/bullet_math.h"

namespace romie::robot::detail {

Eigen::Isometry3d principal_frame(const Eigen::Vector3d& com, const Eigen::Matrix3d& I, Eigen::Vector3d* diagonal) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = com;
  const double off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  if (off <= 1e-12 * I.diagonal().cwiseAbs().sum()) {
    *diagonal = I.diagonal();
    return t;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  t.linear() = axes;
  *diagonal = eig.eigenvalues();
  return t;
}

std::unique_ptr<btCollisionShape> make_primitive(const CollisionPrimitive& p) {
  switch (p.kind) {
    case CollisionPrimitive::Kind::Box: return std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d(0.5 * p.size)));
    case CollisionPrimitive::Kind::Cylinder:
      return std::make_unique<btCylinderShapeZ>(btVector3(p.size.x(), p.size.x(), 0.5 * p.size.y()));
    case CollisionPrimitive::Kind::Sphere: return std::make_unique<btSphereShape>(p.size.x());
  }
  return nullptr;
}

}  // namespace romie::robot::detail
