#include "duet/io/plan_json.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "duet/core/error.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::io {
namespace {

using nlohmann::json;

const std::vector<std::string> kNames{"O1", "O2", "O3", "O4"};

ObjectSet setOf(std::initializer_list<ObjectId> ids) {
  ObjectSet s;
  for (ObjectId i : ids) s.set(static_cast<std::size_t>(i));
  return s;
}

task::Action act(ArmId arm, ObjectId o, planning::ActionKind kind, ObjectSet blocking = {}) {
  task::Action a;
  a.arm = arm;
  a.object = o;
  a.kind = kind;
  a.blocking_set = blocking;
  return a;
}

/// The paper's Fig. 1 shape: R1 removes O4, then R1 grasps O1 and R2 grasps O2.
task::Plan figure1() {
  task::Plan p;
  p.status = task::PlanStatus::Solved;
  task::Step s1, s2;
  s1.actions[0] = act(0, 3, planning::ActionKind::Remove);
  s2.actions[0] = act(0, 0, planning::ActionKind::Grasp, setOf({3}));
  s2.actions[1] = act(1, 1, planning::ActionKind::Grasp, setOf({3}));
  p.steps = {s1, s2};
  task::GraphNode n;
  n.object = 0;
  n.is_target = true;
  n.roots = {0};
  n.root_cost[0] = 1;
  n.local_cost = {0, 1};
  n.state = {task::RobotState::Blocked, task::RobotState::Null};
  n.blocking_set = {setOf({3}), setOf({2})};
  n.null_reason = {"", "loop via O3"};
  task::GraphNode leaf;
  leaf.object = 3;
  leaf.roots = {0, 1};
  leaf.state = {task::RobotState::Free, task::RobotState::Free};
  leaf.parents = {0, 1};
  p.graph = {n, leaf};
  p.stats[0] = {3, 5, 0.25, 100};
  p.stats[1] = {2, 2, 0.5, 40};
  return p;
}

TEST(PlanJson, AbstractContract) {
  const json j = planToJson(figure1(), nullptr, kNames, nullptr);
  EXPECT_EQ(j["status"], "solved");
  EXPECT_FALSE(j.contains("reason"));
  ASSERT_EQ(j["steps"].size(), 2u);
  EXPECT_TRUE(j["steps"][0]["R2"].is_null());
  EXPECT_EQ(j["steps"][0]["R1"],
            json({{"object", "O4"}, {"action", "remove"}, {"blocking_set", json::array()}}));
  EXPECT_EQ(j["steps"][1]["R1"]["action"], "grasp");
  EXPECT_EQ(j["steps"][1]["R2"]["object"], "O2");
  EXPECT_EQ(j["steps"][1]["R2"]["blocking_set"], json({"O4"}));
  EXPECT_FALSE(j["steps"][1]["R1"].contains("trajectory"));
  EXPECT_FALSE(j["steps"][1].contains("duration"));

  const json& node = j["graph"]["nodes"][0];
  EXPECT_EQ(node["id"], "O1");
  EXPECT_EQ(node["roots"], json({"O1"}));
  EXPECT_EQ(node["root_cost"], json({{"O1", 1}}));
  EXPECT_EQ(node["local_cost"], json({{"R1", 0}, {"R2", 1}}));
  EXPECT_EQ(node["states"], json({{"R1", "Blocked"}, {"R2", "Null"}}));
  EXPECT_EQ(node["blocking_sets"], json({{"R1", {"O4"}}, {"R2", {"O3"}}}));
  EXPECT_EQ(node["null_reasons"]["R2"], "loop via O3");
  EXPECT_EQ(node["parents"], json::array());
  EXPECT_EQ(j["graph"]["nodes"][1]["parents"], json({"O1", "O2"}));
  EXPECT_EQ(j["graph"]["nodes"][1]["states"]["R2"], "Free");

  const json& stats = j["stats"];
  EXPECT_EQ(stats["R1"]["queries"], 3);
  EXPECT_EQ(stats["R1"]["paths_computed"], 5);
  EXPECT_DOUBLE_EQ(stats["R1"]["total_time_s"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(stats["R1"]["average_time_s"].get<double>(), 0.05);
  EXPECT_EQ(stats["R2"]["collision_checks"], 40);
  EXPECT_EQ(stats["removals"], 1);
  EXPECT_EQ(stats["steps"], 2);
  EXPECT_FALSE(stats.contains("makespan"));
}

TEST(PlanJson, NoSolution) {
  task::Plan p = figure1();
  p.status = task::PlanStatus::NoSolution;
  p.reason = "target O2: every path is a loop";
  const json j = planToJson(p, nullptr, kNames, nullptr);
  EXPECT_EQ(j["status"], "no_solution");
  EXPECT_EQ(j["reason"], "target O2: every path is a loop");
  EXPECT_EQ(j["steps"], json::array());
  EXPECT_EQ(j["stats"]["steps"], 0);
  EXPECT_EQ(j["graph"]["nodes"].size(), 2u);
}

execution::TimedPlan timedFigure1() {
  execution::TimedPlan tp;
  auto traj = [](double t0, std::optional<double> release) {
    execution::TimedTrajectory t;
    t.joint_names = {"R1_a", "R1_b"};
    JointVector q(2);
    q << 0.1, -0.2;
    t.points.push_back({t0, q});
    q << 0.30000000000000004, 1.0 / 3.0;
    t.points.push_back({t0 + 0.1, q});
    t.points.push_back({t0 + 0.1 + 1e-8, q});  // collapses at 1e-6 s resolution: dropped
    t.grasp_t = t0 + 0.1;
    t.release_t = release;
    return t;
  };
  execution::TimedStep s1;
  s1.start_t = 0.0;
  s1.duration = 0.1;
  s1.trajectories[0] = traj(0.0, 0.1);
  execution::TimedStep s2;
  s2.start_t = 0.1;
  s2.duration = 0.1;
  s2.coordination = execution::Coordination::Delayed;
  s2.note = "R2 waits";
  s2.trajectories[0] = traj(0.1, std::nullopt);
  s2.trajectories[1] = traj(0.1, std::nullopt);
  s2.trajectories[1]->joint_names.clear();  // filled from the robot
  tp.steps = {s1, s2};
  tp.makespan = 0.2;
  return tp;
}

TEST(PlanJson, TimedContractAndExtras) {
  const task::Plan plan = figure1();
  const execution::TimedPlan tp = timedFigure1();
  robot::RobotModel robot;
  for (int a = 0; a < kNumArms; ++a)
    for (const char* n : {"_x", "_y"}) {
      robot::ArmJoint j;
      j.name = armName(a) + n;
      robot.arms[a].joints.push_back(j);
    }
  const json j = planToJson(plan, &tp, kNames, &robot);
  const json& r1 = j["steps"][0]["R1"];
  EXPECT_EQ(r1["trajectory"]["joint_names"], json({"R1_a", "R1_b"}));
  ASSERT_EQ(r1["trajectory"]["points"].size(), 2u);
  EXPECT_EQ(r1["trajectory"]["points"][1]["q"], json({0.3, 0.333333}));
  EXPECT_EQ(r1["trajectory"]["points"][1]["t"], 0.1);
  EXPECT_EQ(r1["grasp_t"], 0.1);
  EXPECT_EQ(r1["release_t"], 0.1);
  EXPECT_FALSE(j["steps"][1]["R1"].contains("release_t"));  // a target stays in the hand
  EXPECT_EQ(j["steps"][1]["R2"]["trajectory"]["joint_names"], json({"R2_x", "R2_y"}));
  EXPECT_EQ(j["steps"][1]["coordination"], "delayed");
  EXPECT_EQ(j["steps"][1]["note"], "R2 waits");
  EXPECT_EQ(j["steps"][0]["coordination"], "single");
  EXPECT_EQ(j["steps"][1]["start_t"], 0.1);
  EXPECT_EQ(j["steps"][1]["duration"], 0.1);
  EXPECT_EQ(j["makespan"], 0.2);
  EXPECT_EQ(j["stats"]["makespan"], 0.2);
  // Contract keys survive beside the extras.
  EXPECT_EQ(j["steps"][1]["R1"]["object"], "O1");
  EXPECT_EQ(j["steps"][1]["R1"]["blocking_set"], json({"O4"}));

  PlanJsonOptions fixed;
  fixed.include_wall_times = false;
  const std::string a = planToJson(plan, &tp, kNames, &robot, fixed).dump(2);
  const std::string b = planToJson(plan, &tp, kNames, &robot, fixed).dump(2);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find("total_time_s"), std::string::npos);
}

TEST(PlanJson, MismatchesAreErrors) {
  const task::Plan plan = figure1();
  EXPECT_THROW(planToJson(plan, nullptr, {"O1", "O2"}, nullptr), Error);  // O4 has no name
  execution::TimedPlan tp = timedFigure1();
  tp.steps.pop_back();
  EXPECT_THROW(planToJson(plan, &tp, kNames, nullptr), Error);
}

TEST(PlanJson, PosesAtGraspAndReleaseAndJointVelocities) {
  const robot::RobotModel robot = loadRobot("dual_ur5");
  const robot::ArmModel& arm = robot.arms[0];
  auto path = std::make_shared<planning::ActionPath>();
  path->waypoints = {arm.home, arm.drop, arm.home};
  path->grasp_index = 1;
  path->release_index = 2;
  path->tcp_T_object = Pose::Identity();
  path->tcp_T_object.translation() << 0.1, 0.0, 0.0;
  path->tcp_T_object.linear() =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  task::Plan plan;
  plan.status = task::PlanStatus::Solved;
  task::Step step;
  step.actions[0] = task::Action{0, 0, planning::ActionKind::Remove, {}, path};
  plan.steps = {step};
  execution::TimedPlan tp;
  execution::TimedStep ts;
  execution::TimedTrajectory traj;
  JointVector qd = JointVector::Zero(6);
  qd[0] = 0.5;
  traj.points = {{0.0, arm.home, JointVector::Zero(6)}, {1.0, arm.drop, qd}};
  traj.grasp_t = 1.0;
  traj.release_t = 1.0;
  ts.trajectories[0] = traj;
  tp.steps = {ts};
  const json j = planToJson(plan, &tp, {"O1"}, &robot);
  const json& a = j["steps"][0]["R1"];
  const Pose tcp = robot::tcpPose(arm, arm.drop);  // the grasp waypoint
  const Pose object = tcp * path->tcp_T_object;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a["tcp_at_grasp"]["xyz"][k].get<double>(), tcp.translation()[k], 1e-6);
    EXPECT_NEAR(a["object_pose"]["xyz"][k].get<double>(), object.translation()[k], 1e-6);
    EXPECT_NEAR(a["tcp_at_release"]["xyz"][k].get<double>(),
                robot::tcpPose(arm, arm.home).translation()[k], 1e-6);
  }
  // object <- TCP is the inverse of TCP <- object: a quarter turn back about z, then -0.1 on y.
  EXPECT_EQ(a["grasp"]["xyz"], json({0.0, 0.1, 0.0}));
  EXPECT_EQ(a["grasp"]["rpy"], json({0.0, 0.0, -1.570796}));
  EXPECT_EQ(a["trajectory"]["points"][1]["qd"], json({0.5, 0.0, 0.0, 0.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace duet::io
