#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "duet/collision/collision_world.hpp"
#include "duet/execution/time_parameterization.hpp"
#include "duet/execution/timed_plan.hpp"
#include "duet/planning/motion_planner.hpp"
#include "duet/task/plan.hpp"

namespace duet::execution {

/// One action the makespan search may put next: the motion planner's answer for `arm` on
/// `object` with the objects before it gone, when its path needs nothing else gone.
/// `action.blocking_set` holds the gone objects its path touches in the scene as it was
/// (pathHits): the action waits for the other arm to have taken each of them.
struct CandidateAction {
  task::Action action;
  double duration = 0.0;  ///< timeActionPath's
  double grasp_t = 0.0;   ///< when the hand closes, from the action's start
  /// Arm, object and path: two candidates with equal keys run alike in every schedule.
  std::uint64_t key = 0;
};

/// The search over task plans for the shortest schedule (Objective::Makespan): which arm removes
/// which object and grasps which target, in which order, each action with the motion planner's
/// answer for the objects gone before it (MotionQuery::gone), timed by schedulePlan.
///
/// A task plan here is a sequence of actions over the targets and the closure of their blocking
/// sets with nothing gone (objects()): each action's object not yet gone, an arm's grasp of a
/// target its last action (a target may be grasped only by its assigned arm), each action's
/// answer a path that needs nothing else gone (blocking set empty, its path's hits all gone).
/// It ends when every target is grasped. Its steps: consecutive actions of the two arms share
/// one when neither needs the other's object away.
///
/// Answers are asked once per (arm, object, gone) and kept. The search is a depth-first branch
/// and bound from the caller's plan (the default objective's, always a candidate): a partial
/// sequence is dropped once the longest chain of its actions that must follow each other (an
/// arm's in order, an action after the other arm's grasps of what it needs away, each taking its
/// own time: schedulePlan's lower bound) ends no sooner than the best makespan found, and sequences
/// that reach the same gone set with the same actions per arm are searched once. Within `max_nodes`
/// it is exact over the plans above; past it the best found so far stands. Deterministic: the same
/// planner state and settings give the same plan.
class MakespanSearch {
 public:
  MakespanSearch(collision::CollisionWorld& world, planning::MotionPlanner& planner,
                 std::vector<ObjectId> targets, std::map<ObjectId, ArmId> assign,
                 const ExecutionSettings& settings = {});
  MakespanSearch(const MakespanSearch&) = delete;
  MakespanSearch& operator=(const MakespanSearch&) = delete;

  /// The objects plans act on: the targets, then the closure of their blocking sets (every
  /// allowed arm's, with nothing gone), in the order found.
  const std::vector<ObjectId>& objects() const { return objects_; }
  const std::vector<ObjectId>& targets() const { return targets_; }
  /// The targets `arm` may grasp (its assignment).
  bool mayGrasp(ArmId arm, ObjectId target) const;

  /// `arm` on `object` with `gone` gone, or nullptr when it cannot act on it now.
  const CandidateAction* action(ArmId arm, ObjectId object, const ObjectSet& gone);
  /// The sequence as a plan (status Solved, steps only).
  task::Plan plan(const std::vector<const CandidateAction*>& sequence) const;
  /// The plan's schedule (schedulePlan), when one ends before `beat`.
  std::optional<TimedPlan> time(const task::Plan& plan, double beat) const;

  struct Result {
    bool improved = false;  ///< false: nothing beat the caller's plan; plan and timed unset
    task::Plan plan;        ///< steps only
    TimedPlan timed;
    std::size_t nodes = 0;  ///< sequences searched (complete or not)
    bool cut = false;       ///< stopped at max_nodes
  };
  /// The shortest schedule of a plan over objects() found within `max_nodes`, when it ends
  /// before `beat` (the caller's plan's makespan).
  Result search(double beat, std::size_t max_nodes);

  /// The motion planner's work for the search's queries (queries, paths, time, checks).
  const std::array<task::ArmStats, kNumArms>& stats() const { return stats_; }

 private:
  struct Key {
    ArmId arm;
    ObjectId object;
    ObjectSet gone;
    bool operator==(const Key& o) const {
      return arm == o.arm && object == o.object && gone == o.gone;
    }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  struct Answer {
    bool found = false;
    ObjectSet blocking_set;  // with the key's objects gone
    std::unique_ptr<CandidateAction> usable;
  };
  /// Asks, at once, every (arm, object) with `gone` gone that objects() and the assignment
  /// allow and that is not asked yet; arms the object is unreachable for with nothing gone are
  /// not asked again.
  void ask(const ObjectSet& gone, const std::vector<ObjectId>& objects);
  Answer& keep(const Key& key, const planning::MotionResult& result);

  collision::CollisionWorld& world_;
  planning::MotionPlanner& planner_;
  std::vector<ObjectId> targets_;
  std::map<ObjectId, ArmId> assign_;
  ExecutionSettings settings_;
  ObjectSet target_set_;
  std::vector<ObjectId> objects_;
  std::unordered_map<Key, Answer, KeyHash> answers_;
  std::array<task::ArmStats, kNumArms> stats_{};
};

/// Objective::Makespan's plan and timing. `plan` (solved, the default objective's) is timed by
/// timePlan and scheduled without the lockstep by schedulePlan, whichever ends sooner; then a
/// MakespanSearch within settings.max_makespan_nodes looks for a plan whose schedule ends
/// sooner still, which replaces `plan`'s steps (Plan::search "makespan"; the search's queries
/// are added to its stats). Returns the timing of the plan it leaves.
TimedPlan planMakespan(collision::CollisionWorld& world, planning::MotionPlanner& planner,
                       const std::vector<ObjectId>& targets,
                       const std::map<ObjectId, ArmId>& assign, const ExecutionSettings& settings,
                       task::Plan& plan);

}  // namespace duet::execution
