#include "duet/validate/validator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>

#include "duet/core/error.hpp"
#include "validate/toy_cell.hpp"

namespace duet::validate {
namespace {

using nlohmann::json;
using testing::cylinder;
using testing::toyRobot;
using testing::toyScene;

/// A trajectory moving linearly from `from` to `to` (two joints) between t0 and t1, sampled
/// every 0.1 s.
json linear(const std::string& arm, double t0, double t1, std::array<double, 2> from,
            std::array<double, 2> to) {
  json points = json::array();
  const int n = std::max(1, static_cast<int>(std::round((t1 - t0) / 0.1)));
  for (int k = 0; k <= n; ++k) {
    const double u = static_cast<double>(k) / n;
    points.push_back({{"t", t0 + u * (t1 - t0)},
                      {"q", {from[0] + u * (to[0] - from[0]), from[1] + u * (to[1] - from[1])}}});
  }
  return {{"joint_names", {arm + "_joint0", arm + "_joint1"}}, {"points", points}};
}

json concat(json a, const json& b) {
  for (std::size_t k = 1; k < b["points"].size(); ++k) a["points"].push_back(b["points"][k]);
  return a;
}

/// R1 grasps T (pi/2 -> 0 in 2 s); R2 removes O (-pi/2 -> 0 in 2 s, back in 2 s): valid.
json validPlan() {
  json r1 = {{"object", "T"},
             {"action", "grasp"},
             {"grasp_t", 2.0},
             {"trajectory", linear("R1", 0, 2, {M_PI / 2, 0}, {0, 0})}};
  json r2 = {{"object", "O"},
             {"action", "remove"},
             {"grasp_t", 2.0},
             {"release_t", 4.0},
             {"trajectory", concat(linear("R2", 0, 2, {-M_PI / 2, 0}, {0, 0}),
                                   linear("R2", 2, 4, {0, 0}, {-M_PI / 2, 0}))}};
  return {{"status", "solved"}, {"steps", {{{"R1", r1}, {"R2", r2}}}}};
}

ValidationResult run(const scene::Scene& scene, const json& plan) {
  return validatePlan(toyRobot(), scene, parsePlanJson(plan.dump(), "plan.json"));
}

TEST(Validator, PassesAHandMadeValidPlan) {
  const ValidationResult r = run(toyScene(), validPlan());
  EXPECT_TRUE(r.valid) << r.first_violation;
  EXPECT_GT(r.samples_checked, 800u);  // no body point moving 2 mm between samples, over 4 s
  EXPECT_NEAR(r.duration, 4.0, 1e-12);
  EXPECT_GT(r.pair_checks, 0u);
}

TEST(Validator, ArmThroughAnObject) {
  scene::Scene scene = toyScene();
  // In R1's sweep, 0.495 m from its base at 45 degrees: the forearm capsule (r 0.03, grown by
  // the 1 mm sweep allowance) touches the cylinder (r 0.03) when the arm is within
  // asin(0.061 / 0.495) of 45 degrees: from t = 0.8427 s (0.8453 s at true size).
  scene.objects.push_back(cylinder("O2", 0.35, 0.85));
  const ValidationResult r = run(scene, validPlan());
  ASSERT_FALSE(r.valid);
  ASSERT_TRUE(r.violation_t);
  EXPECT_GE(*r.violation_t, 0.8426);
  EXPECT_LE(*r.violation_t, 0.8453);
  EXPECT_NE(r.first_violation.find("step 1: R1 body 'R1_fore/0' hits object 'O2'"),
            std::string::npos)
      << r.first_violation;
}

TEST(Validator, RemovedObjectIsGoneAfterItsRelease) {
  // R1 first removes O2 (at its TCP's reach at 45 degrees: grasped at t = 1 s, carried home,
  // released at t = 2 s), then grasps T (t = 4 s) and carries it home through O2's place.
  scene::Scene scene = toyScene();
  scene.objects.push_back(
      cylinder("O2", 0.76 * std::cos(M_PI / 4), 0.5 + 0.76 * std::sin(M_PI / 4)));
  json plan = validPlan();
  json removal = {{"object", "O2"},
                  {"action", "remove"},
                  {"grasp_t", 1.0},
                  {"release_t", 2.0},
                  {"trajectory", concat(linear("R1", 0, 1, {M_PI / 2, 0}, {M_PI / 4, 0}),
                                        linear("R1", 1, 2, {M_PI / 4, 0}, {M_PI / 2, 0}))}};
  json grasp = {{"object", "T"},
                {"action", "grasp"},
                {"grasp_t", 4.0},
                {"trajectory", concat(linear("R1", 2, 4, {M_PI / 2, 0}, {0, 0}),
                                      linear("R1", 4, 6, {0, 0}, {M_PI / 2, 0}))}};
  plan["steps"] = {{{"R1", removal}, {"R2", nullptr}}, {{"R1", grasp}, {"R2", nullptr}}};
  scene.objects.erase(scene.objects.begin() + 1);  // no O (R2's object) in this scene
  ValidationResult r = run(scene, plan);
  EXPECT_TRUE(r.valid) << r.first_violation;
  // Without the removal, T is carried through O2.
  for (auto& p : grasp["trajectory"]["points"]) p["t"] = p["t"].get<double>() - 2.0;
  grasp["grasp_t"] = 2.0;
  plan["steps"] = {{{"R1", grasp}, {"R2", nullptr}}};
  r = run(scene, plan);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("carried object 'T' hits object 'O2'"), std::string::npos)
      << r.first_violation;
}

/// R2's TCP at q (toy cell: base at (0, -0.5), links 0.4 and 0.3 + 0.06 to the TCP).
std::array<double, 2> r2Tcp(double q0, double q1) {
  return {0.4 * std::cos(q0) + 0.36 * std::cos(q0 + q1),
          -0.5 + 0.4 * std::sin(q0) + 0.36 * std::sin(q0 + q1)};
}

/// validPlan with R2 relocating O: grasped at q = (0, 0) at t = 2, carried to q = (-0.3, 0.8),
/// set down there at t = 4 (place_pose: where the hand holds it, turned 0.5 rad about z), home
/// at t = 6.
json relocatedPlan() {
  json plan = validPlan();
  json& r2 = plan["steps"][0]["R2"];
  r2["trajectory"] = concat(
      concat(linear("R2", 0, 2, {-M_PI / 2, 0}, {0, 0}), linear("R2", 2, 4, {0, 0}, {-0.3, 0.8})),
      linear("R2", 4, 6, {-0.3, 0.8}, {-M_PI / 2, 0}));
  const auto at = r2Tcp(-0.3, 0.8);
  r2["place_pose"] = {{"xyz", {at[0], at[1], 0.204}}, {"rpy", {0, 0, 0.5}}};
  return plan;
}

/// A second step in which R2 swings its stretched arm from home to q0 = 0.3 and back (4 s).
json withSweep(json plan) {
  json sweep = {{"object", "O2"},
                {"action", "remove"},
                {"grasp_t", 8.0},
                {"release_t", 10.0},
                {"trajectory", concat(linear("R2", 6, 8, {-M_PI / 2, 0}, {0.3, 0}),
                                      linear("R2", 8, 10, {0.3, 0}, {-M_PI / 2, 0}))}};
  plan["steps"].push_back({{"R1", nullptr}, {"R2", sweep}});
  return plan;
}

TEST(Validator, RelocatedObjectStandsAtItsPlace) {
  EXPECT_TRUE(run(toyScene(), relocatedPlan()).valid)
      << run(toyScene(), relocatedPlan()).first_violation;
  // R2's stretched hand then passes where O stands (0.70 m from its base): a dropped O is gone,
  // a placed one is hit. O2, the sweep's own object, stands at its TCP at q0 = 0.3.
  scene::Scene scene = toyScene();
  const auto o2 = r2Tcp(0.3, 0);
  scene.objects.push_back(cylinder("O2", o2[0], o2[1]));
  json dropped = withSweep(validPlan());
  dropped["steps"][0]["R2"] = relocatedPlan()["steps"][0]["R2"];
  dropped["steps"][0]["R2"].erase("place_pose");
  ValidationResult r = run(scene, dropped);
  EXPECT_TRUE(r.valid) << r.first_violation;
  r = run(scene, withSweep(relocatedPlan()));
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("step 2: R2 body 'R2_hand/0' hits object 'O'"),
            std::string::npos)
      << r.first_violation;
}

