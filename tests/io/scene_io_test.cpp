#include "duet/io/scene_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "duet/core/error.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::io {
namespace {

const std::string kTestScenes = std::string(DUET_DATA_DIR) + "/scenes/test/";

// Lines: 1 name, 2 robot, 3 objects:, 4 O1, 5 O2, 6 O3, 7 targets.
const std::string kHeader = "name: t\nrobot: dual_ur5\n";
const std::string kO1 =
    "  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, 0.10, 0.075]}\n";
const std::string kO2 =
    "  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, -0.10, 0.075]}\n";
const std::string kO3 =
    "  - {id: O3, shape: box, size: [0.05, 0.05, 0.10], xyz: [0.70, 0.0, 0.05], rpy: [0, 0, "
    "0.3]}\n";
const std::string kValid = kHeader + "objects:\n" + kO1 + kO2 + kO3 + "targets: [O1, O2]\n";

/// The message parseScene throws for `text` (fails the test when it does not throw).
std::string errorOf(const std::string& text) {
  try {
    parseScene(text, "t.yaml");
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "not one line: " << message;
    return message;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

std::string loadErrorOf(const std::string& path) {
  try {
    loadScene(path);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << path;
  return "";
}

/// kValid with object line `n` (0-based among O1..O3) replaced by `object`.
std::string withObject(int n, const std::string& object) {
  const std::string lines[3] = {kO1, kO2, kO3};
  std::string text = kHeader + "objects:\n";
  for (int i = 0; i < 3; ++i) text += i == n ? object + "\n" : lines[i];
  return text + "targets: [O1, O2]\n";
}

std::string cylinder(const std::string& keys) {
  return "  - {id: O1, shape: cylinder, " + keys + "}";
}

TEST(ParseScene, ValidSceneGivesThePlainStructs) {
  const scene::Scene s = parseScene(kValid, "t.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.robot, "dual_ur5");
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.source, "t.yaml");
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_TRUE(s.fixed.empty());
  EXPECT_EQ(s.objects[0].id, "O1");
  EXPECT_EQ(s.objects[0].line, 4);
  EXPECT_EQ(s.objects[2].line, 6);
  EXPECT_EQ(s.objects[0].shape.type, ShapeType::Cylinder);
  EXPECT_DOUBLE_EQ(s.objects[0].shape.dims.x(), 0.03);
  EXPECT_DOUBLE_EQ(s.objects[0].shape.dims.y(), 0.15);
  EXPECT_EQ(s.objects[2].shape.type, ShapeType::Box);
  EXPECT_TRUE(s.objects[2].shape.dims.isApprox(Eigen::Vector3d(0.05, 0.05, 0.10)));
  EXPECT_TRUE(s.objects[0].pose.translation().isApprox(Eigen::Vector3d(0.55, 0.10, 0.075)));
  // yaw 0.3 about z, by hand.
  const Eigen::Matrix3d r = s.objects[2].pose.linear();
  EXPECT_NEAR(r(0, 0), std::cos(0.3), 1e-15);
  EXPECT_NEAR(r(1, 0), std::sin(0.3), 1e-15);
  EXPECT_NEAR(r(0, 1), -std::sin(0.3), 1e-15);
  EXPECT_NEAR(r(2, 2), 1.0, 1e-15);
  EXPECT_EQ(s.targets, (std::vector<ObjectId>{0, 1}));
  EXPECT_TRUE(s.assign.empty());
}

TEST(ParseScene, RpyIsFixedAxesXThenYThenZ) {
  const scene::Scene s = parseScene(
      withObject(2,
                 "  - {id: O3, shape: box, size: [0.05, 0.05, 0.10], xyz: [0.7, 0, 0.05], "
                 "rpy: [0.1, 0.2, 0.3]}"),
      "t.yaml");
  // R = Rz(0.3) Ry(0.2) Rx(0.1), multiplied out by hand.
  const double cr = std::cos(0.1), sr = std::sin(0.1), cp = std::cos(0.2), sp = std::sin(0.2),
               cy = std::cos(0.3), sy = std::sin(0.3);
  Eigen::Matrix3d expected;
  expected << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,          //
      -sp, cp * sr, cp * cr;
  EXPECT_TRUE(s.objects[2].pose.linear().isApprox(expected, 1e-14));
}

TEST(ParseScene, DesignExampleWithItsMissingO2Added) {
  const scene::Scene s = loadScene(kTestScenes + "design_example.yaml");
  EXPECT_EQ(s.name, "experiment1");
  EXPECT_EQ(s.seed, 1u);
  ASSERT_EQ(s.objects.size(), 3u);
  ASSERT_EQ(s.fixed.size(), 1u);
  EXPECT_EQ(s.fixed[0].id, "post");
  EXPECT_EQ(s.fixed[0].line, 12);
  EXPECT_DOUBLE_EQ(s.fixed[0].shape.dims.y(), 0.40);
  ASSERT_EQ(s.objects[2].grasps.size(), 1u);
  EXPECT_TRUE(s.objects[2].grasps[0].translation().isApprox(Eigen::Vector3d(-0.09, 0, 0)));
  EXPECT_TRUE(s.objects[2].grasps[0].linear().isIdentity(0.0));
  EXPECT_EQ(s.targets, (std::vector<ObjectId>{0, 1}));
  ASSERT_EQ(s.assign.size(), 1u);
  EXPECT_EQ(s.assign.at(0), 0);
}

TEST(ParseScene, DesignExampleVerbatimNamesTheUndefinedTarget) {
  EXPECT_EQ(loadErrorOf(kTestScenes + "design_example_verbatim.yaml"),
            kTestScenes +
                "design_example_verbatim.yaml:11: key 'targets[1]': expected the id of a removable "
                "object (one of O1, O3), got unknown id 'O2'");
}

TEST(ParseScene, BlockStyleWithLineNumbers) {
  const scene::Scene s = loadScene(kTestScenes + "block_style.yaml");
  EXPECT_EQ(s.name, "block style");
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.objects[0].line, 6);
  EXPECT_EQ(s.objects[1].line, 11);
  ASSERT_EQ(s.objects[1].grasps.size(), 2u);
  EXPECT_TRUE(s.objects[1].grasps[1].linear().isApprox(
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-15));
  EXPECT_EQ(s.targets, (std::vector<ObjectId>{1, 0}));
  EXPECT_EQ(s.assign.at(0), 1);
  EXPECT_EQ(s.assign.at(1), 0);
  EXPECT_EQ(s.objectIndex("B"), 1);
  EXPECT_EQ(s.objectIndex("C"), -1);
  EXPECT_TRUE(s.isTarget(0));
}

// --- every error names file, line and key --------------------------------------------------

TEST(SceneErrors, UnknownKeys) {
  EXPECT_EQ(errorOf(kValid + "colour: red\n"),
            "t.yaml:8: key 'colour': expected a key of a scene (name, robot, seed, objects, fixed, "
            "targets, assign), got unknown key 'colour'");
  EXPECT_EQ(
      errorOf(withObject(1,
                         "  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, "
                         "xyz: [0.5, 0, 0.075], mass: 1}")),
      "t.yaml:5: key 'objects[1].mass': expected a key of an object (id, shape, radius, height, "
      "size, xyz, rpy, grasps), got unknown key 'mass'");
  EXPECT_EQ(errorOf(withObject(2,
                               "  - {id: O3, shape: box, size: [1, 1, 1], xyz: [0, 0, 0], "
                               "grasps: [{xyz: [0, 0, 0], ypr: [0, 0, 0]}]}")),
            "t.yaml:6: key 'objects[2].grasps[0].ypr': expected a key of a grasp (xyz, rpy), got "
            "unknown key 'ypr'");
  EXPECT_EQ(
      errorOf(withObject(2,
                         "  - {id: O3, shape: box, size: [1, 1, 1], radius: 0.1, "
                         "xyz: [0, 0, 0]}")),
      "t.yaml:6: key 'objects[2].radius': expected size [x, y, z] for a box, got key 'radius'");
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: 0.03, height: 0.15, size: [1, 1, 1], "
                                           "xyz: [0, 0, 0]"))),
            "t.yaml:4: key 'objects[0].size': expected radius and height for a cylinder, got key "
            "'size'");
}

