#include "duet/view/player_html.hpp"

#include <gtest/gtest.h>

#include <map>

#include "duet/io/robot_io.hpp"
#include "duet/io/scene_io.hpp"
#include "view/fixtures.hpp"

namespace duet::view {
namespace {

using nlohmann::json;

class PlayerHtmlTest : public ::testing::Test {
 protected:
  scene::Scene scene = io::parseScene(fixtures::kSmallScene, "small.yaml");
  robot::RobotModel robot = io::loadRobot("dual_ur5");
};

TEST_F(PlayerHtmlTest, TheKinematicDescriptionMatchesTheModel) {
  const json data = playerData(robot, scene, nullptr);
  EXPECT_TRUE(data["plan"].is_null());
  ASSERT_EQ(data["arms"].size(), 2u);
  const json& r1 = data["arms"][0];
  EXPECT_EQ(r1["name"], "R1");
  EXPECT_EQ(r1["joints"].size(), robot.arms[0].joints.size());
  EXPECT_EQ(r1["bodies"].size(), robot.arms[0].bodies.size());
  EXPECT_EQ(r1["tip"], robot.arms[0].tip);
  EXPECT_EQ(r1["joints"][0]["name"], robot.arms[0].joints[0].name);
  EXPECT_EQ(data["objects"][0]["role"], "untouched");
  EXPECT_EQ(data["objects"][1]["role"], "target");
  EXPECT_EQ(data["objects"][1]["pose"], json({0.5, -0.2, 0.075, 0.0, 0.0, 0.0, 1.0}));
}

// The robot description's hand_preshapes (dual_ur5: open and closed finger links): a body
// shows while the hand is open, while it is closed, or always.
TEST_F(PlayerHtmlTest, BodiesSayWhichHandStateTheyBelongTo) {
  const json data = playerData(robot, scene, nullptr);
  std::map<std::string, int> count;
  const auto& arm = robot.arms[0];
  for (std::size_t b = 0; b < arm.bodies.size(); ++b) {
    const std::string& link = arm.links[static_cast<std::size_t>(arm.bodies[b].link)].name;
    const std::string want = link == "R1_fingers_open"     ? "open"
                             : link == "R1_fingers_closed" ? "closed"
                                                           : "always";
    EXPECT_EQ(data["arms"][0]["bodies"][b]["show"], want) << link;
    ++count[want];
  }
  EXPECT_GT(count["open"], 0);
  EXPECT_GT(count["closed"], 0);
}

TEST_F(PlayerHtmlTest, ThePageIsSelfContained) {
  const std::string html = playerHtml(robot, scene, nullptr, "<?xml?><svg id=\"g\"></svg>");
  EXPECT_NE(html.find("The MIT License"), std::string::npos);
  EXPECT_NE(html.find(R"(<svg id=\"g\"><\/svg>)"), std::string::npos) << "graph without prolog";
  EXPECT_EQ(html.find("<?xml?>"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("DUET_DATA"), std::string::npos);
}

}  // namespace
}  // namespace duet::view