TEST(Validator, RelocatedObjectIsGraspedAgainWhereItStands) {
  // A second removal of O by R2: from its place (q = (-0.3, 0.8)) it is valid; at q =
  // (-0.3, 0.7) the TCP is 3.6 cm off the object.
  json again = {{"object", "O"},
                {"action", "remove"},
                {"grasp_t", 8.0},
                {"release_t", 10.0},
                {"trajectory", concat(linear("R2", 6, 8, {-M_PI / 2, 0}, {-0.3, 0.8}),
                                      linear("R2", 8, 10, {-0.3, 0.8}, {-M_PI / 2, 0}))}};
  json plan = relocatedPlan();
  plan["steps"].push_back({{"R1", nullptr}, {"R2", again}});
  ValidationResult r = run(toyScene(), plan);
  EXPECT_TRUE(r.valid) << r.first_violation;
  again["trajectory"] = concat(linear("R2", 6, 8, {-M_PI / 2, 0}, {-0.3, 0.7}),
                               linear("R2", 8, 10, {-0.3, 0.7}, {-M_PI / 2, 0}));
  plan["steps"][1]["R2"] = again;
  r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("t=8.000 s: step 2: R2 grasps 'O' with its TCP"),
            std::string::npos)
      << r.first_violation;
  // Grasped before it is set down: rejected.
  again["grasp_t"] = 3.0;
  plan["steps"][1]["R2"] = again;
  r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("before step 1 by R2 sets it down"), std::string::npos)
      << r.first_violation;
  // A dropped object cannot be acted on again (grasped where it stood).
  again["grasp_t"] = 8.0;
  again["trajectory"] = concat(linear("R2", 6, 8, {-M_PI / 2, 0}, {0, 0}),
                               linear("R2", 8, 10, {0, 0}, {-M_PI / 2, 0}));
  plan = validPlan();
  plan["steps"].push_back({{"R1", nullptr}, {"R2", again}});
  r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("acts on 'O' again"), std::string::npos) << r.first_violation;
}