TEST(SceneErrors, MessagesStayOnOneLine) {
  EXPECT_EQ(errorOf(kValid + "\"co\\nlour\": 1\n"),
            "t.yaml:8: key 'co\\x0alour': expected a key of a scene (name, robot, seed, objects, "
            "fixed, targets, assign), got unknown key 'co\\x0alour'");
  EXPECT_EQ(
      errorOf(kValid + "assign: {\"O\\n1\": R1}\n"),
      "t.yaml:8: key 'assign.O\\x0a1': expected an id (letters, digits, '_', '-', '.'), got the "
      "string 'O\\x0a1'");
}

TEST(SceneErrors, DuplicateKeys) {
  EXPECT_EQ(
      errorOf(withObject(0, cylinder("radius: 0.03, radius: 0.04, height: 0.15, "
                                     "xyz: [0, 0, 0]"))),
      "t.yaml:4: key 'objects[0].radius': expected each key once, got a second 'radius' (first "
      "at line 4)");
  EXPECT_EQ(errorOf("name: a\n" + kValid),
            "t.yaml:2: key 'name': expected each key once, got a second 'name' (first at line 1)");
}

TEST(SceneErrors, WrongTypes) {
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: abc, height: 0.15, xyz: [0, 0, 0]"))),
            "t.yaml:4: key 'objects[0].radius': expected a positive number (m), got 'abc'");
  EXPECT_EQ(
      errorOf(withObject(0, cylinder("radius: \"0.03\", height: 0.15, xyz: [0, 0, 0]"))),
      "t.yaml:4: key 'objects[0].radius': expected a positive number (m), got the string '0.03'");
  EXPECT_EQ(
      errorOf(withObject(0, cylinder("radius: [0.03], height: 0.15, xyz: [0, 0, 0]"))),
      "t.yaml:4: key 'objects[0].radius': expected a positive number (m), got a list of 1 item");
  EXPECT_EQ(
      errorOf(withObject(0, cylinder("radius: 0.03, height: 0.15, xyz: [0.5, 0.1]"))),
      "t.yaml:4: key 'objects[0].xyz': expected a position [x, y, z] (m), got a list of 2 items");
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: 0.03, height: 0.15, xyz: {x: 1}"))),
            "t.yaml:4: key 'objects[0].xyz': expected a position [x, y, z] (m), got a map");
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: 0.03, height: 0.15, xyz: [0.5, 1O, 0]"))),
            "t.yaml:4: key 'objects[0].xyz[1]': expected a number, got '1O'");
  EXPECT_EQ(errorOf(withObject(0, "  - {id: O1, shape: sphere, radius: 0.03, xyz: [0, 0, 0]}")),
            "t.yaml:4: key 'objects[0].shape': expected a shape (cylinder or box), got 'sphere'");
  EXPECT_EQ(errorOf(withObject(0, "  - {id: [O1], shape: cylinder}")),
            "t.yaml:4: key 'objects[0].id': expected an id (letters, digits, '_', '-', '.'), got a "
            "list of 1 item");
  EXPECT_EQ(
      errorOf(withObject(0, "  - {id: O 1, shape: cylinder}")),
      "t.yaml:4: key 'objects[0].id': expected an id (letters, digits, '_', '-', '.'), got 'O 1'");
  EXPECT_EQ(errorOf(withObject(0, "  - O1")),
            "t.yaml:4: key 'objects[0]': expected an object (a map with keys id, shape, radius, "
            "height, size, xyz, rpy, grasps), got 'O1'");
  EXPECT_EQ(errorOf(kHeader + "objects: {O1: 1}\ntargets: [O1]\n"),
            "t.yaml:3: key 'objects': expected a list of removable objects, got a map");
  EXPECT_EQ(errorOf(kHeader + "objects:\ntargets: [O1]\n"),
            "t.yaml:3: key 'objects': expected a list of removable objects, got nothing (null)");
  EXPECT_EQ(errorOf("name: [a]\nrobot: dual_ur5\n"),
            "t.yaml:1: key 'name': expected a name (a string), got a list of 1 item");
  EXPECT_EQ(errorOf(kValid + "seed: -1\n"),
            "t.yaml:8: key 'seed': expected an unsigned 64-bit integer, got '-1'");
  EXPECT_EQ(errorOf(kValid + "seed: 1.5\n"),
            "t.yaml:8: key 'seed': expected an unsigned 64-bit integer, got '1.5'");
  EXPECT_EQ(
      errorOf(kValid + "seed: 18446744073709551616\n"),
      "t.yaml:8: key 'seed': expected an unsigned 64-bit integer, got '18446744073709551616'");
  EXPECT_EQ(parseScene(kValid + "seed: 18446744073709551615\n", "t.yaml").seed,
            18446744073709551615u);
  EXPECT_EQ(errorOf(kValid + "fixed: 3\n"),
            "t.yaml:8: key 'fixed': expected a list of fixed objects, got '3'");
  EXPECT_EQ(errorOf(withObject(2,
                               "  - {id: O3, shape: box, size: [1, 1, 1], xyz: [0, 0, 0], "
                               "grasps: {xyz: [0, 0, 0]}}")),
            "t.yaml:6: key 'objects[2].grasps': expected a list of grasps {xyz, rpy}, got a map");
}

