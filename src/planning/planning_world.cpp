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
  collision::CheckResult checkState(ArmId arm, const JointVector& q,
                                    const collision::Attachment* attached) override {
    return world_.checkState(arm, q, attached);
  }
  collision::CheckResult checkMotion(ArmId arm, const JointVector& a, const JointVector& b,
                                     double resolution, const collision::Attachment* attached,
                                     bool stop_on_fixed) override {
    return world_.checkMotion(arm, a, b, resolution, attached, stop_on_fixed);
  }
  collision::CheckResult checkCarriedMotion(ArmId arm, const JointVector& a, const JointVector& b,
                                            double resolution,
                                            const collision::Attachment& attached,
                                            bool stop_on_fixed) override {
    return world_.checkCarriedMotion(arm, a, b, resolution, attached, stop_on_fixed);
  }
  collision::CheckResult certifyMotion(ArmId arm, const JointVector& a, const JointVector& b,
                                       const collision::Attachment* attached, bool stop_on_fixed,
                                       const ObjectSet& ignore) override {
    return world_.certifyMotion(arm, a, b, attached, stop_on_fixed, ignore);
  }
  bool symmetricAboutZ(ObjectId object) const override {
    return world_.scene().objects.at(static_cast<std::size_t>(object)).shape.type ==
           ShapeType::Cylinder;
  }
  std::uint64_t collisionChecks() const override { return world_.collisionChecks(); }
  std::uint64_t collisionChecks(ArmId arm) const override { return world_.collisionChecks(arm); }
  bool concurrentArms() const override { return true; }  // CollisionWorld's per-arm state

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