TEST(Validator, PlacementRules) {
  struct Case {
    const char* what;
    std::function<void(json&, scene::Scene&)> mutate;
    const char* message;
  };
  const std::vector<Case> cases = {
      {"moved 5 mm",
       [](json& p, scene::Scene&) {
         p["place_pose"]["xyz"][0] = p["place_pose"]["xyz"][0].get<double>() + 0.005;
       },
       "t=4.000 s: step 1: R2 lets 'O' go 5.0 mm and 0.000 rad from its place_pose (P6"},
      {"tilted", [](json& p, scene::Scene&) { p["place_pose"]["rpy"][1] = 0.2; },
       "t=4.000 s: step 1: R2 sets 'O' down tilted 0.200 rad from how it stood (P2"},
      {"raised", [](json& p, scene::Scene&) { p["place_pose"]["xyz"][2] = 0.214; },
       "sets 'O' down with its lowest point at z=14.0 mm (P3"},
      {"outside the regions",
       [](json&, scene::Scene& s) {
         s.place_regions = {{0.9, 1.2, -1.0, 1.0, 0}};
       },
       "sets 'O' down outside every place region (P4"},
      {"off the table", [](json& p, scene::Scene&) { p["place_pose"]["xyz"][0] = 0.21; },
       "sets 'O' down off the table (P4"},
      {"into a standing object",  // a post 6 cm beyond the place along the hand, the place
                                  // moved 3 cm to it
       [](json& p, scene::Scene& s) {
         const auto at = r2Tcp(-0.3, 0.8);
         const double c = std::cos(0.5), sn = std::sin(0.5);
         s.fixed.push_back(cylinder("post", at[0] + 0.06 * c, at[1] + 0.06 * sn, 0.01));
         p["place_pose"]["xyz"][0] = at[0] + 0.03 * c;
         p["place_pose"]["xyz"][1] = at[1] + 0.03 * sn;
       },
       "sets 'O' down touching fixed object 'post' (P5"},
      {"a target's place", [](json&, scene::Scene&) {}, "but is not a removal"},
  };
  for (const auto& c : cases) {
    json plan = relocatedPlan();
    scene::Scene scene = toyScene();
    c.mutate(plan["steps"][0]["R2"], scene);
    if (std::string(c.what) == "a target's place")
      plan["steps"][0]["R1"]["place_pose"] = plan["steps"][0]["R2"]["place_pose"];
    const ValidationResult r = run(scene, plan);
    EXPECT_FALSE(r.valid) << c.what;
    EXPECT_NE(r.first_violation.find(c.message), std::string::npos)
        << c.what << ": " << r.first_violation;
  }
}

