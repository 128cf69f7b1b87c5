#include "urdf_tree.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "common/input_error.h"
#include "common/text_file.h"

namespace romie::robot::detail {

namespace {

constexpr int kMaxXmlDepth = 64;    // ROMIE's URDF nests 4 deep; tinyxml recurses on depth
constexpr int kMaxElements = 512;   // links and joints together (ROMIE has 13); the builders recurse on chains
constexpr double kMaxOffsetM = 50;  // any origin or size of a robot part: beyond this it is not a field robot

// urdfdom reports why a URDF is invalid through console_bridge; keep its first error for our message
class CaptureErrors final : public console_bridge::OutputHandler {
 public:
  CaptureErrors() { console_bridge::useOutputHandler(this); }
  ~CaptureErrors() override { console_bridge::restorePreviousOutputHandler(); }
  CaptureErrors(const CaptureErrors&) = delete;
  CaptureErrors& operator=(const CaptureErrors&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_.empty()) first_ = text;
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

// mass properties accumulated over the links of one body, in the body's frame
struct MassSum {
  struct Part {
    double m;
    Eigen::Vector3d c;
    Eigen::Matrix3d I;
  };
  std::vector<Part> parts;
  void finish(Body* b) const {
    b->mass = 0;
    b->com.setZero();
    for (const Part& p : parts) b->mass += p.m, b->com += p.m * p.c;
    if (b->mass > 0) b->com /= b->mass;
    b->inertia.setZero();
    for (const Part& p : parts) {  // parallel-axis theorem about the combined centre of mass
      const Eigen::Vector3d d = p.c - b->com;
      b->inertia += p.I + p.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
  }
};

class Builder {
 public:
  Builder(const std::string& path, UrdfTree* tree) : path_(path), tree_(tree) {}

  void add_body(const urdf::Link& link, int parent, const urdf::Joint* joint, const Eigen::Isometry3d& joint_origin) {
    Body b;
    b.name = link.name;
    b.parent = parent;
    if (joint) {
      b.joint_name = joint->name;
      b.joint_origin = joint_origin;
      b.joint = joint->type == urdf::Joint::PRISMATIC ? JointKind::Prismatic : JointKind::Revolute;
      Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!(axis.norm() > 1e-9)) fail_joint(*joint, "axis must be a non-zero vector");
      b.axis = axis.normalized();
      if (joint->limits) {
        b.lower = joint->limits->lower;
        b.upper = joint->limits->upper;
        b.max_effort = joint->limits->effort;
        b.max_velocity = joint->limits->velocity;
      }
      if (joint->type == urdf::Joint::CONTINUOUS) b.lower = b.upper = 0;
    }
    const int index = static_cast<int>(tree_->bodies.size());
    tree_->bodies.push_back(b);
    MassSum mass;
    merge_link(link, index, Eigen::Isometry3d::Identity(), &mass);
    Body& done = tree_->bodies[index];
    mass.finish(&done);
    if (!(done.mass > 0) || done.inertia.diagonal().minCoeff() <= 0)
      fail_link(link.name, "a moving body needs an <inertial> with positive mass and inertia" +
                               (done.merged.empty() ? std::string() : " (links merged into it included)"));
  }

 private:
  // add `link` (at `in_body` in the body's frame) and every link fixed below it to body `index`
  void merge_link(const urdf::Link& link, int index, const Eigen::Isometry3d& in_body, MassSum* mass) {
    tree_->body_of_link[link.name] = index;
    tree_->link_in_body[link.name] = in_body;
    if (link.inertial) {
      const urdf::Inertial& in = *link.inertial;
      if (!(in.mass >= 0) || !std::isfinite(in.mass)) fail_link(link.name, "inertial mass must be >= 0");
      Eigen::Matrix3d I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      if (!I.allFinite()) fail_link(link.name, "inertia must be finite");
      check_inertia(link.name, in.mass, I);
      check_offset(link.name, "inertial origin", in.origin);
      const Eigen::Isometry3d frame = in_body * to_isometry(in.origin);
      mass->parts.push_back({in.mass, frame.translation(), frame.linear() * I * frame.linear().transpose()});
    }
    for (const urdf::CollisionSharedPtr& c : link.collision_array) add_collision(link.name, *c, index, in_body);
    for (const urdf::JointSharedPtr& j : link.child_joints) {
      const urdf::LinkSharedPtr child = find_child(link, *j);
      const urdf::Vector3& o = j->parent_to_joint_origin_transform.position;
      if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.z) || std::abs(o.x) > kMaxOffsetM || std::abs(o.y) > kMaxOffsetM ||
          std::abs(o.z) > kMaxOffsetM)
        fail_joint(*j, "origin must be finite and within " + std::to_string(static_cast<int>(kMaxOffsetM)) + " m of its parent");
      const Eigen::Isometry3d origin = in_body * to_isometry(j->parent_to_joint_origin_transform);
      switch (j->type) {
        case urdf::Joint::FIXED:
          tree_->bodies[index].merged.push_back(child->name);
          merge_link(*child, index, origin, mass);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC:
          add_body(*child, index, j.get(), origin);
          break;
        default:
          fail_joint(*j, "joint type not supported by the simulator (use fixed, continuous, revolute or prismatic)");
      }
    }
  }

