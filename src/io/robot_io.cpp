#include "duet/io/robot_io.hpp"

#include <yaml-cpp/yaml.h>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "duet/core/error.hpp"
#include "duet/io/paths.hpp"

namespace duet::io {

namespace {

namespace fs = std::filesystem;
using robot::ArmModel;
using robot::RobotModel;
using CollisionBody = robot::CollisionBody;

/// Error helpers: one line, "file:line: key 'k': message".
[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& key,
                       const std::string& message) {
  std::ostringstream os;
  os << file;
  if (node.IsDefined() && node.Mark().line >= 0) os << ":" << node.Mark().line + 1;
  os << ": key '" << key << "': " << message;
  throw Error(os.str());
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "something else";
  }
}

struct Reader {
  std::string file;

  void allowOnly(const YAML::Node& map, const std::string& where,
                 std::initializer_list<const char*> keys) const {
    for (const auto& item : map) {
      const std::string key = item.first.as<std::string>();
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
        fail(file, item.first, where.empty() ? key : where + "." + key, "unknown key");
    }
  }

  YAML::Node required(const YAML::Node& map, const std::string& where,
                      const std::string& key) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) fail(file, map, where.empty() ? key : where + "." + key, "missing");
    return node;
  }

  std::string string(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(file, node, key, "expected a string, got " + describe(node));
    return node.Scalar();
  }

  double number(const YAML::Node& node, const std::string& key) const {
    double v = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || !std::isfinite(v))
      fail(file, node, key, "expected a finite number, got " + describe(node));
    return v;
  }

  bool boolean(const YAML::Node& node, const std::string& key) const {
    bool v = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, v))
      fail(file, node, key, "expected true or false, got " + describe(node));
    return v;
  }

  std::vector<double> numbers(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence())
      fail(file, node, key, "expected a list of numbers, got " + describe(node));
    std::vector<double> out;
    for (std::size_t i = 0; i < node.size(); ++i)
      out.push_back(number(node[i], key + "[" + std::to_string(i) + "]"));
    return out;
  }

  std::vector<std::pair<std::string, std::string>> namePairs(const YAML::Node& node,
                                                             const std::string& key) const {
    if (!node.IsSequence())
      fail(file, node, key, "expected a list of [link, link], got " + describe(node));
    std::vector<std::pair<std::string, std::string>> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node item = node[i];
      const std::string k = key + "[" + std::to_string(i) + "]";
      if (!item.IsSequence() || item.size() != 2)
        fail(file, item, k, "expected [link, link], got " + describe(item));
      out.emplace_back(string(item[0], k), string(item[1], k));
    }
    return out;
  }
};