TEST(Validator, VelocityTooHigh) {
  json plan = validPlan();
  plan["steps"][0]["R1"]["trajectory"] = linear("R1", 0, 1, {M_PI / 2, 0}, {0, 0});
  plan["steps"][0]["R1"]["grasp_t"] = 1.0;
  const ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.first_violation,
            "t=0.000 s: step 1: R1 joint 'R1_joint0' moves at 1.5708 rad/s, limit 1.0000 rad/s");
}

TEST(Validator, JointLimits) {
  // R1's first joint swings past pi (limit +-pi): first beyond at the point t = 1.9 s.
  json plan = validPlan();
  plan["steps"][0]["R1"]["trajectory"] =
      concat(linear("R1", 0, 2, {M_PI / 2, 0}, {3.3, 0}), linear("R1", 2, 6, {3.3, 0}, {0, 0}));
  plan["steps"][0]["R1"]["grasp_t"] = 6.0;
  const ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("t=1.900 s: step 1: R1 joint 'R1_joint0' at 3.2135 rad is "
                                   "outside its limits [-3.1416, 3.1416]"),
            std::string::npos)
      << r.first_violation;
}

TEST(Validator, WrongJointNames) {
  json plan = validPlan();
  plan["steps"][0]["R2"]["trajectory"]["joint_names"] = {"R2_joint0", "shoulder"};
  const ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.first_violation,
            "step 1: R2 trajectory joint names [R2_joint0, shoulder] do not match the URDF's "
            "[R2_joint0, R2_joint1]");
}

TEST(Validator, TargetNotHeld) {
  json plan = validPlan();
  plan["steps"][0]["R1"] = nullptr;
  ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.first_violation, "at the end: target 'T' is not held by any arm");
  scene::Scene assigned = toyScene();
  assigned.assign[0] = 1;
  r = run(assigned, validPlan());
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.first_violation, "at the end: target 'T' is held by R1, assigned to R2");
}

TEST(Validator, TargetsHandStaysClosedToThePlansEnd) {
  // R1's trajectory ends at its grasp (2 s), R2's removal at 4 s: a target's open_t at R1's
  // last point would drop the target while the plan still runs.
  json plan = validPlan();
  plan["steps"][0]["R1"]["open_t"] = 2.0;
  ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.first_violation,
            "t=2.000 s: step 1: R1 opens the hand at 2.000 s while it holds target 'T' (the plan "
            "ends at 4.000 s)");
  plan["steps"][0]["R1"]["open_t"] = 4.0;  // at the plan's end: nothing runs after it
  r = run(toyScene(), plan);
  EXPECT_TRUE(r.valid) << r.first_violation;
}

TEST(Validator, ArmsHitEachOther) {
  // R1 swings to -pi/2 (along -y through the middle) while R2 swings to +pi/2.
  json r1 = {{"object", "T"},
             {"action", "grasp"},
             {"grasp_t", 6.0},
             {"trajectory", concat(linear("R1", 0, 4, {M_PI / 2, 0}, {-M_PI / 2, 0}),
                                   linear("R1", 4, 6, {-M_PI / 2, 0}, {0, 0}))}};
  json plan = validPlan();
  plan["steps"][0]["R1"] = r1;
  plan["steps"][0]["R2"]["trajectory"] = concat(linear("R2", 0, 4, {-M_PI / 2, 0}, {M_PI / 2, 0}),
                                                linear("R2", 4, 8, {M_PI / 2, 0}, {-M_PI / 2, 0}));
  plan["steps"][0]["R2"]["grasp_t"] = 2.0;
  plan["steps"][0]["R2"]["release_t"] = 8.0;
  const ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("R1 body"), std::string::npos) << r.first_violation;
  EXPECT_NE(r.first_violation.find("hits R2 body"), std::string::npos) << r.first_violation;
}

