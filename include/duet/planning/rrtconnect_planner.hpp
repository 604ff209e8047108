#pragma once

#include <memory>
#include <string>

#include "duet/planning/connect.hpp"
#include "duet/planning/motion_planner.hpp"
#include "duet/planning/planner_settings.hpp"
#include "duet/planning/planning_world.hpp"

namespace duet::planning {

/// The paper's planner (section III-A, V; `--planner rrtconnect`): for each reachable grasp,
/// OMPL RRT-Connect plans every free-space segment of the action (home -> pre-grasp,
/// lift -> drop carrying the object, drop -> home; for a target, lift -> home carrying it),
/// first with removable objects as obstacles (so a free path is found whenever RRT-Connect
/// finds one), then with only fixed geometry invalidating states. The final (shortcut) path is
/// certified segment by segment (PlanningWorld::certifyMotion): its blocking set is what the
/// certification hits; a fixed collision there makes the grasp be planned once more with other
/// seeds, then skipped ("no certified path" when no grasp is left). The grasp whose action has
/// the smallest set wins (ties: shorter path). Each RRT-Connect call
/// runs for a fixed number of iterations with a sampler seeded from the settings' seed and the
/// query, so answers do not depend on the order of queries or on wall-clock time (unless the
/// safety time limit is hit).
class RrtConnectPlanner final : public MotionPlanner {
 public:
  RrtConnectPlanner(const PlannerSettings& settings, PlanningWorld& world);
  RrtConnectPlanner(const PlannerSettings& settings, std::unique_ptr<PlanningWorld> world);
  ~RrtConnectPlanner() override;

  MotionResult query(const MotionQuery& query) override;
  int numObjects() const override;
  std::string objectName(ObjectId object) const override;
  std::string name() const override { return "rrtconnect"; }

  /// Per-scene preprocessing of `arm` now (otherwise queries do it as they need it): every
  /// object's grasp candidates.
  void prepare(ArmId arm) override;

 private:
  struct Impl;
  std::unique_ptr<PlanningWorld> owned_;
  std::unique_ptr<Impl> impl_;
};

/// planning::connect's work, in the module (which links OMPL).
bool connectWithin(PlanningWorld& world, const PlannerSettings& settings, const ConnectQuery& query,
                   std::vector<JointVector>& out);

}  // namespace duet::planning