TEST(SceneErrors, MissingRequiredKeys) {
  EXPECT_EQ(
      errorOf(withObject(0, cylinder("height: 0.15, xyz: [0, 0, 0]"))),
      "t.yaml:4: key 'objects[0].radius': expected a positive number (m), got nothing (missing "
      "key)");
  EXPECT_EQ(
      errorOf(withObject(0, cylinder("radius: 0.03, height: 0.15"))),
      "t.yaml:4: key 'objects[0].xyz': expected a position [x, y, z] (m), got nothing (missing "
      "key)");
  EXPECT_EQ(
      errorOf(withObject(2, "  - {id: O3, shape: box, xyz: [0, 0, 0]}")),
      "t.yaml:6: key 'objects[2].size': expected a size [x, y, z] (m), got nothing (missing key)");
  EXPECT_EQ(errorOf(withObject(0, "  - {shape: box}")),
            "t.yaml:4: key 'objects[0].id': expected an id, got nothing (missing key)");
  EXPECT_EQ(
      errorOf(withObject(2,
                         "  - {id: O3, shape: box, size: [1, 1, 1], xyz: [0, 0, 0], "
                         "grasps: [{rpy: [0, 0, 0]}]}")),
      "t.yaml:6: key 'objects[2].grasps[0].xyz': expected a position [x, y, z] (m), got nothing "
      "(missing key)");
  EXPECT_EQ(
      errorOf(kHeader + "objects:\n" + kO1 + kO2),
      "t.yaml:1: key 'targets': expected a list of 1 or 2 target ids, got nothing (missing key)");
  EXPECT_EQ(errorOf("robot: dual_ur5\nobjects: []\ntargets: []\n"),
            "t.yaml:1: key 'name': expected a name, got nothing (missing key)");
  EXPECT_EQ(
      errorOf("name: t\nobjects: []\ntargets: []\n"),
      "t.yaml:1: key 'robot': expected a robot (dual_ur5 or a path), got nothing (missing key)");
  EXPECT_EQ(
      errorOf(kHeader + "targets: [O1]\n"),
      "t.yaml:1: key 'objects': expected a list of removable objects, got nothing (missing key)");
  EXPECT_EQ(errorOf("name: t\nrobot:\nobjects: []\n"),
            "t.yaml:2: key 'robot': expected a robot name or path (a string), got nothing (null)");
}

TEST(SceneErrors, NanAndInfinity) {
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: .nan, height: 0.15, xyz: [0, 0, 0]"))),
            "t.yaml:4: key 'objects[0].radius': expected a finite positive number (m), got .nan");
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: 0.03, height: .inf, xyz: [0, 0, 0]"))),
            "t.yaml:4: key 'objects[0].height': expected a finite positive number (m), got .inf");
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: 0.03, height: 0.1, xyz: [-.Inf, 0, 0]"))),
            "t.yaml:4: key 'objects[0].xyz[0]': expected a finite number, got -.Inf");
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: 0.03, height: 0.1, xyz: [0, .NaN, 0]"))),
            "t.yaml:4: key 'objects[0].xyz[1]': expected a finite number, got .NaN");
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: 0.03, height: 0.1, xyz: [0, 0, nan]"))),
            "t.yaml:4: key 'objects[0].xyz[2]': expected a finite number, got nan");
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: 0.03, height: 0.1, xyz: [0, 0, 1e999]"))),
            "t.yaml:4: key 'objects[0].xyz[2]': expected a finite number, got 1e999");
  EXPECT_EQ(errorOf(withObject(2,
                               "  - {id: O3, shape: box, size: [1, 1, 1], xyz: [0, 0, 0], "
                               "rpy: [0, 0, +.inf]}")),
            "t.yaml:6: key 'objects[2].rpy[2]': expected a finite number, got +.inf");
}