TEST(Validator, CarriedObjectHitsAFixedPost) {
  // A thin post just beyond R2's hand reach but within the carried object's: only the carry
  // back (after grasp_t = 2 s) hits it.
  scene::Scene scene = toyScene();
  scene::Object post =
      cylinder("post", 0.785 * std::cos(-M_PI / 4), -0.5 + 0.785 * std::sin(-M_PI / 4), 0.005, 0.5);
  scene.fixed.push_back(post);
  const ValidationResult r = run(scene, validPlan());
  ASSERT_FALSE(r.valid);
  ASSERT_TRUE(r.violation_t);
  EXPECT_GT(*r.violation_t, 2.0);
  EXPECT_NE(r.first_violation.find("R2: carried object 'O' hits fixed object 'post'"),
            std::string::npos)
      << r.first_violation;
}

TEST(Validator, ObjectActedOnTwiceAndTargetRemoved) {
  json plan = validPlan();
  json again = plan["steps"][0]["R2"];
  for (auto& p : again["trajectory"]["points"]) p["t"] = p["t"].get<double>() + 4.0;
  again["grasp_t"] = 6.0;
  again["release_t"] = 8.0;
  plan["steps"].push_back({{"R1", nullptr}, {"R2", again}});
  ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_EQ(r.first_violation, "t=4.000 s: step 2: R2 acts on 'O' again (first in step 1 by R2)");

  plan = validPlan();
  plan["steps"][0]["R1"]["action"] = "remove";
  plan["steps"][0]["R1"]["release_t"] = 2.0;
  r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("removes target 'T'"), std::string::npos) << r.first_violation;
}

TEST(Validator, TrajectoryMustStartWhereTheArmIs) {
  json plan = validPlan();
  plan["steps"][0]["R1"]["trajectory"] = linear("R1", 0, 2, {1.0, 0}, {0, 0});
  const ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("R1 trajectory starts 0.5708 rad away from where the arm is"),
            std::string::npos)
      << r.first_violation;
}

TEST(Validator, GraspFarFromTheObject) {
  json plan = validPlan();
  plan["steps"][0]["R1"]["trajectory"] = linear("R1", 0, 2, {M_PI / 2, 0}, {0, 1.0});
  const ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("R1 grasps 'T' with its TCP"), std::string::npos)
      << r.first_violation;
}

TEST(Validator, NoSolutionAndAbstractPlans) {
  const json none = {
      {"status", "no_solution"}, {"reason", "target T unreachable"}, {"steps", json::array()}};
  ValidationResult r = run(toyScene(), none);
  EXPECT_TRUE(r.valid);
  EXPECT_FALSE(r.note.empty());
  json abstract = validPlan();
  abstract["steps"][0]["R1"].erase("trajectory");
  EXPECT_THROW(run(toyScene(), abstract), Error);
  json unknown = validPlan();
  unknown["steps"][0]["R1"]["object"] = "O9";
  try {
    run(toyScene(), unknown);
    FAIL() << "expected duet::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'O9' is not a removable object"), std::string::npos);
  }
}

TEST(Validator, FingerThroughItsOwnObjectBeforeTheGrasp) {
  // A finger beside the TCP (inner edge 5 mm from T's side at the grasp): swinging in about
  // the base it passes through T (at q0 = 0.053 rad its centre line crosses T's axis), 0.1 s
  // before the grasp. The object is an obstacle until grasp_t.
  robot::RobotModel robot = toyRobot();
  robot::CollisionBody finger;
  finger.name = "R1_finger/0";
  finger.link = 2;
  finger.shape = Shape::box(0.06, 0.01, 0.02);
  finger.origin = testing::translation(0.06, -0.04, 0.0);
  robot.arms[0].bodies.push_back(finger);
  const auto replay = [&](const json& plan) {
    return validatePlan(robot, toyScene(), parsePlanJson(plan.dump(), "plan.json"));
  };
  const ValidationResult r = replay(validPlan());
  ASSERT_FALSE(r.valid);
  EXPECT_NE(
      r.first_violation.find("step 1: R1 body 'R1_finger/0' hits object 'T' before grasping it"),
      std::string::npos)
      << r.first_violation;
  ASSERT_TRUE(r.violation_t);
  EXPECT_LT(*r.violation_t, 2.0);
  EXPECT_GT(*r.violation_t, 1.8);
  // Arriving along the finger (R1 pointing at T from the start) it stays clear.
  json plan = validPlan();
  plan["steps"][0]["R1"]["trajectory"] = linear("R1", 0, 2, {0, 0}, {0, 0});
  robot.arms[0].home = JointVector::Zero(2);
  EXPECT_TRUE(replay(plan).valid) << replay(plan).first_violation;
}

