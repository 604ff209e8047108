// Relocation on real scenes (dual_ur5, the planners, the collision world): every removal sets its
// object down where the plan JSON says, upright, on the table, inside the place regions, and the
// rest of the plan stays clear of it; checked here against the robot's own forward kinematics
// and a collision world built from the scene as it stands after the plan.
#include "duet/placement/relocation.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "../../src/placement/place_geometry.hpp"
#include "duet/io/scene_io.hpp"
#include "duet/io/world.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet {
namespace {

std::string scenePath(const std::string& name) {
  return std::string(DUET_DATA_DIR) + "/scenes/" + name + ".yaml";
}

std::vector<const task::Action*> removals(const task::Plan& plan) {
  std::vector<const task::Action*> out;
  for (const auto& step : plan.steps)
    for (const auto& a : step.actions)
      if (a && a->kind == planning::ActionKind::Remove) out.push_back(&*a);
  return out;
}

TEST(PlaceGeometry, RestOffsetAndFootprintByHand) {
  const Eigen::Matrix3d upright = Eigen::Matrix3d::Identity();
  EXPECT_DOUBLE_EQ(placement::restOffset(Shape::cylinder(0.03, 0.15), upright), 0.075);
  EXPECT_DOUBLE_EQ(placement::footprint(Shape::cylinder(0.03, 0.15), upright), 0.03);
  // A 0.1 x 0.2 x 0.3 box: half height 0.15, corners sqrt(0.05^2 + 0.1^2) from its axis.
  EXPECT_DOUBLE_EQ(placement::restOffset(Shape::box(0.1, 0.2, 0.3), upright), 0.15);
  EXPECT_NEAR(placement::footprint(Shape::box(0.1, 0.2, 0.3), upright), std::hypot(0.05, 0.1),
              1e-12);
  // The cylinder on its side (axis along x): half its radius high, half its length wide.
  const Eigen::Matrix3d side = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).matrix();
  EXPECT_NEAR(placement::restOffset(Shape::cylinder(0.03, 0.15), side), 0.03, 1e-12);
  EXPECT_NEAR(placement::footprint(Shape::cylinder(0.03, 0.15), side), 0.03 + 0.075, 1e-12);
}

TEST(PlaceGeometry, SpotsInsideRegionsNearestFirst) {
  robot::Table table;  // x [0, 1], y [-1, 1]
  scene::Object o;
  o.shape = Shape::cylinder(0.03, 0.1);
  o.pose.translation() = Eigen::Vector3d(0.5, 0.0, 0.05);
  const std::vector<scene::PlaceRegion> regions{{0.2, 0.4, 0.3, 0.6, 0}, {0.7, 0.9, -0.5, -0.2, 0}};
  const auto spots =
      placement::placeSpots(table, regions, o, o.pose, Eigen::Vector3d::Zero(), 0.03);
  ASSERT_FALSE(spots.empty());
  double last = 0.0;
  for (const auto& s : spots) {
    const bool in_first =
        s.x >= 0.23 - 1e-9 && s.x <= 0.37 + 1e-9 && s.y >= 0.33 - 1e-9 && s.y <= 0.57 + 1e-9;
    const bool in_second =
        s.x >= 0.73 - 1e-9 && s.x <= 0.87 + 1e-9 && s.y >= -0.47 - 1e-9 && s.y <= -0.23 + 1e-9;
    EXPECT_TRUE(in_first || in_second) << s.x << " " << s.y;
    const double d = std::hypot(s.x - 0.5, s.y);
    EXPECT_GE(d, last - 1e-12);
    last = d;
  }
  // The grid runs through the object's own position: spots at y = 0 exist in a region across it.
  const auto across = placement::placeSpots(table, {{0.1, 0.3, -0.1, 0.1, 0}}, o, o.pose,
                                            Eigen::Vector3d::Zero(), 0.03);
  EXPECT_TRUE(std::any_of(across.begin(), across.end(),
                          [](const auto& s) { return std::abs(s.y) < 1e-12; }));
}

class Relocate : public ::testing::TestWithParam<const char*> {};