TEST(SceneErrors, NonPositiveSizes) {
  EXPECT_EQ(loadErrorOf(kTestScenes + "bad_radius.yaml"),
            kTestScenes +
                "bad_radius.yaml:5: key 'objects[1].radius': expected a positive number (m), "
                "got -0.03");
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: 0, height: 0.15, xyz: [0, 0, 0]"))),
            "t.yaml:4: key 'objects[0].radius': expected a positive number (m), got 0");
  EXPECT_EQ(errorOf(withObject(0, cylinder("radius: 0.03, height: -0.0, xyz: [0, 0, 0]"))),
            "t.yaml:4: key 'objects[0].height': expected a positive number (m), got -0.0");
  EXPECT_EQ(errorOf(withObject(2,
                               "  - {id: O3, shape: box, size: [0.05, 0, 0.1], "
                               "xyz: [0, 0, 0]}")),
            "t.yaml:6: key 'objects[2].size[1]': expected a positive number (m), got 0");
}

TEST(SceneErrors, DuplicateIds) {
  EXPECT_EQ(
      errorOf(withObject(1,
                         "  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, "
                         "xyz: [0.5, 0, 0.075]}")),
      "t.yaml:5: key 'objects[1].id': expected an id not used before, got 'O1' (also objects[0], "
      "line 4)");
  EXPECT_EQ(
      errorOf(kValid + "fixed:\n  - {id: O3, shape: box, size: [1, 1, 1], xyz: [0, 0, "
                       "0]}\n"),
      "t.yaml:9: key 'fixed[0].id': expected an id not used before, got 'O3' (also objects[2], "
      "line 6)");
}

TEST(SceneErrors, Targets) {
  const std::string objects = kHeader + "objects:\n" + kO1 + kO2 + kO3 +
                              "fixed:\n  - {id: post, shape: box, size: [1, 1, 1], "
                              "xyz: [0, 0, 0]}\n";  // lines 7, 8
  EXPECT_EQ(
      errorOf(objects + "targets: [O1, O9]\n"),
      "t.yaml:9: key 'targets[1]': expected the id of a removable object (one of O1, O2, O3), "
      "got unknown id 'O9'");
  EXPECT_EQ(
      errorOf(objects + "targets: [post]\n"),
      "t.yaml:9: key 'targets[0]': expected the id of a removable object, got 'post' (a fixed "
      "object)");
  EXPECT_EQ(errorOf(objects + "targets: [O1, O2, O3]\n"),
            "t.yaml:9: key 'targets': expected at most 2 targets (one per arm), got 3");
  EXPECT_EQ(errorOf(objects + "targets: []\n"),
            "t.yaml:9: key 'targets': expected a list of 1 or 2 target ids, got a list of 0 items");
  EXPECT_EQ(errorOf(objects + "targets: O1\n"),
            "t.yaml:9: key 'targets': expected a list of 1 or 2 target ids, got 'O1'");
  EXPECT_EQ(errorOf(objects + "targets: [O2, O2]\n"),
            "t.yaml:9: key 'targets[1]': expected each target once, got 'O2' twice");
  EXPECT_EQ(
      errorOf(objects + "targets:\n  - O1\n  - {id: O2}\n"),
      "t.yaml:11: key 'targets[1]': expected an id (letters, digits, '_', '-', '.'), got a map");
  EXPECT_EQ(parseScene(objects + "targets: [O3]\n", "t.yaml").targets, std::vector<ObjectId>{2});
}

TEST(SceneErrors, Assign) {
  const std::string base = kValid;  // targets O1, O2 on line 7
  EXPECT_EQ(
      errorOf(base + "assign: {O9: R1}\n"),
      "t.yaml:8: key 'assign.O9': expected a target id (one of O1, O2) (one of O1, O2, O3), got "
      "unknown id 'O9'");
  EXPECT_EQ(
      errorOf(base + "assign: {O3: R1}\n"),
      "t.yaml:8: key 'assign.O3': expected a target id (one of O1, O2), got 'O3' (not a target)");
  EXPECT_EQ(errorOf(base + "assign: {O1: R3}\n"),
            "t.yaml:8: key 'assign.O1': expected an arm (R1 or R2), got 'R3'");
  EXPECT_EQ(errorOf(base + "assign: {O1: }\n"),
            "t.yaml:8: key 'assign.O1': expected an arm (R1 or R2), got nothing (null)");
  EXPECT_EQ(
      errorOf(base + "assign:\n  O1: R2\n  O2: R2\n"),
      "t.yaml:10: key 'assign.O2': expected an arm other than R2 (it already grasps O1; an arm "
      "grasps at most one target), got 'R2'");
  EXPECT_EQ(errorOf(base + "assign:\n  O1: R2\n  O1: R1\n"),
            "t.yaml:10: key 'assign.O1': expected each target once, got a second 'O1'");
  EXPECT_EQ(
      errorOf(base + "assign: [O1, R1]\n"),
      "t.yaml:8: key 'assign': expected a map target -> arm (R1 or R2), got a list of 2 items");
  const scene::Scene s = parseScene(base + "assign: {O2: R1, O1: R2}\n", "t.yaml");
  EXPECT_EQ(s.assign.at(1), 0);
  EXPECT_EQ(s.assign.at(0), 1);
}

TEST(SceneErrors, TooManyObjects) {
  std::string text = kHeader + "objects:\n";
  for (std::size_t i = 0; i <= kMaxObjects; ++i)
    text += "  - {id: O" + std::to_string(i) + ", shape: box, size: [1, 1, 1], xyz: [0, 0, 0]}\n";
  EXPECT_EQ(errorOf(text + "targets: [O1]\n"),
            "t.yaml:4: key 'objects': expected at most 128 removable objects, got 129");
}