TEST(Validator, AccelerationTooHigh) {
  // Rest to pi/4 rad/s within half a 10 ms interval: 157 rad/s^2 at the first point, limit 100
  // (the toy is light); at half the speed 79 rad/s^2.
  json plan = validPlan();
  json points = json::array();
  for (int k = 0; k <= 200; ++k)
    points.push_back({{"t", k * 0.01}, {"q", {M_PI / 2 - 0.01 * k * (M_PI / 4), 0.0}}});
  plan["steps"][0]["R1"]["trajectory"]["points"] = points;
  plan["steps"][0]["R1"]["grasp_t"] = 2.0;
  ValidationResult r = run(toyScene(), plan);
  EXPECT_NE(r.first_violation.find("accelerates at"), std::string::npos) << r.first_violation;
  for (auto& p : plan["steps"][0]["R1"]["trajectory"]["points"])
    p["q"][0] = M_PI / 2 - (M_PI / 2 - p["q"][0].get<double>()) * 0.5;
  // Within the limit (the grasp is then off T).
  r = run(toyScene(), plan);
  EXPECT_EQ(r.first_violation.find("accelerates at"), std::string::npos) << r.first_violation;
}

TEST(Validator, TimeScaledByHalfBreaksTheLimits) {
  json plan = validPlan();
  for (const char* arm : {"R1", "R2"}) {
    json& a = plan["steps"][0][arm];
    for (auto& p : a["trajectory"]["points"]) p["t"] = 0.5 * p["t"].get<double>();
    for (const char* key : {"grasp_t", "release_t"})
      if (a.contains(key)) a[key] = 0.5 * a[key].get<double>();
  }
  const ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("rad/s, limit 1.0000 rad/s"), std::string::npos)
      << r.first_violation;
}

TEST(Validator, GraspTooEarlyIsOffTheAxis) {
  // 0.1 s early R1 is 0.0785 rad short: its TCP 60 mm from T's axis.
  json plan = validPlan();
  plan["steps"][0]["R1"]["grasp_t"] = 1.9;
  const ValidationResult r = run(toyScene(), plan);
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("t=1.900 s: step 1: R1 grasps 'T' with its TCP 59.7 mm from the "
                                   "object's axis"),
            std::string::npos)
      << r.first_violation;
}

TEST(Validator, ContactBetweenSamplesIsFound) {
  // R1's hand corner (0.7211 m from its base) sweeps past a thin post at 45 degrees; with only
  // the trajectory's two end points, 2 s apart. 0.05 mm deep the contact lasts about 3 ms; at
  // 1.5 mm clearance the plan is valid (moving bodies are grown by half the 2 mm sweep bound).
  const double corner = std::hypot(0.72, 0.04);
  for (const auto& [gap, valid] : {std::pair{-0.00005, false}, std::pair{0.0015, true}}) {
    scene::Scene scene = toyScene();
    const double d = corner + 0.01 + gap;
    scene.fixed.push_back(
        cylinder("post", d * std::cos(M_PI / 4), 0.5 + d * std::sin(M_PI / 4), 0.01, 0.5));
    json plan = validPlan();
    plan["steps"][0]["R1"]["trajectory"] = linear("R1", 0, 2, {M_PI / 2, 0}, {0, 0});
    json& points = plan["steps"][0]["R1"]["trajectory"]["points"];
    points = json::array({points.front(), points.back()});
    const ValidationResult r = run(scene, plan);
    EXPECT_EQ(r.valid, valid) << gap << ": " << r.first_violation;
    if (!valid)
      EXPECT_NE(r.first_violation.find("hits fixed object 'post'"), std::string::npos)
          << r.first_violation;
  }
}

