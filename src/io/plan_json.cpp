#include "duet/io/plan_json.hpp"

#include <cmath>

#include "duet/core/error.hpp"
#include "duet/execution/timing.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::io {
namespace {

using nlohmann::json;

class Writer {
 public:
  Writer(const std::vector<std::string>& names, const robot::RobotModel* robot,
         const PlanJsonOptions& options)
      : names_(names), robot_(robot), options_(options) {}

  const std::string& name(ObjectId o) const {
    DUET_THROW_UNLESS(o >= 0 && static_cast<std::size_t>(o) < names_.size(),
                      "planToJson: object " + std::to_string(o) + " has no name (" +
                          std::to_string(names_.size()) + " names given)");
    return names_[static_cast<std::size_t>(o)];
  }
  json nameList(const ObjectSet& set) const {
    json out = json::array();
    for (ObjectId o : members(set)) out.push_back(name(o));
    return out;
  }
  json nameList(const std::vector<ObjectId>& ids) const {
    json out = json::array();
    for (ObjectId o : ids) out.push_back(name(o));
    return out;
  }
  double round(double v) const {
    if (options_.decimals < 0) return v;
    const double scale = std::pow(10.0, options_.decimals);
    const double out = std::round(v * scale) / scale;
    return out == 0.0 ? 0.0 : out;  // no "-0.0"
  }

  json vector(const JointVector& v) const {
    json out = json::array();
    for (Eigen::Index k = 0; k < v.size(); ++k) out.push_back(round(v[k]));
    return out;
  }

  /// {"xyz": [x, y, z], "rpy": [roll, pitch, yaw]}, R = Rz(yaw) Ry(pitch) Rx(roll), as in the
  /// scene file.
  json pose(const Pose& p) const {
    const Eigen::Matrix3d r = p.linear();
    const double cos_pitch = std::hypot(r(0, 0), r(1, 0));
    const double pitch = std::atan2(-r(2, 0), cos_pitch);
    const bool locked = cos_pitch < 1e-12;
    const double roll = locked ? 0.0 : std::atan2(r(2, 1), r(2, 2));
    const double yaw = locked ? std::atan2(-r(0, 1), r(1, 1)) : std::atan2(r(1, 0), r(0, 0));
    const Eigen::Vector3d t = p.translation();
    return {{"xyz", {round(t.x()), round(t.y()), round(t.z())}},
            {"rpy", {round(roll), round(pitch), round(yaw)}}};
  }

  /// Where things are at the grasp and the release, from the path's own waypoints.
  void addPoses(json& out, const task::Action& a) const {
    if (!robot_ || !a.path || a.path->grasp_index >= a.path->waypoints.size()) return;
    const planning::ActionPath& path = *a.path;
    const robot::ArmModel& arm = robot_->arms[a.arm];
    const Pose tcp_grasp = robot::tcpPose(arm, path.waypoints[path.grasp_index]);
    out["tcp_at_grasp"] = pose(tcp_grasp);
    out["object_pose"] = pose(tcp_grasp * path.tcp_T_object);
    out["grasp"] = pose(path.tcp_T_object.inverse());
    if (path.release_index < path.waypoints.size())
      out["tcp_at_release"] = pose(robot::tcpPose(arm, path.waypoints[path.release_index]));
    if (path.place_pose) out["place_pose"] = pose(*path.place_pose);
  }

  json trajectory(const execution::TimedTrajectory& traj, ArmId arm) const {
    json names = json::array();
    if (!traj.joint_names.empty()) {
      for (const auto& n : traj.joint_names) names.push_back(n);
    } else if (robot_) {
      for (const auto& j : robot_->arms[arm].joints) names.push_back(j.name);
    }
    json points = json::array();
    double last_t = -1.0;
    for (const auto& p : traj.points) {
      const double t = round(p.t);
      if (!points.empty() && t <= last_t) continue;
      json point = {{"t", t}, {"q", vector(p.q)}};
      if (p.qd.size() == p.q.size()) point["qd"] = vector(p.qd);
      points.push_back(std::move(point));
      last_t = t;
    }
    return {{"joint_names", std::move(names)}, {"points", std::move(points)}};
  }

  json action(const task::Action& a, const execution::TimedTrajectory* traj) const {
    json out = {{"object", name(a.object)},
                {"action", a.kind == planning::ActionKind::Remove ? "remove" : "grasp"},
                {"blocking_set", nameList(a.blocking_set)}};
    if (traj) {
      out["trajectory"] = trajectory(*traj, a.arm);
      out["grasp_t"] = round(traj->grasp_t);
      if (traj->release_t) out["release_t"] = round(*traj->release_t);
      // The hand is open but from close_t to open_t (formats.md): it closes on the object at the
      // grasp and opens at the release; a held target keeps it closed.
      out["close_t"] = round(traj->grasp_t);
      if (traj->release_t) out["open_t"] = round(*traj->release_t);
    }
    addPoses(out, a);
    return out;
  }

