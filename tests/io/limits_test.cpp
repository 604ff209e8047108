// What input may cost (docs/hardening.md): each oversized input is refused with one line
// naming the limit, before it costs more than the limit allows.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "duet/core/error.hpp"
#include "duet/io/paths.hpp"
#include "duet/io/problem_io.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/io/scene_io.hpp"
#include "duet/validate/validator.hpp"

namespace duet::io {
namespace {

namespace fs = std::filesystem;

/// The one-line message `f` throws, which must come within `seconds`.
std::string errorOf(const std::function<void()>& f, double seconds = 10.0) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string message = "(no error)";
  try {
    f();
  } catch (const Error& e) {
    message = e.what();
  }
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(took, seconds) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message;
}

std::string object(int i) {
  return "  - {id: O" + std::to_string(i) +
         ", shape: cylinder, radius: 0.01, height: 0.1, xyz: [0.5, 0, 0.05]}\n";
}

const std::string kHeader = "name: t\nrobot: dual_ur5\n";

TEST(Limits, HundredThousandObjectsAreRefusedBeforeTheDocumentIsBuilt) {
  std::string text = kHeader + "objects:\n";
  for (int i = 0; i < 100000; ++i) text += object(i);
  text += "targets: [O1]\n";
  ASSERT_LT(text.size(), kMaxSceneBytes);
  // An object is 14 nodes (a map, 7 keys, 4 scalars, xyz's list and 3 numbers): the limit is
  // crossed at object 14 286, on line 14 289.
  EXPECT_EQ(errorOf([&] { parseScene(text, "t.yaml"); }),
            "t.yaml:14289: expected a document of at most 200000 nodes (aliases counted each "
            "time they are read), got more");
}

TEST(Limits, MoreObjectsThanAnObjectSetHoldsAreRefused) {
  std::string text = kHeader + "objects:\n";
  for (int i = 0; i < 513; ++i) text += object(i);
  text += "targets: [O1]\n";
  EXPECT_EQ(errorOf([&] { parseScene(text, "t.yaml"); }),
            "t.yaml:4: key 'objects': expected at most 512 removable objects, got 513");
}

/// A sparse file of `bytes` (no disk blocks written).
std::string sparseFile(const std::string& name, std::uintmax_t bytes) {
  const fs::path dir = fs::temp_directory_path() / "duet_limits_test";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path).put('#');
  fs::resize_file(path, bytes);
  return path.string();
}

TEST(Limits, AGigabyteFileIsRefusedBeforeItIsRead) {
  constexpr std::uintmax_t kGigabyte = std::uintmax_t{1} << 30;
  const std::string scene = sparseFile("big_scene.yaml", kGigabyte);
  EXPECT_EQ(errorOf([&] { loadScene(scene); }),
            scene + ":1: expected a scene file of at most 16 MB, got 1073741824 bytes");
  const std::string problem = sparseFile("big_problem.yaml", kGigabyte);
  EXPECT_EQ(errorOf([&] { loadProblem(problem); }),
            problem + ":1: expected a problem file of at most 16 MB, got 1073741824 bytes");
  const std::string robot = sparseFile("big_robot.yaml", kGigabyte);
  EXPECT_EQ(errorOf([&] { loadRobot(robot); }),
            robot + ":1: expected a robot description file of at most 16 MB, got 1073741824 bytes");
  const std::string plan = sparseFile("big_plan.json", kGigabyte);
  EXPECT_EQ(errorOf([&] { validate::readPlanJson(plan); }),
            plan + ":1: expected a plan file of at most 64 MB, got 1073741824 bytes");
  // A URDF named by a description.
  const fs::path dir = fs::path(robot).parent_path();
  const std::string urdf = sparseFile("big.urdf", kGigabyte);
  std::ofstream(dir / "big_urdf.yaml") << "urdf: big.urdf\narms: {}\n";
  EXPECT_EQ(errorOf([&] { loadRobot((dir / "big_urdf.yaml").string()); }),
            urdf + ":1: expected a URDF file of at most 16 MB, got 1073741824 bytes");
  for (const auto& path : {scene, problem, robot, plan, urdf}) fs::remove(path);
}