  urdf::LinkSharedPtr find_child(const urdf::Link& link, const urdf::Joint& j) const {
    for (const urdf::LinkSharedPtr& l : link.child_links)
      if (l->name == j.child_link_name) return l;
    fail_joint(j, "child link '" + j.child_link_name + "' not found");
  }

  void add_collision(const std::string& link, const urdf::Collision& c, int index, const Eigen::Isometry3d& in_body) {
    if (!c.geometry) fail_link(link, "<collision> without <geometry>");
    CollisionPrimitive p;
    p.link = link;
    check_offset(link, "collision origin", c.origin);
    p.origin = in_body * to_isometry(c.origin);
    switch (c.geometry->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*c.geometry);
        p.kind = CollisionPrimitive::Kind::Box;
        p.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
        p.kind = CollisionPrimitive::Kind::Cylinder;
        p.size = Eigen::Vector3d(cy.radius, cy.length, 0);
        if (!(cy.length > 0)) fail_link(link, "cylinder length must be > 0");
        break;
      }
      case urdf::Geometry::SPHERE: {
        p.kind = CollisionPrimitive::Kind::Sphere;
        p.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(*c.geometry).radius, 0, 0);
        break;
      }
      default:
        fail_link(link, "collision <mesh> is not supported: use box, cylinder or sphere primitives");
    }
    if (!p.size.allFinite() || !(p.size.x() > 0) || (p.kind == CollisionPrimitive::Kind::Box && !(p.size.minCoeff() > 0)))
      fail_link(link, "collision geometry sizes must be > 0");
    if (p.size.maxCoeff() > kMaxOffsetM) fail_link(link, "collision geometry over " + std::to_string(static_cast<int>(kMaxOffsetM)) + " m is not a robot part");
    tree_->bodies[index].shapes.push_back(p);
  }

  // a link's mass and inertia must be a physical body's: finite positive mass (or none at all),
  // a positive definite inertia whose principal moments obey the triangle inequality (each at
  // most the sum of the other two); Bullet integrates anything else into NaN
  void check_inertia(const std::string& link, double mass, const Eigen::Matrix3d& I) const {
    if (mass > 1e5) fail_link(link, "inertial mass over 100 t is not a field robot's");
    if (mass == 0 && I.isZero()) return;
    if (!(mass > 0)) fail_link(link, "an inertia needs a mass > 0");
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d p = eig.eigenvalues();  // ascending
    if (!(p.minCoeff() > 0)) fail_link(link, "inertia must be positive definite (every principal moment > 0)");
    if (p(2) > (p(0) + p(1)) * (1 + 1e-6)) fail_link(link, "inertia breaks the triangle inequality: no body has principal moments like these");
  }
  void check_offset(const std::string& link, const char* what, const urdf::Pose& pose) const {
    const urdf::Vector3& o = pose.position;
    if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.z) || std::abs(o.x) > kMaxOffsetM || std::abs(o.y) > kMaxOffsetM ||
        std::abs(o.z) > kMaxOffsetM)
      fail_link(link, std::string(what) + " must be finite and within " + std::to_string(static_cast<int>(kMaxOffsetM)) + " m of the link");
  }

  [[noreturn]] void fail_link(const std::string& name, const std::string& message) const {
    const auto it = tree_->link_line.find(name);
    throw InputError(path_, it == tree_->link_line.end() ? 0 : it->second, "link '" + name + "': " + message);
  }
  [[noreturn]] void fail_joint(const urdf::Joint& j, const std::string& message) const {
    const auto it = tree_->joint_line.find(j.name);
    throw InputError(path_, it == tree_->joint_line.end() ? 0 : it->second, "joint '" + j.name + "': " + message);
  }

  std::string path_;
  UrdfTree* tree_;
};