  json node(const task::GraphNode& n) const {
    json root_cost = json::object();
    for (const auto& [root, cost] : n.root_cost) root_cost[name(root)] = cost;
    json local = json::object(), states = json::object(), sets = json::object(),
         reasons = json::object();
    for (int a = 0; a < kNumArms; ++a) {
      local[armName(a)] = n.local_cost[a];
      states[armName(a)] = robotStateName(n.state[a]);
      sets[armName(a)] = nameList(n.blocking_set[a]);
      reasons[armName(a)] = n.null_reason[a];
    }
    return {{"id", name(n.object)},
            {"is_target", n.is_target},
            {"roots", nameList(n.roots)},
            {"root_cost", std::move(root_cost)},
            {"local_cost", std::move(local)},
            {"states", std::move(states)},
            {"blocking_sets", std::move(sets)},
            {"null_reasons", std::move(reasons)},
            {"parents", nameList(n.parents)}};
  }

 private:
  const std::vector<std::string>& names_;
  const robot::RobotModel* robot_;
  const PlanJsonOptions& options_;
};

}  // namespace

const char* robotStateName(task::RobotState state) {
  switch (state) {
    case task::RobotState::Empty:
      return "Empty";
    case task::RobotState::Null:
      return "Null";
    case task::RobotState::Free:
      return "Free";
    case task::RobotState::Blocked:
      return "Blocked";
  }
  return "Empty";
}

nlohmann::json planToJson(const task::Plan& plan, const execution::TimedPlan* timed,
                          const std::vector<std::string>& object_names,
                          const robot::RobotModel* robot) {
  return planToJson(plan, timed, object_names, robot, PlanJsonOptions{});
}

nlohmann::json planToJson(const task::Plan& plan, const execution::TimedPlan* timed,
                          const std::vector<std::string>& object_names,
                          const robot::RobotModel* robot, const PlanJsonOptions& options) {
  const Writer w(object_names, robot, options);
  const bool solved = plan.status == task::PlanStatus::Solved;
  json out;
  out["status"] = solved ? "solved" : "no_solution";
  if (!solved) {
    out["reason"] = plan.reason;
    out["proven"] = plan.proven;
  }
  if (timed && solved)
    DUET_THROW_UNLESS(timed->steps.size() == plan.steps.size(),
                      "planToJson: the timed plan has " + std::to_string(timed->steps.size()) +
                          " steps, the plan " + std::to_string(plan.steps.size()));
  json steps = json::array();
  int removals = 0;
  if (solved) {
    for (std::size_t s = 0; s < plan.steps.size(); ++s) {
      const execution::TimedStep* ts = timed ? &timed->steps[s] : nullptr;
      json step = json::object();
      for (int a = 0; a < kNumArms; ++a) {
        const auto& act = plan.steps[s].actions[a];
        if (!act) {
          step[armName(a)] = nullptr;
          continue;
        }
        if (act->kind == planning::ActionKind::Remove) ++removals;
        const execution::TimedTrajectory* traj =
            ts && ts->trajectories[a] ? &*ts->trajectories[a] : nullptr;
        step[armName(a)] = w.action(*act, traj);
      }
      if (ts) {
        step["start_t"] = w.round(ts->start_t);
        step["duration"] = w.round(ts->duration);
        step["coordination"] = execution::coordinationName(ts->coordination);
        step["note"] = ts->note;
      }
      steps.push_back(std::move(step));
    }
  }
  out["steps"] = std::move(steps);

  json nodes = json::array();
  for (const auto& n : plan.graph) nodes.push_back(w.node(n));
  out["graph"] = {{"nodes", std::move(nodes)}};

  json stats = json::object();
  for (int a = 0; a < kNumArms; ++a) {
    const task::ArmStats& st = plan.stats[a];
    json arm = {{"queries", st.queries},
                {"paths_computed", st.paths_computed},
                {"collision_checks", st.collision_checks}};
    if (options.include_wall_times) {
      arm["total_time_s"] = st.total_time_s;
      arm["average_time_s"] = st.paths_computed ? st.total_time_s / st.paths_computed : 0.0;
    }
    stats[armName(a)] = std::move(arm);
  }
  stats["removals"] = removals;
  int relocations = 0;
  for (const auto& step : plan.steps)
    for (const auto& a : step.actions)
      if (a && a->path && a->path->place_pose) ++relocations;
  if (relocations > 0) stats["relocations"] = relocations;
  stats["steps"] = solved ? plan.steps.size() : 0;
  stats["search"] = plan.search;
  stats["expansions"] = plan.expansions;
  if (options.include_wall_times) stats["planning_time_s"] = plan.planning_time_s;
  if (timed && solved) {
    stats["makespan"] = w.round(timed->makespan);
    out["makespan"] = w.round(timed->makespan);
  }
  out["stats"] = std::move(stats);
  return out;
}

}  // namespace duet::io
