#include "duet/view/view_plan.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>

#include "duet/core/error.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::view {
namespace {

using nlohmann::json;

/// Typed access to the plan JSON with one-line messages "where: key: expected ..., got ...".
class Reader {
 public:
  Reader(const scene::Scene& scene, std::string where) : scene_(scene), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(where_ + ": " + key + ": " + what);
  }
  const json& at(const json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) fail(path + key, "expected a key '" + key + "'");
    return j.at(key);
  }
  double number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, "expected a number, got " + std::string(j.type_name()));
    return j.get<double>();
  }
  std::string string(const json& j, const std::string& key) const {
    if (!j.is_string()) fail(key, "expected a string, got " + std::string(j.type_name()));
    return j.get<std::string>();
  }
  const json& array(const json& j, const std::string& key) const {
    if (!j.is_array()) fail(key, "expected a list, got " + std::string(j.type_name()));
    return j;
  }
  ObjectId object(const json& j, const std::string& key) const {
    const std::string name = string(j, key);
    const ObjectId id = scene_.objectIndex(name);
    if (id < 0)
      fail(key,
           "object " + name + " is not in scene " + scene_.name + " (a plan for another scene?)");
    return id;
  }
  std::vector<ObjectId> objects(const json& j, const std::string& key) const {
    std::vector<ObjectId> out;
    for (const auto& item : array(j, key)) out.push_back(object(item, key));
    return out;
  }
  ObjectSet set(const json& j, const std::string& key) const {
    ObjectSet out;
    for (ObjectId o : objects(j, key)) out.set(static_cast<std::size_t>(o));
    return out;
  }

 private:
  const scene::Scene& scene_;
  std::string where_;
};

task::RobotState robotState(const Reader& r, const json& j, const std::string& key) {
  const std::string s = r.string(j, key);
  if (s == "Empty") return task::RobotState::Empty;
  if (s == "Null") return task::RobotState::Null;
  if (s == "Free") return task::RobotState::Free;
  if (s == "Blocked") return task::RobotState::Blocked;
  r.fail(key, "expected Empty, Null, Free or Blocked, got " + s);
}

void readTrajectory(const Reader& r, const json& traj, const robot::ArmModel& arm,
                    const std::string& key, ViewAction& out) {
  for (const auto& point : r.array(r.at(traj, "points", key), key + "points")) {
    const double t = r.number(r.at(point, "t", key), key + "points.t");
    const json& q = r.array(r.at(point, "q", key), key + "points.q");
    if (static_cast<int>(q.size()) != arm.dof())
      r.fail(key + "points.q", "expected " + std::to_string(arm.dof()) + " joint values for " +
                                   arm.name + ", got " + std::to_string(q.size()));
    if (!out.t.empty() && t <= out.t.back())
      r.fail(key + "points.t", "expected increasing times, got " + std::to_string(t));
    JointVector v(arm.dof());
    for (int k = 0; k < arm.dof(); ++k) v[k] = r.number(q[k], key + "points.q");
    out.t.push_back(t);
    out.q.push_back(std::move(v));
  }
}

/// A plan for another scene with the same object names still says where it grasped them.
void checkObjectPose(const Reader& r, const json& pose, const scene::Scene& scene, ObjectId object,
                     const std::string& key) {
  const json& xyz = r.array(r.at(pose, "xyz", key + "object_pose."), key + "object_pose.xyz");
  if (xyz.size() != 3) r.fail(key + "object_pose.xyz", "expected [x, y, z]");
  const Eigen::Vector3d planned(r.number(xyz[0], key + "object_pose.xyz"),
                                r.number(xyz[1], key + "object_pose.xyz"),
                                r.number(xyz[2], key + "object_pose.xyz"));
  const auto& o = scene.objects[static_cast<std::size_t>(object)];
  const Eigen::Vector3d at = o.pose.translation();
  if ((planned - at).norm() > 1e-3) {
    std::ostringstream what;
    what << o.id << " was grasped at (" << planned.x() << ", " << planned.y() << ", " << planned.z()
         << "), scene " << scene.name << " has it at (" << at.x() << ", " << at.y() << ", "
         << at.z() << ") (a plan for another scene?)";
    r.fail(key + "object_pose", what.str());
  }
}