TEST(Limits, ExponentialAnchorsAreRefusedAtTheNodeLimit) {
  // The classic: nine levels of ten aliases each, 10^9 scalars once expanded.
  std::string laughs = "a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int level = 1; level <= 9; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    laughs += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int k = 0; k < 10; ++k) laughs += (k ? ", " : "") + prev;
    laughs += "]\n";
  }
  // As an abstract problem's blocking sets: every object's R1 set is the 10^8-item a8.
  std::string problem = laughs + "targets: [O1]\npaths:\n";
  for (int i = 1; i <= 100; ++i) problem += "  O" + std::to_string(i) + ": {R1: *a8}\n";
  EXPECT_EQ(errorOf([&] { parseProblem(problem, "p.yaml"); }),
            "p.yaml:1: key 'a0': expected a key of an abstract problem (name, description, robots, "
            "targets, assign, paths), got unknown key 'a0'");
  // Within the schema: one object's grasps are a list of 2000 grasps, every other object's
  // grasps an alias of it (128 x 2000 grasps to read).
  std::string scene = kHeader + "objects:\n";
  std::string grasps = "&g [";
  for (int k = 0; k < 2000; ++k) grasps += std::string(k ? ", " : "") + "{xyz: [0, 0, 0]}";
  grasps += "]";
  for (int i = 0; i < 128; ++i)
    scene += "  - {id: O" + std::to_string(i) +
             ", shape: cylinder, radius: 0.01, height: 0.1, xyz: [0.5, 0, 0.05], grasps: " +
             (i == 0 ? grasps : std::string("*g")) + "}\n";
  scene += "targets: [O1]\n";
  EXPECT_EQ(errorOf([&] { parseScene(scene, "t.yaml"); }),
            "t.yaml:4: key 'objects[49].grasps[1568]': expected a document of at most 200000 nodes "
            "(aliases counted each time they are read), got more");
  // The same within a problem: 128 objects whose blocking sets alias one 1000-item list.
  std::string aliased = "targets: [O1]\npaths:\n  O1: {R1: &l [";
  for (int k = 0; k < 1000; ++k) aliased += std::string(k ? ", " : "") + "X" + std::to_string(k);
  aliased += "]}\n";
  for (int i = 2; i <= 128; ++i) aliased += "  O" + std::to_string(i) + ": {R1: *l, R2: *l}\n";
  EXPECT_NE(errorOf([&] {
              parseProblem(aliased, "p.yaml");
            }).find("expected a document of at most 200000 nodes"),
            std::string::npos);
}

TEST(Limits, DeeplyNestedYamlIsRefused) {
  const std::string deep = "name: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_EQ(errorOf([&] { parseScene(deep, "t.yaml"); }),
            "t.yaml:1: expected YAML nested at most 500 deep, got deeper nesting");
  EXPECT_EQ(errorOf([&] { parseProblem(deep, "p.yaml"); }),
            "p.yaml:1: expected YAML nested at most 500 deep, got deeper nesting");
  std::string maps = "name: x\n";
  for (int i = 0; i < 3000; ++i) maps += std::string(static_cast<std::size_t>(i), ' ') + "a:\n";
  EXPECT_NE(errorOf([&] { parseRobot(maps, "r.yaml"); }).find("expected YAML nested at most 500"),
            std::string::npos);
}

/// A URDF: a chain of `links` links, or `depth` nested elements.
std::string chainUrdf(int links) {
  std::string urdf = "<robot name='r'>\n";
  for (int i = 0; i < links; ++i) {
    urdf += "<link name='l" + std::to_string(i) + "'/>\n";
    if (i > 0)
      urdf += "<joint name='j" + std::to_string(i) + "' type='fixed'><parent link='l" +
              std::to_string(i - 1) + "'/><child link='l" + std::to_string(i) + "'/></joint>\n";
  }
  return urdf + "</robot>\n";
}

TEST(Limits, UrdfsWithTenThousandLinksOrDeepNestingAreRefused) {
  const std::string description = "urdf: r.urdf\narms: {}\n";
  EXPECT_EQ(errorOf([&] { parseRobot(description, "r.yaml", chainUrdf(10000)); }),
            "r.yaml:1: key 'urdf': expected a URDF of at most 1000 links, got more");
  // 1000 links are read (then refused for what the description lacks, not for their number).
  EXPECT_EQ(errorOf([&] { parseRobot(description, "r.yaml", chainUrdf(1000)); }),
            "r.yaml:2: key 'arms.R1': expected an arm, got nothing (missing key)");
  std::string nested = "<robot name='r'>";
  for (int i = 0; i < 100000; ++i) nested += "<a>";
  EXPECT_EQ(errorOf([&] { parseRobot(description, "r.yaml", nested); }),
            "r.yaml:1: key 'urdf': expected a URDF nested at most 64 deep, got deeper nesting");
}

TEST(Limits, DeeplyNestedPlanJsonIsRefused) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(errorOf([&] { validate::parsePlanJson("{\"a\": " + deep + "}", "p.json"); }),
            "p.json: not a plan: nested deeper than 64 levels");
}

}  // namespace
}  // namespace duet::io