TEST(SceneErrors, EmptyAndNonYaml) {
  const std::string what =
      "expected a scene (a YAML map with keys name, robot, objects, targets), got an empty "
      "document";
  EXPECT_EQ(errorOf(""), "t.yaml:1: " + what);
  EXPECT_EQ(errorOf("# nothing\n\n   \n"), "t.yaml:1: " + what);
  EXPECT_EQ(errorOf("---\n...\n"), "t.yaml:1: " + what);
  EXPECT_EQ(loadErrorOf(kTestScenes + "empty.yaml"), kTestScenes + "empty.yaml:1: " + what);
  EXPECT_EQ(loadErrorOf(kTestScenes + "comments_only.yaml"),
            kTestScenes + "comments_only.yaml:1: " + what);
  EXPECT_EQ(
      loadErrorOf(kTestScenes + "not_yaml.yaml"),
      kTestScenes + "not_yaml.yaml:2: expected valid YAML, got end of sequence flow not found");
  EXPECT_EQ(loadErrorOf(kTestScenes + "plain_text.yaml"),
            kTestScenes +
                "plain_text.yaml:1: expected a scene (a map with keys name, robot, "
                "seed, objects, fixed, targets, assign), got 'Hello, this is a text "
                "file and not a sce...'");
  EXPECT_EQ(errorOf("a: b: c\n"), "t.yaml:1: expected valid YAML, got illegal map value");
  EXPECT_EQ(errorOf(kValid + "---\n" + kValid),
            "t.yaml:8: expected one YAML document, got more than one");
  // yaml-cpp's LoadAll loops forever on these; the parser must not.
  EXPECT_EQ(errorOf(",\n"), "t.yaml:1: expected valid YAML, got an unexpected ','");
  EXPECT_EQ(errorOf("\n\n," + kValid), "t.yaml:3: expected valid YAML, got an unexpected ','");
  EXPECT_EQ(errorOf("- 1\n- 2\n"),
            "t.yaml:1: expected a scene (a map with keys name, robot, seed, objects, fixed, "
            "targets, assign), got a list of 2 items");
  // Binary junk is refused, not crashed on.
  std::string junk;
  for (int i = 0; i < 256; ++i) junk += static_cast<char>(i);
  EXPECT_NE(errorOf(junk).find("t.yaml:"), std::string::npos);
}

TEST(SceneErrors, DeepNestingIsRefusedWithoutCrashing) {
  for (const std::string& text :
       {std::string(100000, '['), std::string(100000, '[') + std::string(100000, ']'),
        std::string(100000, '{'),
        [] {
          std::string s;
          for (int i = 0; i < 100000; ++i) s += "- ";
          return s + "x\n";
        }(),
        [] {
          std::string s;
          for (int i = 0; i < 20000; ++i) s += "{a: ";
          return s;
        }()}) {
    const std::string message = errorOf(text);
    EXPECT_EQ(message.rfind("t.yaml:", 0), 0u) << message;
    EXPECT_NE(message.find("expected YAML nested at most"), std::string::npos) << message;
  }
  // Deep nesting inside a value of the scene.
  const std::string message =
      errorOf(kValid + "fixed: " + std::string(5000, '[') + std::string(5000, ']') + "\n");
  EXPECT_NE(message.find("expected YAML nested at most"), std::string::npos) << message;
}

TEST(SceneErrors, HugeInputIsRefusedBeforeParsing) {
  const std::string huge(kMaxSceneBytes + 1, ' ');
  EXPECT_EQ(errorOf(huge), "t.yaml:1: expected a scene of at most 16 MB, got 16777217 bytes");
  const std::string path = std::string(DUET_BINARY_DIR) + "/scene_io_test_huge.yaml";
  {
    std::ofstream out(path);
    out << "name: x\n";
  }
  std::filesystem::resize_file(path, std::uintmax_t{1} << 30);  // sparse, 1 GiB
  EXPECT_EQ(loadErrorOf(path),
            path + ":1: expected a scene file of at most 16 MB, got 1073741824 bytes");
  std::filesystem::remove(path);
}

TEST(SceneErrors, MissingFileAndDirectory) {
  EXPECT_EQ(loadErrorOf(kTestScenes + "no_such_scene.yaml"),
            kTestScenes + "no_such_scene.yaml: expected a scene file, got no such file");
  EXPECT_EQ(loadErrorOf(kTestScenes), kTestScenes + ": expected a scene file, got a directory");
  EXPECT_EQ(loadErrorOf(""), ": expected a scene file, got no such file");
}

