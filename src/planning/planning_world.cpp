#include "duet/planning/planning_world.hpp"

#include "duet/planning/planner_factory.hpp"

namespace duet::planning {
namespace {

/// PlanningWorld over a CollisionWorld and grasp::graspCandidates.
class CollisionPlanningWorld final : public PlanningWorld {
 public:
  CollisionPlanningWorld(collision::CollisionWorld& world, const grasp::GraspSettings& settings,
                         KnownGrasps known)
      : world_(world), settings_(settings) {
    if (known.settings == settings) known_ = std::move(known.candidates);
  }

  int numObjects() const override { return static_cast<int>(world_.scene().objects.size()); }
  std::string objectName(ObjectId object) const override {
    return world_.scene().objects.at(static_cast<std::size_t>(object)).id;
  }
  int dof(ArmId arm) const override { return armModel(arm).dof(); }
  JointVector lowerLimits(ArmId arm) const override {
    const auto& a = armModel(arm);
    JointVector lo(a.dof());
    for (int j = 0; j < a.dof(); ++j) lo[j] = a.joints[static_cast<std::size_t>(j)].limits.lower;
    return lo;
  }
  JointVector upperLimits(ArmId arm) const override {
    const auto& a = armModel(arm);
    JointVector hi(a.dof());
    for (int j = 0; j < a.dof(); ++j) hi[j] = a.joints[static_cast<std::size_t>(j)].limits.upper;
    return hi;
  }
  JointVector home(ArmId arm) const override { return armModel(arm).home; }
  JointVector drop(ArmId arm) const override { return armModel(arm).drop; }
  std::vector<grasp::GraspCandidate> graspCandidates(ArmId arm, ObjectId object) override {
    const auto it = known_.find({arm, object});  // read-only: safe from both arms' threads
    if (it != known_.end()) return it->second;
    return grasp::graspCandidates(world_, arm, object, settings_);
  }
  collision::CheckResult checkState(const collision::StateCheck& check) override {
    return world_.checkState(check);
  }
  collision::CheckResult checkMotion(const collision::MotionCheck& check,
                                     double resolution) override {
    return world_.checkMotion(check, resolution);
  }
  collision::CheckResult checkCarriedMotion(const collision::MotionCheck& check,
                                            double resolution) override {
    return world_.checkCarriedMotion(check, resolution);
  }
  collision::CheckResult certifyMotion(const collision::MotionCheck& check) override {
    return world_.certifyMotion(check);
  }
  bool symmetricAboutZ(ObjectId object) const override {
    return world_.scene().objects.at(static_cast<std::size_t>(object)).shape.type ==
           ShapeType::Cylinder;
  }
  std::uint64_t collisionChecks() const override { return world_.collisionChecks(); }
  std::uint64_t collisionChecks(ArmId arm) const override { return world_.collisionChecks(arm); }
  bool concurrentArms() const override { return true; }  // the world's context per arm

 private:
  const robot::ArmModel& armModel(ArmId arm) const {
    return world_.robot().arms.at(static_cast<std::size_t>(arm));
  }
  collision::CollisionWorld& world_;
  grasp::GraspSettings settings_;
  std::map<std::pair<ArmId, ObjectId>, std::vector<grasp::GraspCandidate>> known_;
};

}  // namespace

std::unique_ptr<PlanningWorld> makePlanningWorld(collision::CollisionWorld& world,
                                                 const grasp::GraspSettings& grasp_settings,
                                                 KnownGrasps known) {
  return std::make_unique<CollisionPlanningWorld>(world, grasp_settings, std::move(known));
}

std::unique_ptr<MotionPlanner> makeMotionPlanner(const PlannerSettings& settings,
                                                 collision::CollisionWorld& world,
                                                 KnownGrasps known) {
  return makeMotionPlanner(settings, makePlanningWorld(world, settings.grasp, std::move(known)));
}

}  // namespace duet::planning
