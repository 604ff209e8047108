#pragma once

#include <functional>
#include <limits>
#include <optional>

#include "duet/collision/collision_world.hpp"
#include "duet/execution/time_parameterization.hpp"
#include "duet/execution/timed_plan.hpp"
#include "duet/task/plan.hpp"

namespace duet::execution {

/// The plan's actions timed without the lockstep of its steps: each arm runs its own actions
/// in the plan's order, back to back, and waits only where it must.
///
/// An action may start once every object it needs away has been taken by the other arm (the
/// other arm's hand has closed on it: from then on the object moves with that arm, and the
/// arm-against-arm test covers it): the objects in its blocking set, and every removable
/// object, targets included, its path touches with the scene as it was (certifyMotion along
/// each segment, padding and certify_margin included). The two
/// arms' whole timelines are coordinated on one diagram (coordination.hpp) whose cells are
/// blocked where an action would have started before such a grasp, or where the arms come
/// within arms_clearance (the certified test of timePlan over a world); an arm waits only at
/// rest samples. The shortest path through it is the schedule. Every step of the result is
/// Coordination::Scheduled; its start is its first action's start, its duration to its last
/// action's end, and steps may overlap.
///
/// `beat`: only a schedule that ends before it is wanted (the lockstep's makespan, say). No
/// search is made when the plan's own lower bound reaches it: the longest chain of actions that
/// must follow each other (an arm's actions in order, and each action after the grasps it
/// waits for), each taking its own time.
///
/// std::nullopt when no schedule ends before `beat`, or none is found within
/// settings.max_schedule_checks cells (the lockstep timing then stands). @throws duet::Error
/// as timePlan.
std::optional<TimedPlan> schedulePlan(collision::CollisionWorld& world, const task::Plan& plan,
                                      const ExecutionSettings& settings = {},
                                      double beat = std::numeric_limits<double>::infinity());

/// Removable objects `action`'s path touches in the scene as it was (certifyMotion along each
/// segment, padding and certify_margin included), its own object aside, targets included: what
/// must have left its place before the action starts.
ObjectSet pathHits(collision::CollisionWorld& world, const task::Action& action);

/// What an action needs away before it starts; schedulePlan's own is pathHits | blocking_set.
using NeededObjects = std::function<ObjectSet(const task::Action& action)>;

/// schedulePlan with `needed` for what each action needs away (the makespan search passes
/// blocking sets that already hold the path's hits, computed once per answer).
std::optional<TimedPlan> schedulePlan(collision::CollisionWorld& world, const task::Plan& plan,
                                      const ExecutionSettings& settings, double beat,
                                      const NeededObjects& needed);

}  // namespace duet::execution