Pose toPose(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  double x = 0, y = 0, z = 0, w = 1;
  p.rotation.getQuaternion(x, y, z, w);
  out.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return out;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The URDF, with every link's world pose at q = 0.
struct UrdfTree {
  std::string file;
  urdf::ModelInterfaceSharedPtr model;
  std::map<std::string, Pose> world_pose;  ///< at q = 0

  void computePoses(const urdf::LinkConstSharedPtr& link, const Pose& pose) {
    world_pose[link->name] = pose;
    for (const auto& joint : link->child_joints) {
      const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
      if (child) computePoses(child, pose * toPose(joint->parent_to_joint_origin_transform));
    }
  }

  urdf::LinkConstSharedPtr link(const std::string& name, const std::string& key,
                                const Reader& reader, const YAML::Node& node) const {
    urdf::LinkConstSharedPtr l = model->getLink(name);
    if (!l) fail(reader.file, node, key, "link '" + name + "' is not in " + file);
    return l;
  }

  std::vector<CollisionBody> bodies(const urdf::Link& link, int link_index) const {
    std::vector<CollisionBody> out;
    for (std::size_t i = 0; i < link.collision_array.size(); ++i) {
      const auto& collision = link.collision_array[i];
      if (!collision || !collision->geometry) continue;
      robot::CollisionBody body;
      body.name = collision->name.empty() ? link.name + "/" + std::to_string(i) : collision->name;
      body.link = link_index;
      body.origin = toPose(collision->origin);
      const urdf::Geometry& g = *collision->geometry;
      switch (g.type) {
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(g);
          body.shape = Shape::box(b.dim.x, b.dim.y, b.dim.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(g);
          body.shape = endsWith(body.name, "capsule") ? Shape::capsule(c.radius, c.length)
                                                      : Shape::cylinder(c.radius, c.length);
          break;
        }
        case urdf::Geometry::SPHERE:
          body.shape = Shape::sphere(static_cast<const urdf::Sphere&>(g).radius);
          break;
        default:
          throw Error(file + ": link '" + link.name + "': collision '" + body.name +
                      "': only box, cylinder and sphere are supported (no meshes)");
      }
      out.push_back(body);
    }
    return out;
  }
};

/// Checks that the chain follows the UR standard-DH layout and reads its parameters.
robot::UrParameters urParameters(const ArmModel& arm, const std::string& file) {
  auto bad = [&](const std::string& what) -> robot::UrParameters {
    throw Error(file + ": arm " + arm.name + ": ur_kinematics is true but " + what);
  };
  if (arm.dof() != 6) return bad("the chain has " + std::to_string(arm.dof()) + " joints, not 6");
  const double tol = 1e-9;
  const Eigen::Matrix3d rx90 =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d rx_90 = rx90.transpose();
  const Eigen::Matrix3d id = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d rotations[6] = {id, rx90, id, id, rx90, rx_90};
  for (int j = 0; j < 6; ++j) {
    const auto& joint = arm.joints[static_cast<std::size_t>(j)];
    if (!joint.axis.isApprox(Eigen::Vector3d::UnitZ(), tol))
      bad("joint '" + joint.name + "' does not turn about its z axis");
    if (!joint.origin.linear().isApprox(rotations[j], tol))
      bad("joint '" + joint.name + "' is not oriented as standard DH requires");
  }
  auto t = [&](int j) { return arm.joints[static_cast<std::size_t>(j)].origin.translation(); };
  const bool layout = t(0).head<2>().norm() < tol && t(1).norm() < tol &&
                      std::abs(t(2).y()) + std::abs(t(2).z()) < tol && std::abs(t(3).y()) < tol &&
                      std::abs(t(4).x()) + std::abs(t(4).z()) < tol &&
                      std::abs(t(5).x()) + std::abs(t(5).z()) < tol;
  if (!layout) bad("the joint offsets do not follow the standard DH layout");
  robot::UrParameters ur;
  ur.d1 = t(0).z();
  ur.a2 = t(2).x();
  ur.a3 = t(3).x();
  ur.d4 = t(3).z();
  ur.d5 = -t(4).y();
  ur.d6 = t(5).y();
  return ur;
}

ArmModel loadArm(const std::string& arm_name, const YAML::Node& node, const Reader& reader,
                 const UrdfTree& tree) {
  const std::string where = "arms." + arm_name;
  if (!node.IsMap()) fail(reader.file, node, where, "expected a map, got " + describe(node));
  reader.allowOnly(
      node, where,
      {"base_link", "tip_link", "tcp_link", "home", "drop", "ur_kinematics", "max_acceleration",
       "self_collision_exclusions", "cell_exclusions", "hand_preshapes"});
  ArmModel arm;
  arm.name = arm_name;
  const YAML::Node base_node = reader.required(node, where, "base_link");
  const YAML::Node tip_node = reader.required(node, where, "tip_link");
  arm.base_link = reader.string(base_node, where + ".base_link");
  arm.tip_link = reader.string(tip_node, where + ".tip_link");
  arm.tcp_link =
      node["tcp_link"] ? reader.string(node["tcp_link"], where + ".tcp_link") : arm.tip_link;
  const auto base = tree.link(arm.base_link, where + ".base_link", reader, base_node);
  const auto tip = tree.link(arm.tip_link, where + ".tip_link", reader, tip_node);
  tree.link(arm.tcp_link, where + ".tcp_link", reader, node["tcp_link"] ? node["tcp_link"] : node);

  // The base must be rigidly attached to the root.
  for (auto l = base; l->getParent(); l = l->getParent())
    if (l->parent_joint->type != urdf::Joint::FIXED)
      fail(reader.file, base_node, where + ".base_link",
           "link '" + arm.base_link + "' moves with joint '" + l->parent_joint->name + "' of " +
               tree.file + "; a base must be fixed to the root");
  arm.base_pose = tree.world_pose.at(arm.base_link);

  // Chain joints, base to tip.
  std::vector<urdf::JointConstSharedPtr> chain;
  for (auto l = tip; l != base; l = l->getParent()) {
    if (!l->getParent())
      fail(reader.file, tip_node, where + ".tip_link",
           "link '" + arm.tip_link + "' is not below base link '" + arm.base_link + "' in " +
               tree.file);
    chain.push_back(l->parent_joint);
  }
  std::reverse(chain.begin(), chain.end());
  std::map<std::string, int> joint_of_child;  // child link of a chain joint -> joint index
  std::vector<std::string> joint_children;    // joint index -> its child link
  std::string previous_frame = arm.base_link;
  for (const auto& joint : chain) {
    if (joint->type == urdf::Joint::FIXED) continue;
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS)
      throw Error(tree.file + ": joint '" + joint->name + "' of arm " + arm_name +
                  ": only revolute, continuous and fixed joints are supported");
    robot::ArmJoint j;
    j.name = joint->name;
    j.origin =
        tree.world_pose.at(previous_frame).inverse() * tree.world_pose.at(joint->child_link_name);
    j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    if (j.axis.norm() < 1e-12) throw Error(tree.file + ": joint '" + joint->name + "': zero axis");
    j.axis.normalize();
    if (joint->type == urdf::Joint::REVOLUTE && joint->limits) {
      j.limits.lower = joint->limits->lower;
      j.limits.upper = joint->limits->upper;
    }
    if (joint->limits && joint->limits->velocity > 0)
      j.limits.max_velocity = joint->limits->velocity;
    if (node["max_acceleration"]) {
      const double a = reader.number(node["max_acceleration"], where + ".max_acceleration");
      if (a <= 0)
        fail(reader.file, node["max_acceleration"], where + ".max_acceleration",
             "expected a positive number");
      j.limits.max_acceleration = a;
    }
    joint_of_child[joint->child_link_name] = arm.dof();
    joint_children.push_back(joint->child_link_name);
    arm.joints.push_back(j);
    previous_frame = joint->child_link_name;
  }
  if (arm.dof() == 0 || arm.dof() > robot::kMaxArmDof)
    fail(reader.file, node, where,
         "the chain from '" + arm.base_link + "' to '" + arm.tip_link + "' has " +
             std::to_string(arm.dof()) + " revolute joints");

  // Links: the base, then everything below it (depth first), each with its governing joint.
  struct Pending {
    urdf::LinkConstSharedPtr link;
    int parent_joint, parent;
  };
  std::vector<Pending> stack = {{base, -1, -1}};
  while (!stack.empty()) {
    const auto [link, parent_joint, parent] = stack.back();
    stack.pop_back();
    robot::ArmLink l;
    l.name = link->name;
    l.parent = parent;
    const auto found = joint_of_child.find(link->name);
    l.joint = found != joint_of_child.end() ? found->second : parent_joint;
    const Pose joint_frame =
        l.joint < 0 ? arm.base_pose
                    : tree.world_pose.at(joint_children[static_cast<std::size_t>(l.joint)]);
    l.offset = joint_frame.inverse() * tree.world_pose.at(link->name);
    const int index = static_cast<int>(arm.links.size());
    arm.links.push_back(l);
    for (const auto& body : tree.bodies(*link, index)) arm.bodies.push_back(body);
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it)
      stack.push_back({*it, l.joint, index});
  }
  arm.tip = arm.linkIndex(arm.tip_link);
  const int tcp = arm.linkIndex(arm.tcp_link);
  if (tcp < 0 || arm.links[static_cast<std::size_t>(tcp)].joint !=
                     arm.links[static_cast<std::size_t>(arm.tip)].joint)
    fail(reader.file, node["tcp_link"] ? node["tcp_link"] : node, where + ".tcp_link",
         "link '" + arm.tcp_link + "' is not rigidly attached to tip link '" + arm.tip_link + "'");
  arm.tip_to_tcp = tree.world_pose.at(arm.tip_link).inverse() * tree.world_pose.at(arm.tcp_link);

  // Hand preshapes: the bodies of one link exist only while the hand is open, another's only
  // while it is closed. Both links must move with the hand.
  if (const YAML::Node pre = node["hand_preshapes"]) {
    const std::string key = where + ".hand_preshapes";
    if (!pre.IsMap())
      fail(reader.file, pre, key, "expected {open: LINK, closed: LINK}, got " + describe(pre));
    reader.allowOnly(pre, key, {"open", "closed"});
    const int tip_joint = arm.links[static_cast<std::size_t>(arm.tip)].joint;
    std::array<int, 2> links{};
    const std::array<const char*, 2> names{"open", "closed"};
    for (std::size_t k = 0; k < 2; ++k) {
      const YAML::Node n = reader.required(pre, key, names[k]);
      const std::string link = reader.string(n, key + "." + names[k]);
      links[k] = arm.linkIndex(link);
      if (links[k] < 0 || arm.links[static_cast<std::size_t>(links[k])].joint != tip_joint)
        fail(reader.file, n, key + "." + names[k],
             "link '" + link + "' is not a link of arm " + arm_name +
                 " rigidly attached to tip link '" + arm.tip_link + "'");
    }
    if (links[0] == links[1]) fail(reader.file, pre, key, "open and closed name the same link");
    for (auto& body : arm.bodies) {
      if (body.link == links[0]) body.preshape = robot::HandPreshape::Open;
      if (body.link == links[1]) body.preshape = robot::HandPreshape::Closed;
    }
  }

  // Home and drop.
  auto configuration = [&](const char* key) {
    const YAML::Node n = reader.required(node, where, key);
    const std::vector<double> values = reader.numbers(n, where + "." + key);
    if (static_cast<int>(values.size()) != arm.dof())
      fail(reader.file, n, where + "." + key,
           "expected " + std::to_string(arm.dof()) + " joint values, got " +
               std::to_string(values.size()));
    JointVector q = Eigen::Map<const Eigen::VectorXd>(values.data(), arm.dof());
    for (int j = 0; j < arm.dof(); ++j) {
      const auto& lim = arm.joints[static_cast<std::size_t>(j)].limits;
      if (q[j] < lim.lower - 1e-9 || q[j] > lim.upper + 1e-9)
        fail(reader.file, n, where + "." + key,
             "joint '" + arm.joints[static_cast<std::size_t>(j)].name + "' value " +
                 std::to_string(q[j]) + " outside its limits");
    }
    return q;
  };
  arm.home = configuration("home");
  arm.drop = configuration("drop");

  // Self-collision pairs.
  std::set<std::pair<std::string, std::string>> excluded;
  if (node["self_collision_exclusions"]) {
    const std::string key = where + ".self_collision_exclusions";
    for (const auto& [a, b] : reader.namePairs(node["self_collision_exclusions"], key)) {
      for (const auto& name : {a, b})
        if (arm.linkIndex(name) < 0)
          fail(reader.file, node["self_collision_exclusions"], key,
               "link '" + name + "' is not a link of arm " + arm_name);
      excluded.insert({a, b});
      excluded.insert({b, a});
      arm.self_collision_exclusions.emplace_back(a, b);
    }
  }
  for (int a = 0; a < static_cast<int>(arm.bodies.size()); ++a) {
    for (int b = a + 1; b < static_cast<int>(arm.bodies.size()); ++b) {
      const auto& ba = arm.bodies[static_cast<std::size_t>(a)];
      const auto& bb = arm.bodies[static_cast<std::size_t>(b)];
      const auto& la = arm.links[static_cast<std::size_t>(ba.link)];
      const auto& lb = arm.links[static_cast<std::size_t>(bb.link)];
      if (la.joint == lb.joint) continue;                          // rigidly joined
      if (la.parent == bb.link || lb.parent == ba.link) continue;  // parent and child
      if (excluded.count({la.name, lb.name})) continue;
      if (ba.preshape != bb.preshape && ba.preshape != robot::HandPreshape::Any &&
          bb.preshape != robot::HandPreshape::Any)
        continue;  // never there together
      arm.self_pairs.emplace_back(a, b);
    }
  }
  arm.has_ur_kinematics =
      node["ur_kinematics"] && reader.boolean(node["ur_kinematics"], where + ".ur_kinematics");
  if (arm.has_ur_kinematics) arm.ur = urParameters(arm, tree.file);
  return arm;
}

}  // namespace

