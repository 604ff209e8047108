#include "duet/io/scene_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "duet/core/error.hpp"
#include "scene_test_text.hpp"

namespace duet::io {
namespace {

using namespace test;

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
            "targets, assign, dispose, place_regions), got unknown key 'colour'");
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
            "fixed, targets, assign, dispose, place_regions), got unknown key 'co\\x0alour'");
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
            "t.yaml:4: key 'objects': expected at most 512 removable objects, got 513");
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
                "seed, objects, fixed, targets, assign, dispose, place_regions), got 'Hello, this "
                "is a text "
                "file and not a sce...'");
  EXPECT_EQ(errorOf("a: b: c\n"), "t.yaml:1: expected valid YAML, got illegal map value");
  EXPECT_EQ(errorOf(kValid + "---\n" + kValid),
            "t.yaml:8: expected one YAML document, got more than one");
  // yaml-cpp's LoadAll loops forever on these; the parser must not.
  EXPECT_EQ(errorOf(",\n"), "t.yaml:1: expected valid YAML, got an unexpected ','");
  EXPECT_EQ(errorOf("\n\n," + kValid), "t.yaml:3: expected valid YAML, got an unexpected ','");
  EXPECT_EQ(errorOf("- 1\n- 2\n"),
            "t.yaml:1: expected a scene (a map with keys name, robot, seed, objects, fixed, "
            "targets, assign, dispose, place_regions), got a list of 2 items");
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

}  // namespace
}  // namespace duet::io
