// Bad robot files of composed cells: each refused in one line naming the file and the key
// (io::loadRobot) and, from `duet plan`, exit code 2 with that line.

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>

#include "robot/cell_files.hpp"

namespace duet::robot {
namespace {

using test::loadError;
using test::writeCellFile;

std::string data(const std::string& relative) { return io::resolveDataPath(relative); }

const std::string kArms =
    "arms:\n"
    "  R1: {base_link: R1_base_link, tip_link: R1_tool0, tcp_link: R1_tcp, home: [0, 0, 0, 0, "
    "0, 0], drop: [0, 0, 0, 0, 0, 0]}\n"
    "  R2: {base_link: R2_base_link, tip_link: R2_tool0, home: [0, 0, 0, 0, 0, 0], drop: [0, "
    "0, 0, 0, 0, 0]}\n";

/// A two-UR5 cell with the hand on R1; `r1`, `r2` replace the UR5 URDFs, `r2_prefix` R2's.
std::string cell(const std::string& r1, const std::string& r2 = "",
                 const std::string& r2_prefix = "R2_") {
  return "urdf: " + data("robots/dual_ur5_cell.urdf") + "\nparts:\n  - {urdf: " + r1 +
         ", prefix: R1_, parent: mount}\n  - {urdf: " + data("robots/hands/standin_hand.urdf") +
         ", prefix: R1_, parent: R1_tool0}\n  - {urdf: " + (r2.empty() ? r1 : r2) +
         ", prefix: " + r2_prefix + ", parent: mount}\n" + kArms;
}

struct BadFile {
  std::string name, text, message;  // the message's text after the file name
};

std::vector<BadFile> badFiles() {
  const std::string ur5 = test::meshFreeUr("ur5");
  std::string prismatic_text = test::readText(ur5);
  const std::string elbow = "<joint name=\"elbow_joint\" type=\"revolute\">";
  prismatic_text.replace(prismatic_text.find(elbow), elbow.size(),
                         "<joint name=\"elbow_joint\" type=\"prismatic\">");
  const std::string prismatic = writeCellFile("ur5_prismatic.urdf", prismatic_text);
  std::string no_tcp = cell(ur5);
  no_tcp.replace(no_tcp.find("tcp_link: R1_tcp"), 16, "tcp_link: R1_tool_tcp");
  return {
      {"prismatic.yaml", cell(prismatic, ur5),
       "ur5_prismatic.urdf: joint 'R1_elbow_joint' of arm R1: expected a revolute, continuous "
       "or fixed joint, got a prismatic joint"},
      {"no_tcp.yaml", no_tcp, "no_tcp.yaml:7: key 'arms.R1.tcp_link': expected a link of "},
      {"clash.yaml", cell(ur5, ur5, "R1_"),
       "clash.yaml:5: key 'parts[2].prefix': expected a prefix giving names new to the cell, "
       "got 'R1_' (link 'R1_base' of "},
      {"missing_part.yaml", cell(test::cellDir().string() + "/no_such_arm.urdf"),
       "missing_part.yaml:3: key 'parts[0].urdf': expected an existing URDF file, got "},
      {"no_package.yaml", cell("package://no_such_package/urdf/ur5.urdf"),
       "no_package.yaml:3: key 'parts[0].urdf': expected an existing URDF file, got "
       "'package://no_such_package/urdf/ur5.urdf' (package 'no_such_package' is on no package "
       "path"},
      {"no_parent.yaml", "parts:\n  - {urdf: " + ur5 + ", prefix: R1_, parent: mount}\n" + kArms,
       "no_parent.yaml:2: key 'parts[0].parent': expected a link of the cell composed so far, "
       "got 'mount'"},
      {"bad_pose.yaml",
       "parts:\n  - {urdf: " + ur5 + ", prefix: R1_, pose: {xyz: [0, 1]}}\n" + kArms,
       "bad_pose.yaml:2: key 'parts[0].pose.xyz': expected 3 numbers, got a list of 2 items"},
      {"no_urdf.yaml", kArms,
       "no_urdf.yaml:1: key 'urdf': expected a URDF file name (or parts), got nothing"},
  };
}

TEST(CellPartsErrors, OneLineNamingFileAndKey) {
  for (const auto& bad : badFiles()) {
    const std::string message = loadError(writeCellFile(bad.name, bad.text));
    EXPECT_NE(message.find(bad.message), std::string::npos) << bad.name << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(CellPartsErrors, DuetPlanExitsWithTwo) {
  const std::string duet = std::string(DUET_BINARY_DIR) + "/bin/duet";
  if (!std::filesystem::exists(duet)) GTEST_SKIP() << "no duet binary at " << duet;
  const std::string scene_objects =
      "objects:\n  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.7, 0, "
      "0.075]}\ntargets: [O1]\n";
  for (const auto& bad : badFiles()) {
    const std::string robot = writeCellFile(bad.name, bad.text);
    const std::string scene =
        writeCellFile("scene_" + bad.name, "name: bad\nrobot: " + robot + "\n" + scene_objects);
    const std::string err = (test::cellDir() / ("stderr_" + bad.name)).string();
    const int status = std::system((duet + " plan " + scene + " >/dev/null 2>" + err).c_str());
    ASSERT_TRUE(WIFEXITED(status)) << bad.name;
    EXPECT_EQ(WEXITSTATUS(status), 2) << bad.name;
    const std::string text = test::readText(err);
    EXPECT_NE(text.find(bad.message), std::string::npos) << bad.name << ": " << text;
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  }
}

}  // namespace
}  // namespace duet::robot
