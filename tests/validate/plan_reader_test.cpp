#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "duet/core/error.hpp"
#include "duet/validate/validator.hpp"

namespace duet::validate {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parsePlanJson(text, "plan.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kPlan = R"({"status": "solved", "extra": 1, "steps": [
  {"R1": {"object": "T", "action": "grasp", "blocking_set": [], "grasp_t": 1.5,
          "trajectory": {"joint_names": ["a", "b"],
                         "points": [{"t": 0, "q": [0, 1]}, {"t": 1.5, "q": [0.5, 1]}]}},
   "R2": null, "duration": 1.5}]})";

TEST(PlanReader, ReadsTheContract) {
  const ReplayPlan p = parsePlanJson(kPlan);
  EXPECT_EQ(p.status, "solved");
  ASSERT_EQ(p.steps.size(), 1u);
  ASSERT_TRUE(p.steps[0].arms[0]);
  EXPECT_FALSE(p.steps[0].arms[1]);
  const ReplayAction& a = *p.steps[0].arms[0];
  EXPECT_EQ(a.object, "T");
  EXPECT_EQ(a.action, "grasp");
  EXPECT_DOUBLE_EQ(*a.grasp_t, 1.5);
  EXPECT_FALSE(a.release_t);
  ASSERT_TRUE(a.trajectory);
  EXPECT_EQ(a.trajectory->joint_names, (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(a.trajectory->t.size(), 2u);
  EXPECT_DOUBLE_EQ(a.trajectory->q[1][0], 0.5);
}

TEST(PlanReader, ReadsAPlacePose) {
  const std::string removal = R"({"status": "solved", "steps": [{"R2": null, "R1": {
      "object": "O", "action": "remove", "grasp_t": 1, "release_t": 1.5,
      "trajectory": {"joint_names": ["a"], "points": [{"t": 0, "q": [0]}, {"t": 2, "q": [1]}]},
      "place_pose": PLACE}}]})";
  const auto with = [&](const std::string& place) {
    std::string text = removal;
    return text.replace(text.find("PLACE"), 5, place);
  };
  const ReplayPlan p = parsePlanJson(with(R"({"xyz": [0.5, -0.2, 0.06], "rpy": [0, 0, 1.5]})"));
  const auto& place = p.steps[0].arms[0]->place_pose;
  ASSERT_TRUE(place);
  EXPECT_TRUE(place->translation().isApprox(Eigen::Vector3d(0.5, -0.2, 0.06)));
  EXPECT_NEAR(std::atan2((*place)(1, 0), (*place)(0, 0)), 1.5, 1e-12);
  EXPECT_NEAR((*place)(2, 2), 1.0, 1e-12);
  EXPECT_FALSE(parsePlanJson(with("null")).steps[0].arms[0]->place_pose);
  EXPECT_EQ(errorOf(with(R"({"xyz": [0.5, -0.2], "rpy": [0, 0, 0]})")),
            "plan.json: key 'steps[0].R1.place_pose.xyz': expected 3 numbers, got 2");
  EXPECT_EQ(errorOf(with(R"({"xyz": [0.5, -0.2, 0]})")),
            "plan.json: key 'steps[0].R1.place_pose.rpy': missing");
  EXPECT_EQ(errorOf(with("[1, 2, 3]")),
            "plan.json: key 'steps[0].R1.place_pose': expected an object, got an array");
}

TEST(PlanReader, FileOrText) {
  const std::string path = ::testing::TempDir() + "/duet_plan_reader_test.json";
  std::ofstream(path) << kPlan;
  EXPECT_EQ(readPlanJson(path).source, path);
  EXPECT_EQ(readPlanJson(std::string("  ") + kPlan).source, "<text>");
  EXPECT_THROW(readPlanJson(path + ".missing"), Error);
  std::remove(path.c_str());
}

TEST(PlanReader, BadInputNamesTheKey) {
  EXPECT_NE(errorOf("{").find("plan.json: not valid JSON"), std::string::npos);
  EXPECT_EQ(errorOf("[]"), "plan.json: key '(root)': expected an object, got an array");
  EXPECT_EQ(errorOf(R"({"steps": []})"), "plan.json: key 'status': missing");
  EXPECT_EQ(errorOf(R"({"status": "ok", "steps": []})"),
            "plan.json: key 'status': expected 'solved' or 'no_solution', got 'ok'");
  EXPECT_EQ(errorOf(R"({"status": "solved", "steps": {}})"),
            "plan.json: key 'steps': expected an array, got an object");
  EXPECT_EQ(errorOf(R"({"status": "solved", "steps": [{"R1": {"action": "grasp"}}]})"),
            "plan.json: key 'steps[0].R1.object': missing");
  EXPECT_EQ(
      errorOf(R"({"status": "solved", "steps": [{"R2": {"object": "T", "action": "take"}}]})"),
      "plan.json: key 'steps[0].R2.action': expected 'remove' or 'grasp', got 'take'");
  std::string bad_t = kPlan;
  bad_t.replace(bad_t.find("\"t\": 1.5"), 8, "\"t\": \"x\"");
  EXPECT_EQ(errorOf(bad_t),
            "plan.json: key 'steps[0].R1.trajectory.points[1].t': expected a number, got a string");
  std::string short_q = kPlan;
  short_q.replace(short_q.find("[0.5, 1]"), 8, "[0.5]");
  EXPECT_EQ(errorOf(short_q),
            "plan.json: key 'steps[0].R1.trajectory.points[1].q': expected 2 values (one per "
            "joint name), got 1");
  std::string no_grasp = kPlan;
  no_grasp.replace(no_grasp.find("\"grasp_t\": 1.5,"), 15, "");
  EXPECT_EQ(errorOf(no_grasp),
            "plan.json: key 'steps[0].R1.grasp_t': missing (required with a trajectory)");
  EXPECT_NE(errorOf(std::string(100000, '[')).find("nested deeper than"), std::string::npos);
}

}  // namespace
}  // namespace duet::validate