TEST_P(Relocate, ObjectsStandWhereThePlanSaysAndNothingPassesThem) {
  const auto world = loadWorld(scenePath(GetParam()));
  PlanOptions options;
  options.dispose = scene::Dispose::Relocate;
  const PlanRun run = planWorld(*world, options);
  ASSERT_EQ(run.plan.status, task::PlanStatus::Solved) << run.plan.reason;
  const auto done = removals(run.plan);
  ASSERT_FALSE(done.empty());

  // The scene as it stands at the end: every removed object at its place pose.
  scene::Scene after = world->scene;
  for (const task::Action* a : done) {
    ASSERT_TRUE(a->path && a->path->place_pose) << world->scene.objects[a->object].id;
    const planning::ActionPath& p = *a->path;
    const robot::ArmModel& arm = world->robot.arms[a->arm];
    // Where the hand lets go, by the arm's own FK, is the place pose.
    const Pose released = robot::tcpPose(arm, p.waypoints[p.release_index]) * p.tcp_T_object;
    EXPECT_LT((released.translation() - p.place_pose->translation()).norm(), 1e-6);
    EXPECT_LT((released.linear() - p.place_pose->linear()).norm(), 1e-6);
    // Upright as it stood: its z axis unchanged; its bottom at the height it stood at.
    const scene::Object& o = world->scene.objects[a->object];
    EXPECT_NEAR(p.place_pose->linear().col(2).dot(o.pose.linear().col(2)), 1.0, 1e-9);
    EXPECT_NEAR(p.place_pose->translation().z(), o.pose.translation().z(), 1e-9);
    // On the table, away from where it stood.
    const robot::Table& t = world->robot.table;
    EXPECT_GT(p.place_pose->translation().x(), t.x_min);
    EXPECT_LT(p.place_pose->translation().x(), t.x_max);
    after.objects[a->object].pose = *p.place_pose;
  }
  // No action after a release touches the object there (its own retreat included), checked
  // in a world built from the final scene with the plan's own certifier.
  collision::CollisionWorld final_world(world->robot, after);
  for (std::size_t i = 0; i < done.size(); ++i) {
    ObjectSet watched;
    watched.set(static_cast<std::size_t>(done[i]->object));
    for (const auto& step : run.plan.steps)
      for (const auto& a : step.actions) {
        if (!a || !a->path || a->object == done[i]->object) continue;
        const planning::ActionPath& p = *a->path;
        const bool later =
            a->arm != done[i]->arm || std::find(done.begin(), done.end(), &*a) > done.begin() + i;
        if (!later) continue;
        const collision::Attachment held{a->object, p.tcp_T_object, false};
        for (std::size_t k = 0; k + 1 < p.waypoints.size(); ++k) {
          if (p.touchesSupport(k)) continue;  // the lift and descent meet the exact table
          const auto r =
              final_world.certifyMotion({a->arm, p.waypoints[k], p.waypoints[k + 1],
                                         p.carriedOn(k) ? &held : nullptr, false, ~watched});
          EXPECT_TRUE(r.hits.none()) << world->scene.objects[a->object].id << " segment " << k
                                     << " touches " << world->scene.objects[done[i]->object].id;
        }
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, Relocate,
                         ::testing::Values("experiment1", "experiment2", "clutter/shelf"),
                         [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '/', '_');
                           return n;
                         });

TEST(Relocate, DropIsTheDefaultAndUnchanged) {
  const auto world = loadWorld(scenePath("experiment1"));
  const PlanRun drop = planWorld(*world);
  for (const task::Action* a : removals(drop.plan)) EXPECT_FALSE(a->path->place_pose);
}

TEST(Relocate, NoRoomNamesTheObjectAndRelocateOrDropDropsIt) {
  scene::Scene scene = io::loadScene(scenePath("experiment1"));
  // A region too small for any object.
  scene.place_regions = {{0.5, 0.52, 0.0, 0.02, 1}};
  scene.dispose = scene::Dispose::Relocate;
  {
    const auto world = loadWorld(scene);
    const PlanRun run = planWorld(*world);
    ASSERT_EQ(run.plan.status, task::PlanStatus::NoSolution);
    EXPECT_FALSE(run.plan.proven);
    EXPECT_NE(run.plan.reason.find("no place on the table"), std::string::npos) << run.plan.reason;
    EXPECT_EQ(run.plan.reason.find("O"), 0u) << run.plan.reason;  // starts with the object's id
  }
  scene.dispose = scene::Dispose::RelocateOrDrop;
  const auto world = loadWorld(scene);
  const PlanRun run = planWorld(*world);
  ASSERT_EQ(run.plan.status, task::PlanStatus::Solved);
  for (const task::Action* a : removals(run.plan)) EXPECT_FALSE(a->path->place_pose);
}

}  // namespace
}  // namespace duet
