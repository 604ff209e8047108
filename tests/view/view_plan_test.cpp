#include "duet/view/view_plan.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "duet/core/error.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/io/scene_io.hpp"
#include "duet/robot/kinematics.hpp"
#include "view/fixtures.hpp"

namespace duet::view {
namespace {

using nlohmann::json;

class ViewPlanTest : public ::testing::Test {
 protected:
  scene::Scene scene = io::parseScene(fixtures::kSmallScene, "small.yaml");
  robot::RobotModel robot = io::loadRobot("dual_ur5");

  /// R1 removes B1: from home at t = 1 to `far` at t = 3 (grasp at 2), released at 3.
  json plan() const {
    const JointVector& home = robot.arms[0].home;
    json q0 = json::array(), q1 = json::array();
    for (int k = 0; k < 6; ++k) {
      q0.push_back(home[k]);
      q1.push_back(home[k] + (k == 0 ? 0.4 : 0.0));
    }
    json q_mid = q0;
    q_mid[0] = home[0] + 0.2;
    json action = {
        {"object", "B1"},
        {"action", "remove"},
        {"blocking_set", json::array()},
        {"trajectory",
         {{"joint_names", json::array()},
          {"points",
           {{{"t", 1.0}, {"q", q0}}, {{"t", 2.0}, {"q", q_mid}}, {{"t", 3.0}, {"q", q1}}}}}},
        {"grasp_t", 2.0},
        {"release_t", 3.0}};
    return {{"status", "solved"},
            {"steps", {{{"R1", action}, {"R2", nullptr}, {"start_t", 0.0}, {"duration", 3.0}}}},
            {"graph", {{"nodes", json::array()}}}};
  }
};

TEST_F(ViewPlanTest, JointsAreLinearBetweenPointsAndHomeOutside) {
  const ViewPlan p = viewPlan(plan(), scene, robot, "plan.json");
  ASSERT_EQ(p.steps.size(), 1u);
  EXPECT_EQ(p.steps[0].label, "<remove B1, ->");
  EXPECT_DOUBLE_EQ(p.makespan, 3.0);
  const double home = robot.arms[0].home[0];
  EXPECT_DOUBLE_EQ(jointsAt(p, robot, 0, 0.5)[0], home);
  EXPECT_NEAR(jointsAt(p, robot, 0, 1.5)[0], home + 0.1, 1e-12);
  EXPECT_NEAR(jointsAt(p, robot, 0, 5.0)[0], home + 0.4, 1e-12);
  EXPECT_EQ(jointsAt(p, robot, 1, 1.5), robot.arms[1].home);
}

TEST_F(ViewPlanTest, ACarriedObjectMovesWithTheTcpAndVanishesAtRelease) {
  const ViewPlan p = viewPlan(plan(), scene, robot, "plan.json");
  const Pose rest = scene.objects[0].pose;
  EXPECT_TRUE(objectAt(p, robot, scene, 0, 1.9).pose.isApprox(rest));
  const Pose tcp_grasp = robot::tcpPose(robot.arms[0], jointsAt(p, robot, 0, 2.0));
  const Pose tcp_later = robot::tcpPose(robot.arms[0], jointsAt(p, robot, 0, 2.5));
  const ObjectState carried = objectAt(p, robot, scene, 0, 2.5);
  EXPECT_TRUE(carried.visible);
  EXPECT_TRUE(carried.pose.isApprox(tcp_later * tcp_grasp.inverse() * rest, 1e-9));
  EXPECT_FALSE(objectAt(p, robot, scene, 0, 3.0).visible);
  EXPECT_EQ(objectRoles(&p, scene), (std::vector<std::string>{"R1", "target"}));
}

TEST_F(ViewPlanTest, APlanForAnotherSceneIsOneLine) {
  json j = plan();
  j["steps"][0]["R1"]["object"] = "Z9";
  try {
    viewPlan(j, scene, robot, "plan.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(),
                 "plan.json: steps[0].R1.object: object Z9 is not in scene small (a plan for "
                 "another scene?)");
  }
}

TEST_F(ViewPlanTest, ATruncatedFileIsOneLine) {
  const auto path = std::filesystem::temp_directory_path() / "duet_view_truncated.json";
  std::ofstream(path) << plan().dump().substr(0, 40);
  try {
    readViewPlan(path.string(), scene, robot);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("expected a plan JSON, got a parse error at byte"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("(truncated?)"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace duet::view