TEST(SceneErrors, AliasesResolveToTheAnchoredNode) {
  const scene::Scene s =
      parseScene(kHeader +
                     "objects:\n  - {id: O1, shape: cylinder, radius: &r 0.03, height: 0.15, "
                     "xyz: &p [0.5, 0, 0.075]}\n  - {id: O2, shape: cylinder, radius: *r, height: "
                     "0.1, xyz: *p}\ntargets: [O1]\n",
                 "t.yaml");
  ASSERT_EQ(s.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(s.objects[1].shape.dims.x(), 0.03);
  EXPECT_TRUE(s.objects[1].pose.translation().isApprox(Eigen::Vector3d(0.5, 0, 0.075)));
  // An alias of a whole object repeats its id.
  EXPECT_EQ(
      errorOf(kHeader + "objects:\n  - &o {id: O1, shape: box, size: [1, 1, 1], xyz: [0, "
                        "0, 0]}\n  - *o\ntargets: [O1]\n"),
      "t.yaml:4: key 'objects[1].id': expected an id not used before, got 'O1' (also objects[0], "
      "line 4)");
}

/// Random byte-level mutations of a valid scene: each either parses or throws duet::Error.
TEST(SceneErrors, MutationsNeverCrash) {
  std::mt19937_64 rng(7);
  const std::string alphabet = "[]{}:,-#&*!|>'\"%@` \n\t.0123456789eE+Oabcnaif";
  int parsed = 0, refused = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string text = kValid;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % text.size();
      switch (rng() % 3) {
        case 0:
          text[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1 + rng() % 3);
          break;
        default:
          text.insert(at, 1, alphabet[rng() % alphabet.size()]);
      }
      if (text.empty()) text.push_back('x');
    }
    try {
      parseScene(text, "m.yaml");
      ++parsed;
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("m.yaml:", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      ++refused;
    }
  }
  EXPECT_GT(parsed, 100);
  EXPECT_GT(refused, 1000);
}

// --- writeScene ------------------------------------------------------------------------------

void expectSameScene(const scene::Scene& a, const scene::Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.targets, b.targets);
  EXPECT_EQ(a.assign, b.assign);
  auto same = [](const std::vector<scene::Object>& x, const std::vector<scene::Object>& y) {
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      EXPECT_EQ(x[i].id, y[i].id);
      EXPECT_EQ(x[i].shape.type, y[i].shape.type);
      EXPECT_TRUE(x[i].shape.dims.isApprox(y[i].shape.dims, 1e-14));
      EXPECT_TRUE(x[i].pose.isApprox(y[i].pose, 1e-11)) << x[i].id;
      ASSERT_EQ(x[i].grasps.size(), y[i].grasps.size());
      for (std::size_t g = 0; g < x[i].grasps.size(); ++g)
        EXPECT_TRUE(x[i].grasps[g].isApprox(y[i].grasps[g], 1e-11));
    }
  };
  same(a.objects, b.objects);
  same(a.fixed, b.fixed);
}

TEST(WriteScene, ExactTextOfASmallScene) {
  const scene::Scene s = parseScene(kValid + "assign: {O2: R2}\nseed: 7\n", "t.yaml");
  EXPECT_EQ(writeScene(s),
            "name: t\n"
            "robot: dual_ur5\n"
            "seed: 7\n"
            "objects:\n"
            "  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, 0.1, 0.075]}\n"
            "  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, -0.1, 0.075]}\n"
            "  - {id: O3, shape: box, size: [0.05, 0.05, 0.1], xyz: [0.7, 0, 0.05], rpy: [0, 0, "
            "0.3]}\n"
            "targets: [O1, O2]\n"
            "assign: {O2: R2}\n");
}

TEST(WriteScene, RoundTripsThroughParse) {
  for (const char* file : {"design_example.yaml", "block_style.yaml"}) {
    const scene::Scene original = loadScene(kTestScenes + file);
    const std::string text = writeScene(original);
    const scene::Scene again = parseScene(text, "written.yaml");
    expectSameScene(original, again);
    EXPECT_EQ(writeScene(again), text) << file;
  }
}

TEST(WriteScene, TiltedPosesAndAwkwardStringsRoundTrip) {
  scene::Scene s;
  s.name = "my scene: \"quoted\" \\ #1\t";
  s.robot = "../robots/dual ur5.urdf";
  s.seed = 123456789012345ull;
  std::mt19937_64 rng(3);
  auto u = [&rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 30; ++i) {
    scene::Object o;
    o.id = (i % 3 == 0 ? "true" : i % 3 == 1 ? "7" : "x-") + std::to_string(i);
    o.shape = i % 2 ? Shape::box(u(0.01, 0.1), u(0.01, 0.1), u(0.01, 0.1))
                    : Shape::cylinder(u(0.01, 0.05), u(0.05, 0.2));
    o.pose.translation() = Eigen::Vector3d(u(-1, 1), u(-1, 1), u(0, 1));
    o.pose.linear() =
        Eigen::Quaterniond(u(-1, 1), u(-1, 1), u(-1, 1), u(-1, 1)).normalized().toRotationMatrix();
    if (i % 5 == 0) {
      Pose g = Pose::Identity();
      g.linear() = Eigen::AngleAxisd(u(-3, 3), Eigen::Vector3d(u(-1, 1), 1, u(-1, 1)).normalized())
                       .toRotationMatrix();
      g.translation() = Eigen::Vector3d(u(-0.1, 0.1), 0, 0);
      o.grasps = {g, Pose::Identity()};
    }
    (i < 25 ? s.objects : s.fixed).push_back(o);
  }
  // Gimbal lock (pitch = +-pi/2) still round-trips as a rotation.
  s.objects[1].pose.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  s.targets = {3, 0};
  s.assign = {{0, 1}};
  const std::string text = writeScene(s);
  const scene::Scene again = parseScene(text, "w.yaml");
  expectSameScene(s, again);
  EXPECT_EQ(writeScene(again), text);
}

TEST(WriteScene, RefusesShapesTheFormatLacks) {
  scene::Scene s;
  s.name = "x";
  s.robot = "dual_ur5";
  scene::Object o;
  o.id = "c";
  o.shape = Shape::capsule(0.1, 0.2);
  s.objects = {o};
  s.targets = {0};
  EXPECT_THROW(writeScene(s), Error);
}

// --- checkSceneGeometry ------------------------------------------------------------------------