robot::RobotModel loadRobot(const std::string& name_or_path) {
  std::string file = name_or_path;
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       endsWith(name_or_path, ".yaml") || endsWith(name_or_path, ".yml");
  if (!is_path) file = resolveDataPath("robots/" + name_or_path + ".yaml");
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw Error(file + ": robot description not found" +
                (is_path ? std::string() : " (robot '" + name_or_path + "')"));
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw Error(file + ":" + std::to_string(e.mark.line + 1) + ": bad YAML: " + e.msg);
  }
  Reader reader{file};
  if (!root.IsMap()) fail(file, root, "(top level)", "expected a map, got " + describe(root));
  reader.allowOnly(
      root, "",
      {"name", "urdf", "table_link", "lift_height", "roadmap_size", "roadmap_budget", "arms"});

  RobotModel model;
  model.source = file;
  model.name = root["name"] ? reader.string(root["name"], "name") : fs::path(file).stem().string();
  if (root["lift_height"]) {
    model.lift_height = reader.number(root["lift_height"], "lift_height");
    if (model.lift_height < 0)
      fail(file, root["lift_height"], "lift_height", "expected a number >= 0 (m)");
  }

  for (const auto& [key, value] :
       {std::pair<const char*, int*>{"roadmap_size", &model.roadmap_size},
        {"roadmap_budget", &model.roadmap_budget}}) {
    if (!root[key]) continue;
    const double n = reader.number(root[key], key);
    if (!(n >= 1 && n <= 1000000 && n == std::floor(n)))
      fail(file, root[key], key, "expected a whole number in [1, 1000000]");
    *value = static_cast<int>(n);
  }

  const YAML::Node urdf_node = reader.required(root, "", "urdf");
  fs::path urdf_path = reader.string(urdf_node, "urdf");
  if (urdf_path.is_relative()) urdf_path = fs::path(file).parent_path() / urdf_path;
  UrdfTree tree;
  tree.file = urdf_path.string();
  if (!fs::is_regular_file(urdf_path, ec))
    fail(file, urdf_node, "urdf", "file '" + tree.file + "' does not exist");
  // urdfdom logs its own errors through console_bridge; Duet reports one line of its own.
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  tree.model = urdf::parseURDFFile(tree.file);
  if (!tree.model || !tree.model->getRoot())
    fail(file, urdf_node, "urdf", "'" + tree.file + "' is not a valid URDF");
  tree.computePoses(tree.model->getRoot(), Pose::Identity());

  const YAML::Node arms = reader.required(root, "", "arms");
  if (!arms.IsMap())
    fail(file, arms, "arms", "expected a map with R1 and R2, got " + describe(arms));
  reader.allowOnly(arms, "arms", {"R1", "R2"});
  std::set<std::string> arm_links;
  for (int i = 0; i < kNumArms; ++i) {
    const std::string name = armName(i);
    const YAML::Node arm_node = reader.required(arms, "arms", name);
    model.arms[static_cast<std::size_t>(i)] = loadArm(name, arm_node, reader, tree);
    for (const auto& l : model.arms[static_cast<std::size_t>(i)].links) {
      if (!arm_links.insert(l.name).second)
        fail(file, arm_node, "arms." + name, "link '" + l.name + "' belongs to both arms");
    }
  }

  // Cell bodies: every link no arm moves, posed in the world.
  std::map<std::string, std::vector<int>> cell_bodies_of_link;
  std::vector<urdf::LinkSharedPtr> all_links;
  tree.model->getLinks(all_links);
  std::sort(all_links.begin(), all_links.end(),
            [](const auto& a, const auto& b) { return a->name < b->name; });
  for (const auto& link : all_links) {
    if (arm_links.count(link->name)) continue;
    for (auto body : tree.bodies(*link, -1)) {
      body.origin = tree.world_pose.at(link->name) * body.origin;
      cell_bodies_of_link[link->name].push_back(static_cast<int>(model.cell_bodies.size()));
      model.cell_bodies.push_back(body);
    }
  }

  // Cell exclusions: base link bodies vs the link the base is mounted on, plus listed pairs.
  for (int i = 0; i < kNumArms; ++i) {
    ArmModel& arm = model.arms[static_cast<std::size_t>(i)];
    const YAML::Node arm_node = arms[arm.name];
    std::vector<std::pair<std::string, std::string>> pairs;
    const auto base = tree.model->getLink(arm.base_link);
    if (base->getParent()) pairs.emplace_back(arm.base_link, base->getParent()->name);
    if (arm_node["cell_exclusions"]) {
      const std::string key = "arms." + arm.name + ".cell_exclusions";
      for (const auto& pair : reader.namePairs(arm_node["cell_exclusions"], key)) {
        if (arm.linkIndex(pair.first) < 0)
          fail(file, arm_node["cell_exclusions"], key,
               "link '" + pair.first + "' is not a link of arm " + arm.name);
        if (!tree.model->getLink(pair.second) || arm_links.count(pair.second))
          fail(file, arm_node["cell_exclusions"], key,
               "link '" + pair.second + "' is not a cell link");
        pairs.push_back(pair);
      }
    }
    for (const auto& [arm_link, cell_link] : pairs) {
      const int link_index = arm.linkIndex(arm_link);
      const auto cell = cell_bodies_of_link.find(cell_link);
      if (cell == cell_bodies_of_link.end()) continue;
      for (int b = 0; b < static_cast<int>(arm.bodies.size()); ++b)
        if (arm.bodies[static_cast<std::size_t>(b)].link == link_index)
          for (int c : cell->second) arm.cell_exclusions.emplace_back(b, c);
    }
  }

  // Table: the box of `table_link`, top at z = 0.
  if (root["table_link"]) {
    const std::string name = reader.string(root["table_link"], "table_link");
    const auto found = cell_bodies_of_link.find(name);
    const robot::CollisionBody* box = nullptr;
    if (found != cell_bodies_of_link.end())
      for (int c : found->second)
        if (model.cell_bodies[static_cast<std::size_t>(c)].shape.type == ShapeType::Box)
          box = &model.cell_bodies[static_cast<std::size_t>(c)];
    if (!box)
      fail(file, root["table_link"], "table_link", "'" + name + "' is not a cell link with a box");
    const Eigen::Vector3d half = 0.5 * box->shape.dims;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d corner((k & 1 ? 1 : -1) * half.x(), (k & 2 ? 1 : -1) * half.y(),
                                   (k & 4 ? 1 : -1) * half.z());
      const Eigen::Vector3d w = box->origin * corner;
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    if (std::abs(hi.z()) > 1e-9)
      fail(file, root["table_link"], "table_link",
           "the table's top is at z = " + std::to_string(hi.z()) + ", expected 0");
    model.table = {lo.x(), hi.x(), lo.y(), hi.y(), hi.z() - lo.z()};
  }
  return model;
}

}  // namespace duet::io