// the 1-based line where elements first nest deeper than `cap`, counted before any parser
// recurses into them (comments, CDATA, declarations and processing instructions skipped); 0 if
// they never do
int line_nesting_past(const std::string& xml, int cap) {
  int depth = 0;
  for (std::size_t i = xml.find('<'); i != std::string::npos; i = xml.find('<', i + 1)) {
    auto skip_to = [&](const char* end) {
      const std::size_t e = xml.find(end, i);
      i = e == std::string::npos ? xml.size() : e;
    };
    if (xml.compare(i, 4, "<!--") == 0) skip_to("-->");
    else if (xml.compare(i, 9, "<![CDATA[") == 0) skip_to("]]>");
    else if (xml.compare(i, 2, "<?") == 0 || xml.compare(i, 2, "<!") == 0) skip_to(">");
    else if (xml.compare(i, 2, "</") == 0) depth = std::max(0, depth - 1);
    else {
      const std::size_t e = xml.find('>', i);
      if (e == std::string::npos) break;
      if (xml[e - 1] != '/' && ++depth > cap) return 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(i), '\n'));
      i = e;
    }
  }
  return 0;
}

// the source lines of <link> and <joint> elements; throws on malformed XML
void index_lines(const std::string& path, const std::string& xml, UrdfTree* tree) {
  if (const int line = line_nesting_past(xml, kMaxXmlDepth))
    throw InputError(path, line, "elements nest deeper than " + std::to_string(kMaxXmlDepth) + " levels; a URDF needs 4");
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) throw InputError(path, doc.ErrorRow(), std::string("malformed XML: ") + doc.ErrorDesc());
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw InputError(path, 0, "no <robot> element");
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (!name) continue;
    if (!is_valid_utf8(name)) throw InputError(path, e->Row(), std::string("<") + e->Value() + "> name is not valid UTF-8");
    if (tree->link_line.size() + tree->joint_line.size() >= kMaxElements)
      throw InputError(path, e->Row(), "more than " + std::to_string(kMaxElements) + " links and joints; this is not one field robot");
    if (std::string(e->Value()) == "link") tree->link_line[name] = e->Row();
    if (std::string(e->Value()) == "joint") tree->joint_line[name] = e->Row();
  }
}

// urdfdom's messages name the element at fault ("link 'x' is not unique", "Joint [j] is of type
// PRISMATIC without limits", "Two root links found: [a] and [b]") but give no line: the line of
// the last element it names, joints first (a joint's message may name its links too)
int line_named_in(const UrdfTree& tree, const std::string& message) {
  for (const auto* lines : {&tree.joint_line, &tree.link_line}) {
    int line = 0;
    std::size_t at = 0;
    for (const auto& [name, row] : *lines)
      for (const std::string& quoted : {"'" + name + "'", "[" + name + "]"}) {
        const std::size_t p = message.rfind(quoted);
        if (p != std::string::npos && (line == 0 || p >= at)) line = row, at = p;
      }
    if (line > 0) return line;
  }
  return 0;
}

}  // namespace

UrdfTree load_urdf_tree(const std::string& urdf_path) {
  const std::string xml = read_text_file(urdf_path);
  UrdfTree tree;
  index_lines(urdf_path, xml, &tree);
  urdf::ModelInterfaceSharedPtr model;
  {
    CaptureErrors errors;
    model = urdf::parseURDF(xml);
    if (!model) {
      const std::string why = errors.first().empty() ? "urdfdom rejected it" : errors.first();
      throw InputError(urdf_path, line_named_in(tree, why), "invalid URDF: " + why);
    }
  }
  tree.robot_name = model->getName();
  Builder(urdf_path, &tree).add_body(*model->getRoot(), -1, nullptr, Eigen::Isometry3d::Identity());
  return tree;
}

}  // namespace romie::robot::detail