/// A cell built by hand: table x [0.2, 1.0], y [-0.6, 0.6] (its top at z = 0, 0.05 thick, as a
/// cell body), a post standing on it at (0.9, 0.5), and two one-link "arms" without joints
/// whose single box body sits at (0.3, +-0.5, 0.3).
robot::RobotModel handMadeCell() {
  robot::RobotModel m;
  m.name = "hand_made";
  m.source = "hand_made.urdf";
  m.table = {0.2, 1.0, -0.6, 0.6, 0.05};
  robot::CollisionBody table{"table/0", Shape::box(0.8, 1.2, 0.05), -1, Pose::Identity()};
  table.origin.translation() = Eigen::Vector3d(0.6, 0.0, -0.025);
  robot::CollisionBody post{"post/0", Shape::cylinder(0.02, 0.5), -1, Pose::Identity()};
  post.origin.translation() = Eigen::Vector3d(0.9, 0.5, 0.25);
  m.cell_bodies = {table, post};
  for (int a = 0; a < kNumArms; ++a) {
    robot::ArmModel& arm = m.arms[a];
    arm.name = armName(a);
    arm.base_pose.translation() = Eigen::Vector3d(0.3, a == 0 ? -0.5 : 0.5, 0.3);
    arm.links = {robot::ArmLink{arm.name + "_hand", -1, Pose::Identity()}};
    arm.tip = 0;
    arm.bodies = {
        robot::CollisionBody{arm.name + "_hand/0", Shape::box(0.1, 0.1, 0.1), 0, Pose::Identity()}};
    arm.home = JointVector(0);
    arm.drop = JointVector(0);
  }
  return m;
}

std::string geometryErrorOf(const std::string& text) {
  const scene::Scene s = parseScene(text, "g.yaml");
  try {
    checkSceneGeometry(s, handMadeCell());
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SceneGeometry, ValidScenesPass) {
  EXPECT_EQ(geometryErrorOf(kValid), "");
  EXPECT_EQ(geometryErrorOf(kValid + "fixed:\n  - {id: f, shape: box, size: [0.1, 0.1, 0.02], "
                                     "xyz: [0.4, 0, 0.3]}\n"),
            "");  // fixed objects may float
}

TEST(SceneGeometry, ObjectsIntersectingEachOther) {
  // O2 moved to 0.05 m from O1's centre (radii 0.03 + 0.03).
  EXPECT_EQ(geometryErrorOf(withObject(1,
                                       "  - {id: O2, shape: cylinder, radius: 0.03, height: "
                                       "0.15, xyz: [0.55, 0.05, 0.075]}")),
            "g.yaml:5: objects[1] 'O2': expected no intersection with another object, got an "
            "intersection with objects[0] 'O1' (line 4)");
  EXPECT_NO_THROW(loadScene(kTestScenes + "overlap.yaml"));  // parses; geometry is separate
  {
    const scene::Scene overlap = loadScene(kTestScenes + "overlap.yaml");
    try {
      checkSceneGeometry(overlap, handMadeCell());
      ADD_FAILURE() << "overlap.yaml passed";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()),
                kTestScenes +
                    "overlap.yaml:5: objects[1] 'O2': expected no intersection with "
                    "another object, got an intersection with objects[0] 'O1' (line 4)");
    }
  }
  // Touching (0.06 apart) and overlapping by 5e-5 are contact; 2e-4 is not.
  for (const auto& [gap, ok] :
       {std::pair{0.0, true}, {-5e-5, true}, {-2e-4, false}, {1e-3, true}}) {
    std::ostringstream y;
    y.precision(17);
    y << 0.10 - (0.06 + gap);
    const std::string text =
        withObject(1, "  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, " +
                          y.str() + ", 0.075]}");
    EXPECT_EQ(geometryErrorOf(text).empty(), ok) << gap << ": " << geometryErrorOf(text);
  }
  // A removable object on a fixed one.
  EXPECT_EQ(geometryErrorOf(kValid + "fixed:\n  - {id: shelf, shape: box, size: [0.2, 0.2, "
                                     "0.02], xyz: [0.55, 0.1, 0.1]}\n"),
            "g.yaml:4: objects[0] 'O1': expected no intersection with another object, got an "
            "intersection with fixed[0] 'shelf' (line 9)");
  // Fixed objects may overlap each other (composite fixtures).
  EXPECT_EQ(geometryErrorOf(kValid + "fixed:\n"
                                     "  - {id: a, shape: box, size: [0.1, 0.1, 0.1], xyz: [0.4, "
                                     "0.3, 0.05]}\n"
                                     "  - {id: b, shape: box, size: [0.1, 0.1, 0.1], xyz: [0.45, "
                                     "0.3, 0.05]}\n"),
            "");
}

TEST(SceneGeometry, ExactShapesNotBoundingBoxes) {
  // A thin box yawed 45 deg at (0.7, -0.3): its bounding square reaches 0.0566 from the centre
  // along x and y, its corner region is empty. A cylinder of radius 0.01 centred diagonally
  // off at (0.7 + 0.045, -0.3 - 0.045) is 0.0636 from the centre along the box's short axis,
  // where the box is 0.01 thick: clear, though the bounding boxes overlap.
  const std::string box =
      "  - {id: O3, shape: box, size: [0.14, 0.02, 0.1], xyz: [0.7, -0.3, 0.05], rpy: [0, 0, "
      "0.7853981633974483]}";
  const std::string text = withObject(2, box);
  EXPECT_EQ(geometryErrorOf(text + "fixed:\n  - {id: p, shape: cylinder, radius: 0.01, height: "
                                   "0.1, xyz: [0.745, -0.345, 0.05]}\n"),
            "");
  // Along the box's long axis it is hit: (0.7 + 0.045, -0.3 + 0.045) is 0.0636 along it.
  EXPECT_NE(geometryErrorOf(text + "fixed:\n  - {id: p, shape: cylinder, radius: 0.01, height: "
                                   "0.1, xyz: [0.745, -0.255, 0.05]}\n"),
            "");
}

