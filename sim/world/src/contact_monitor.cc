#include "sim/world/contact_monitor.h"

#include <algorithm>

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include "robot/robot_model.h"

namespace romie::sim {

namespace {

// which side of a robot/obstacle pair is which; false for any other pair (ground, robot-robot)
bool robot_obstacle_pair(const btCollisionObject* a, const btCollisionObject* b, int* obstacle, int* body) {
  const int ia = a->getUserIndex(), ib = b->getUserIndex();
  if (ia <= robot::kRobotUserIndexBase && ib >= 0) {
    *body = robot::kRobotUserIndexBase - ia, *obstacle = ib;
    return true;
  }
  if (ib <= robot::kRobotUserIndexBase && ia >= 0) {
    *body = robot::kRobotUserIndexBase - ib, *obstacle = ia;
    return true;
  }
  return false;
}

// the body a contact point is on when the robot's collider holds several bodies' shapes (each
// child shape carries its body's index); `body` is left as it is otherwise
void refine_part(const btPersistentManifold* m, const btManifoldPoint& p, int* body) {
  const bool robot_first = m->getBody0()->getUserIndex() <= robot::kRobotUserIndexBase;
  const btCollisionShape* shape = (robot_first ? m->getBody0() : m->getBody1())->getCollisionShape();
  const int child = robot_first ? p.m_index0 : p.m_index1;
  if (!shape->isCompound()) return;
  const auto* compound = static_cast<const btCompoundShape*>(shape);
  if (child < 0 || child >= compound->getNumChildShapes()) return;
  const int part = compound->getChildShape(child)->getUserIndex();
  if (part >= 0) *body = part;
}

class CollectObstacles final : public btBroadphaseAabbCallback {
 public:
  explicit CollectObstacles(std::vector<const btCollisionObject*>* out) : out_(out) {}
  bool process(const btBroadphaseProxy* proxy) override {
    const auto* o = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    if (o->getUserIndex() >= 0) out_->push_back(o);
    return true;
  }

 private:
  std::vector<const btCollisionObject*>* out_;
};

// distance between two convex shapes (negative when they overlap)
double convex_distance(const btConvexShape* a, const btTransform& ta, const btConvexShape* b, const btTransform& tb) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(a, b, &simplex, &epa);
  btGjkPairDetector::ClosestPointInput input;
  input.m_transformA = ta;
  input.m_transformB = tb;
  btPointCollector out;
  gjk.getClosestPoints(input, out, nullptr);
  return out.m_hasResult ? out.m_distance : BT_LARGE_FLOAT;
}

double aabb_gap(const btVector3& amin, const btVector3& amax, const btVector3& bmin, const btVector3& bmax) {
  btVector3 d(0, 0, 0);
  for (int k = 0; k < 3; ++k) d[k] = std::max({0.0, bmin[k] - amax[k], amin[k] - bmax[k]});
  return d.length();
}

}  // namespace

ContactMonitor::ContactMonitor(const ContactSettings& settings, std::vector<std::string> obstacle_names, std::vector<std::string> body_names)
    : settings_(settings),
      obstacle_names_(std::move(obstacle_names)),
      body_names_(std::move(body_names)),
      open_episode_(obstacle_names_.size(), -1) {}

void ContactMonitor::update(btCollisionWorld& world, const std::vector<btCollisionObject*>& robot_colliders, double now_s) {
  touching_.clear();
  new_episodes_ = 0;
  btDispatcher* dispatcher = world.getDispatcher();
  for (int i = 0; i < dispatcher->getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    int obstacle = -1, body = -1;
    if (!robot_obstacle_pair(m->getBody0(), m->getBody1(), &obstacle, &body)) continue;
    int touch = -1;
    for (int k = 0; k < m->getNumContacts() && touch < 0; ++k)
      if (m->getContactPoint(k).getDistance() < settings_.touch_distance_m) touch = k;
    if (touch < 0 || std::find(touching_.begin(), touching_.end(), obstacle) != touching_.end()) continue;
    touching_.push_back(obstacle);
    int& open = open_episode_[obstacle];
    if (open >= 0 && now_s - episodes_[open].end_s <= settings_.merge_gap_s) {
      episodes_[open].end_s = now_s;
      continue;
    }
    open = static_cast<int>(episodes_.size());
    refine_part(m, m->getContactPoint(touch), &body);
    episodes_.push_back({now_s, now_s, obstacle, obstacle_names_[obstacle], body_names_[body]});
    ++new_episodes_;
  }
  measure_clearance(world, robot_colliders);
}

void ContactMonitor::measure_clearance(btCollisionWorld& world, const std::vector<btCollisionObject*>& robot_colliders) {
  btVector3 lo(BT_LARGE_FLOAT, BT_LARGE_FLOAT, BT_LARGE_FLOAT), hi = -lo;
  for (const btCollisionObject* c : robot_colliders) {
    if (!c->getBroadphaseHandle()) continue;
    lo.setMin(c->getBroadphaseHandle()->m_aabbMin);
    hi.setMax(c->getBroadphaseHandle()->m_aabbMax);
  }
  const btVector3 pad(settings_.clearance_horizon_m, settings_.clearance_horizon_m, settings_.clearance_horizon_m);
  candidates_.clear();
  CollectObstacles collect(&candidates_);
  world.getBroadphase()->aabbTest(lo - pad, hi + pad, collect);
  double best = settings_.clearance_horizon_m;
  for (const btCollisionObject* o : candidates_) {
    const btBroadphaseProxy* op = o->getBroadphaseHandle();
    if (aabb_gap(lo, hi, op->m_aabbMin, op->m_aabbMax) >= best) continue;
    const auto* obstacle_shape = static_cast<const btConvexShape*>(o->getCollisionShape());
    for (const btCollisionObject* c : robot_colliders) {
      if (!c->getBroadphaseHandle() || aabb_gap(c->getBroadphaseHandle()->m_aabbMin, c->getBroadphaseHandle()->m_aabbMax, op->m_aabbMin, op->m_aabbMax) >= best)
        continue;
      const auto* compound = static_cast<const btCompoundShape*>(c->getCollisionShape());
      for (int k = 0; k < compound->getNumChildShapes(); ++k) {
        const auto* part = static_cast<const btConvexShape*>(compound->getChildShape(k));
        best = std::min(best, convex_distance(part, c->getWorldTransform() * compound->getChildTransform(k), obstacle_shape, o->getWorldTransform()));
      }
    }
  }
  clearance_ = best;
  min_clearance_ = std::min(min_clearance_, best);
}

}  // namespace romie::sim