Pose readPose(const Reader& r, const json& j, const std::string& key) {
  std::array<Eigen::Vector3d, 2> v;
  const char* names[2] = {"xyz", "rpy"};
  for (int i = 0; i < 2; ++i) {
    const json& a = r.array(r.at(j, names[i], key + "."), key + "." + names[i]);
    if (a.size() != 3) r.fail(key + "." + names[i], "expected 3 numbers");
    for (int k = 0; k < 3; ++k) v[i][k] = r.number(a[k], key + "." + names[i]);
  }
  Pose p = Pose::Identity();
  p.linear() = (Eigen::AngleAxisd(v[1].z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(v[1].y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(v[1].x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  p.translation() = v[0];
  return p;
}

ViewAction readAction(const Reader& r, const json& j, const scene::Scene& scene,
                      const robot::RobotModel& robot, ArmId arm, std::size_t step) {
  const std::string key = "steps[" + std::to_string(step) + "]." + armName(arm) + ".";
  ViewAction a;
  a.arm = arm;
  a.step = step;
  a.object = r.object(r.at(j, "object", key), key + "object");
  const std::string kind = r.string(r.at(j, "action", key), key + "action");
  if (kind != "remove" && kind != "grasp")
    r.fail(key + "action", "expected remove or grasp, got " + kind);
  a.remove = kind == "remove";
  if (j.contains("blocking_set"))
    a.blocking_set = r.objects(j["blocking_set"], key + "blocking_set");
  if (j.contains("object_pose")) checkObjectPose(r, j["object_pose"], scene, a.object, key);
  if (!j.contains("trajectory")) return a;
  readTrajectory(r, j["trajectory"], robot.arms[arm], key + "trajectory.", a);
  a.grasp_t = r.number(r.at(j, "grasp_t", key), key + "grasp_t");
  if (j.contains("release_t")) a.release_t = r.number(j["release_t"], key + "release_t");
  a.close_t = j.contains("close_t") ? r.number(j["close_t"], key + "close_t") : a.grasp_t;
  if (j.contains("open_t"))
    a.open_t = r.number(j["open_t"], key + "open_t");
  else
    a.open_t = a.release_t;
  if (j.contains("place_pose") && !j["place_pose"].is_null())
    a.place_pose = readPose(r, j["place_pose"], key + "place_pose");
  return a;
}

task::GraphNode readNode(const Reader& r, const json& j, std::size_t index) {
  const std::string key = "graph.nodes[" + std::to_string(index) + "].";
  task::GraphNode n;
  n.object = r.object(r.at(j, "id", key), key + "id");
  n.is_target = j.value("is_target", false);
  if (j.contains("roots")) n.roots = r.objects(j["roots"], key + "roots");
  if (j.contains("parents")) n.parents = r.objects(j["parents"], key + "parents");
  if (j.contains("root_cost") && j["root_cost"].is_object())
    for (const auto& [name, cost] : j["root_cost"].items())
      n.root_cost[r.object(name, key + "root_cost")] =
          static_cast<int>(r.number(cost, key + "root_cost"));
  for (int a = 0; a < kNumArms; ++a) {
    const std::string arm = armName(a);
    if (j.contains("states") && j["states"].contains(arm))
      n.state[a] = robotState(r, j["states"][arm], key + "states." + arm);
    if (j.contains("blocking_sets") && j["blocking_sets"].contains(arm))
      n.blocking_set[a] = r.set(j["blocking_sets"][arm], key + "blocking_sets." + arm);
    if (j.contains("local_cost") && j["local_cost"].contains(arm))
      n.local_cost[a] = static_cast<int>(r.number(j["local_cost"][arm], key + "local_cost"));
    if (j.contains("null_reasons") && j["null_reasons"].contains(arm) &&
        j["null_reasons"][arm].is_string())
      n.null_reason[a] = j["null_reasons"][arm].get<std::string>();
  }
  return n;
}

}  // namespace

ViewPlan viewPlan(const json& j, const scene::Scene& scene, const robot::RobotModel& robot,
                  const std::string& where) {
  const Reader r(scene, where);
  if (!j.is_object())
    r.fail("(top level)", "expected an object, got " + std::string(j.type_name()));
  const std::string status = r.string(r.at(j, "status", ""), "status");
  ViewPlan out;
  out.graph.status = status == "solved" ? task::PlanStatus::Solved : task::PlanStatus::NoSolution;
  const json& steps = r.array(r.at(j, "steps", ""), "steps");
  for (std::size_t s = 0; s < steps.size(); ++s) {
    ViewStep step;
    task::Step graph_step;
    std::string label;
    for (int arm = 0; arm < kNumArms; ++arm) {
      const json& a = r.at(steps[s], armName(arm), "steps[" + std::to_string(s) + "].");
      label += arm ? ", " : "<";
      if (a.is_null()) {
        label += "-";
        continue;
      }
      ViewAction action = readAction(r, a, scene, robot, arm, s);
      label += (action.remove ? "remove " : "grasp ") + scene.objects[action.object].id;
      task::Action chosen;
      chosen.arm = arm;
      chosen.object = action.object;
      chosen.kind = action.remove ? planning::ActionKind::Remove : planning::ActionKind::Grasp;
      for (ObjectId o : action.blocking_set) chosen.blocking_set.set(static_cast<std::size_t>(o));
      graph_step.actions[arm] = chosen;
      step.action[arm] = static_cast<int>(out.actions.size());
      out.actions.push_back(std::move(action));
    }
    step.label = label + ">";
    step.start_t = steps[s].contains("start_t") ? r.number(steps[s]["start_t"], "start_t") : 0.0;
    step.duration =
        steps[s].contains("duration") ? r.number(steps[s]["duration"], "duration") : 0.0;
    out.steps.push_back(std::move(step));
    out.graph.steps.push_back(std::move(graph_step));
  }
  if (j.contains("graph") && j["graph"].contains("nodes")) {
    const json& nodes = r.array(j["graph"]["nodes"], "graph.nodes");
    for (std::size_t i = 0; i < nodes.size(); ++i)
      out.graph.graph.push_back(readNode(r, nodes[i], i));
  }
  if (j.contains("makespan")) out.makespan = r.number(j["makespan"], "makespan");
  for (const auto& a : out.actions)
    if (!a.t.empty()) out.makespan = std::max(out.makespan, a.t.back());
  return out;
}

ViewPlan readViewPlan(const std::string& path, const scene::Scene& scene,
                      const robot::RobotModel& robot) {
  std::ifstream in(path, std::ios::binary);
  DUET_THROW_UNLESS(in, path + ": cannot open the plan JSON");
  std::ostringstream text;
  text << in.rdbuf();
  json j;
  try {
    j = json::parse(text.str());
  } catch (const json::parse_error& e) {
    throw Error(path + ": expected a plan JSON, got a parse error at byte " +
                std::to_string(e.byte) + (e.byte >= text.str().size() ? " (truncated?)" : ""));
  }
  return viewPlan(j, scene, robot, path);
}

JointVector jointsAt(const ViewPlan& plan, const robot::RobotModel& robot, ArmId arm, double t) {
  JointVector q = robot.arms[arm].home;
  for (const auto& a : plan.actions) {
    if (a.arm != arm || a.t.empty() || t < a.t.front()) continue;
    if (t >= a.t.back()) {
      q = a.q.back();
      continue;
    }
    const auto it = std::upper_bound(a.t.begin(), a.t.end(), t);
    const std::size_t i = static_cast<std::size_t>(it - a.t.begin());
    const double u = (t - a.t[i - 1]) / (a.t[i] - a.t[i - 1]);
    return a.q[i - 1] + u * (a.q[i] - a.q[i - 1]);
  }
  return q;
}

bool handClosed(const ViewPlan& plan, ArmId arm, double t) {
  for (const auto& a : plan.actions)
    if (a.arm == arm && !a.t.empty() && t >= a.close_t && (!a.open_t || t < *a.open_t)) return true;
  return false;
}

ObjectState objectAt(const ViewPlan& plan, const robot::RobotModel& robot,
                     const scene::Scene& scene, ObjectId object, double t) {
  ObjectState out;
  out.pose = scene.objects.at(static_cast<std::size_t>(object)).pose;
  std::vector<const ViewAction*> on;  // the actions on it, in the order they grasp it
  for (const auto& a : plan.actions)
    if (a.object == object && !a.t.empty()) on.push_back(&a);
  std::stable_sort(on.begin(), on.end(), [](const ViewAction* x, const ViewAction* y) {
    return x->grasp_t < y->grasp_t;
  });
  for (const ViewAction* a : on) {
    if (t < a->grasp_t) break;
    if (a->release_t && t >= *a->release_t) {
      if (!a->place_pose) {
        out.visible = false;
        return out;
      }
      out.pose = *a->place_pose;
      continue;
    }
    const auto& arm = robot.arms[a->arm];
    const Pose tcp_T_object =
        robot::tcpPose(arm, jointsAt(plan, robot, a->arm, a->grasp_t)).inverse() * out.pose;
    out.pose = robot::tcpPose(arm, jointsAt(plan, robot, a->arm, t)) * tcp_T_object;
    return out;
  }
  return out;
}

std::vector<std::string> objectRoles(const ViewPlan* plan, const scene::Scene& scene) {
  std::vector<std::string> roles(scene.objects.size(), "untouched");
  if (plan)
    for (const auto& a : plan->actions)
      if (a.remove) roles[static_cast<std::size_t>(a.object)] = armName(a.arm);
  for (ObjectId target : scene.targets) roles[static_cast<std::size_t>(target)] = "target";
  return roles;
}

}  // namespace duet::view