TEST(SceneGeometry, TableTopAndExtent) {
  EXPECT_EQ(geometryErrorOf(withObject(0, cylinder("radius: 0.03, height: 0.15, xyz: [0.55, 0.1, "
                                                   "0.074]"))),
            "g.yaml:4: objects[0] 'O1': expected to rest on or above the table top (z = 0), got "
            "its lowest point at z = -0.0010 (0.0010 m into the table)");
  EXPECT_EQ(geometryErrorOf(withObject(0, cylinder("radius: 0.03, height: 0.15, xyz: [0.55, 0.1, "
                                                   "0.07495]"))),
            "");
  // A cylinder lying on its side (axis along y) rests at z = radius.
  EXPECT_EQ(geometryErrorOf(withObject(0, cylinder("radius: 0.03, height: 0.15, xyz: [0.45, 0.2, "
                                                   "0.03], rpy: [1.5707963267948966, 0, 0]"))),
            "");
  EXPECT_NE(geometryErrorOf(withObject(0, cylinder("radius: 0.03, height: 0.15, xyz: [0.45, 0.2, "
                                                   "0.02], rpy: [1.5707963267948966, 0, 0]")))
                .find("0.0100 m into the table"),
            std::string::npos);
  // A box tilted 45 deg about x: its lowest edge is 0.05 * sqrt(2) below the centre.
  EXPECT_EQ(geometryErrorOf(withObject(2,
                                       "  - {id: O3, shape: box, size: [0.1, 0.1, 0.1], xyz: "
                                       "[0.7, 0, 0.0707], rpy: [0.7853981633974483, 0, 0]}")),
            "");
  EXPECT_NE(geometryErrorOf(withObject(2,
                                       "  - {id: O3, shape: box, size: [0.1, 0.1, 0.1], xyz: "
                                       "[0.7, 0, 0.07], rpy: [0.7853981633974483, 0, 0]}")),
            "");
  EXPECT_EQ(geometryErrorOf(withObject(0, cylinder("radius: 0.03, height: 0.15, xyz: [0.98, 0.1, "
                                                   "0.075]"))),
            "g.yaml:4: objects[0] 'O1': expected to lie within the table's extent x [0.2000, "
            "1.0000], y [-0.6000, 0.6000], got x [0.9500, 1.0100], y [0.0700, 0.1300]");
  EXPECT_NE(geometryErrorOf(kValid + "fixed:\n  - {id: f, shape: box, size: [0.1, 0.1, 0.1], "
                                     "xyz: [0.5, -0.7, 0.05]}\n")
                .find("fixed[0] 'f': expected to lie within the table's extent"),
            std::string::npos);
}

TEST(SceneGeometry, CellBodiesAndArmsAtHome) {
  EXPECT_EQ(geometryErrorOf(kValid + "fixed:\n  - {id: f, shape: box, size: [0.1, 0.1, 0.1], "
                                     "xyz: [0.9, 0.45, 0.05]}\n"),
            "g.yaml:9: fixed[0] 'f': expected no intersection with the robot or the cell, got an "
            "intersection with the cell body 'post/0'");
  // The R2 hand is the box [0.25, 0.35] x [0.45, 0.55] x [0.25, 0.35].
  EXPECT_EQ(geometryErrorOf(withObject(1,
                                       "  - {id: O2, shape: cylinder, radius: 0.03, height: "
                                       "0.3, xyz: [0.3, 0.45, 0.15]}")),
            "g.yaml:5: objects[1] 'O2': expected no intersection with the robot or the cell, got "
            "an intersection with arm R2 at home (body 'R2_hand/0')");
  EXPECT_EQ(geometryErrorOf(withObject(1,
                                       "  - {id: O2, shape: cylinder, radius: 0.03, height: "
                                       "0.24, xyz: [0.3, 0.45, 0.12]}")),
            "");  // its top at 0.24, under the hand at 0.25
}

TEST(SceneGeometry, DualUr5AcceptsTheShippedTestScenesAndTheirErrors) {
  const robot::RobotModel robot = loadRobot("dual_ur5");
  for (const char* file : {"design_example.yaml", "block_style.yaml"})
    EXPECT_NO_THROW(checkSceneGeometry(loadScene(kTestScenes + file), robot)) << file;
  EXPECT_THROW(checkSceneGeometry(loadScene(kTestScenes + "overlap.yaml"), robot), Error);
  // The guaranteed-reachable region's corners lie over the table.
  for (double x : {0.35, 0.85})
    for (double y : {-0.45, 0.45}) {
      std::ostringstream o;
      o << "  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [" << x << ", " << y
        << ", 0.075]}";
      EXPECT_NO_THROW(checkSceneGeometry(parseScene(withObject(0, o.str()), "c.yaml"), robot));
    }
}

TEST(SceneGeometry, DualUr5ArmAtHomeIsAnObstacle) {
  const robot::RobotModel robot = loadRobot("dual_ur5");
  // A fixed box around R1's TCP at home: whether or not it also leaves the table's extent,
  // the check must refuse it, naming the object.
  const Eigen::Vector3d tcp = robot::tcpPose(robot.arms[0], robot.arms[0].home).translation();
  std::ostringstream f;
  f << "fixed:\n  - {id: f, shape: box, size: [0.02, 0.02, 0.02], xyz: [" << tcp.x() << ", "
    << tcp.y() << ", " << tcp.z() << "]}\n";
  const scene::Scene s = parseScene(kValid + f.str(), "h.yaml");
  try {
    checkSceneGeometry(s, robot);
    ADD_FAILURE() << "a box at R1's hand passed";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("h.yaml:9: fixed[0] 'f': expected ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace duet::io