TEST(Validator, SelfPairsFollowTheLinkTree) {
  // The hand box on the flange (child of the forearm) is checked against the upper arm, not
  // against the forearm, its parent; a description's exclusion removes a pair.
  robot::RobotModel robot = toyRobot();
  robot.arms[0].self_pairs.clear();  // the validator derives its own
  json plan = validPlan();
  // R1 folds its forearm back over the upper arm: the hand reaches the upper arm.
  plan["steps"][0]["R1"]["trajectory"] = concat(linear("R1", 0, 3, {M_PI / 2, 0}, {M_PI / 2, 3.0}),
                                                linear("R1", 3, 6, {M_PI / 2, 3.0}, {0, 0}));
  plan["steps"][0]["R1"]["grasp_t"] = 6.0;
  const auto replay = [&]() {
    return validatePlan(robot, toyScene(), parsePlanJson(plan.dump(), "plan.json"));
  };
  ValidationResult r = replay();
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("self-collision: 'R1_upper/0' and 'R1_hand/0'"),
            std::string::npos)
      << r.first_violation;
  // A skip the description states is honoured; one it does not state (the planners' own
  // Rigid, say, on a pair the link tree does not make rigid) is not.
  robot.arms[0].skipped_self_pairs = {{0, 2, robot::SelfPairSkip::Rigid, "claimed rigid"}};
  r = replay();
  EXPECT_NE(r.first_violation.find("self-collision: 'R1_upper/0' and 'R1_hand/0'"),
            std::string::npos)
      << r.first_violation;
  robot.arms[0].skipped_self_pairs = {
      {0, 2, robot::SelfPairSkip::Excluded, "listed in self_collision_exclusions"}};
  r = replay();
  EXPECT_EQ(r.first_violation.find("self-collision"), std::string::npos) << r.first_violation;
  const std::vector<std::string> skips = selfCollisionSkips(robot);
  EXPECT_NE(std::find(skips.begin(), skips.end(),
                      "C2 skips R1 'R1_upper/0' and 'R1_hand/0': listed in "
                      "self_collision_exclusions"),
            skips.end());
  EXPECT_NE(std::find(skips.begin(), skips.end(),
                      "C2 skips R1 'R1_fore/0' and 'R1_hand/0': rigid together (moved by the "
                      "same joints)"),
            skips.end());
  EXPECT_NE(std::find(skips.begin(), skips.end(),
                      "C2 skips R2 'R2_upper/0' and 'R2_fore/0': URDF parent and child"),
            skips.end());
  EXPECT_EQ(skips.size(), 5u);  // R1: 3 (no pair left checked); R2: 2 (upper-hand checked)
}

TEST(Validator, HandPreshapes) {
  // An open-only finger reaching into T's place exists only until close_t: closing before the
  // arm arrives (close_t early) takes it away; the closed one is there from close_t.
  robot::RobotModel robot = toyRobot();
  robot::CollisionBody open_finger;
  open_finger.name = "R1_open/0";
  open_finger.link = 2;
  open_finger.shape = Shape::box(0.05, 0.01, 0.01);
  open_finger.origin = testing::translation(0.06, 0.0, 0.0);  // through T's axis at the grasp
  open_finger.preshape = robot::HandPreshape::Open;
  robot.arms[0].bodies.push_back(open_finger);
  json plan = validPlan();
  auto replay = [&]() {
    return validatePlan(robot, toyScene(), parsePlanJson(plan.dump(), "plan.json"));
  };
  ValidationResult r = replay();
  ASSERT_FALSE(r.valid);
  EXPECT_NE(r.first_violation.find("'R1_open/0' hits object 'T' before grasping it"),
            std::string::npos)
      << r.first_violation;
  robot.arms[0].bodies.back().preshape = robot::HandPreshape::Closed;  // closed: carried T
  r = replay();
  EXPECT_TRUE(r.valid) << r.first_violation;
}

}  // namespace
}  // namespace duet::validate
