// The whole-plan schedule without lockstep (schedulePlan): both arms' timelines on one
// coordination diagram, with the plan's "must be gone first" as blocked regions.
#include "duet/execution/schedule.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "certified_cells.hpp"
#include "duet/core/error.hpp"
#include "duet/execution/coordination.hpp"
#include "duet/execution/timing.hpp"

namespace duet::execution {
namespace {

/// One arm's actions end to end on its own clock. An action's first sample is its
/// predecessor's last (the arm is at rest there, where the previous action left it).
struct Timeline {
  struct Part {
    std::size_t step = 0;  // index into the plan's steps
    const task::Action* action = nullptr;
    ActionTiming timing;
    collision::Attachment attachment;
    std::size_t first = 0;  // its first sample on the timeline
    std::size_t grasp = 0;  // the sample at which the hand closes: the object leaves its place
  };
  std::vector<Part> parts;
  std::vector<double> t;
  std::vector<JointVector> q;
  std::vector<JointVector> qd;
  std::vector<bool> rest;
  std::vector<const collision::Attachment*> held;
};

Timeline makeTimeline(const robot::ArmModel& arm, ArmId a, const task::Plan& plan,
                      const ExecutionSettings& settings) {
  Timeline line;
  for (std::size_t s = 0; s < plan.steps.size(); ++s) {
    const auto& action = plan.steps[s].actions[a];
    if (!action) continue;
    DUET_THROW_UNLESS(action->path != nullptr, "schedulePlan: step " + std::to_string(s + 1) + " " +
                                                   armName(a) +
                                                   ": action has no path (abstract plan)");
    Timeline::Part part;
    part.step = s;
    part.action = &*action;
    part.timing = timeActionPath(*action->path, arm, settings);
    part.attachment = {action->object, action->path->tcp_T_object};
    line.parts.push_back(std::move(part));
  }
  // The parts' addresses are fixed from here on: `held` points at their attachments.
  if (line.parts.empty()) {
    line.t = {0.0};
    line.q = {arm.home};
    line.qd = {JointVector::Zero(arm.dof())};
    line.rest = {true};
    line.held = {nullptr};
    return line;
  }
  for (Timeline::Part& part : line.parts) {
    const ActionTiming& timing = part.timing;
    const std::vector<bool> rest = timing.restSamples();
    const std::size_t skip = line.t.empty() ? 0 : 1;
    const double offset = line.t.empty() ? 0.0 : line.t.back();
    part.first = line.t.empty() ? 0 : line.t.size() - 1;
    for (std::size_t i = skip; i < timing.t.size(); ++i) {
      line.t.push_back(offset + timing.t[i]);
      line.q.push_back(timing.q[i]);
      line.qd.push_back(timing.qd[i]);
      line.rest.push_back(rest[i]);
      line.held.push_back(timing.carriedAt(i) ? &part.attachment : nullptr);
    }
    part.grasp = part.first + timing.waypoint_sample[part.action->path->grasp_index];
  }
  return line;
}

/// Arm `waiter` may not leave sample `start` until arm 1 - waiter has reached sample `release`,
/// the grasp that takes away the object it needs (from then on the object is in the other
/// arm's hand, part of that arm in every cell test, until it is let go and gone): no cell past
/// `start` while the other arm is at or before `release` (a diagonal move into one would start
/// the waiter while the other is still on its way).
struct Precedence {
  int waiter;
  std::size_t start, release;
};

std::vector<Precedence> precedences(const std::array<Timeline, kNumArms>& lines,
                                    const NeededObjects& needed_by) {
  std::vector<Precedence> out;
  for (int b = 0; b < kNumArms; ++b)
    for (const Timeline::Part& x : lines[b].parts) {
      const ObjectSet needed = needed_by(*x.action);
      for (const Timeline::Part& y : lines[1 - b].parts)
        if (needed.test(static_cast<std::size_t>(y.action->object)))
          out.push_back({b, x.first, y.grasp});
    }
  return out;
}

/// The end of the longest chain of parts that must follow each other, each taking its own
/// time: no schedule ends sooner. Parts in plan order (an arm's in order; a precedence's
/// grasp comes from an earlier step in a valid plan, else the chain ignores it).
double lowerBound(const std::array<Timeline, kNumArms>& lines,
                  const std::vector<Precedence>& order) {
  std::array<std::vector<double>, kNumArms> end;  // per arm and part: its earliest end
  std::array<std::size_t, kNumArms> next{0, 0};
  double bound = 0.0;
  while (next[0] < lines[0].parts.size() || next[1] < lines[1].parts.size()) {
    // The part of the earlier step goes first (R1's on a tie).
    int a = 0;
    if (next[0] >= lines[0].parts.size() ||
        (next[1] < lines[1].parts.size() &&
         lines[1].parts[next[1]].step < lines[0].parts[next[0]].step))
      a = 1;
    const Timeline::Part& part = lines[a].parts[next[a]];
    double start = next[a] > 0 ? end[a].back() : 0.0;
    for (const Precedence& p : order) {
      if (p.waiter != a || p.start != part.first) continue;
      const Timeline& other = lines[1 - a];
      for (std::size_t k = 0; k < end[1 - a].size(); ++k) {
        const Timeline::Part& y = other.parts[k];
        if (p.release < y.first || p.release >= y.first + y.timing.t.size()) continue;
        const double released = end[1 - a][k] - y.timing.duration + y.timing.t[p.release - y.first];
        start = std::max(start, released);
      }
    }
    end[a].push_back(start + part.timing.duration);
    bound = std::max(bound, end[a].back());
    ++next[a];
  }
  return bound;
}

/// One arm's share of the diagram path as trajectories, one per part: a part ends when its
/// arm first reaches its last sample and starts when the arm last leaves its first.
void placeTrajectories(const robot::ArmModel& arm, const Timeline& line,
                       const std::vector<std::pair<double, std::size_t>>& schedule, ArmId a,
                       TimedPlan& out) {
  for (std::size_t p = 0; p < line.parts.size(); ++p) {
    const Timeline::Part& part = line.parts[p];
    const std::size_t last = part.first + part.timing.t.size() - 1;
    TimedTrajectory traj;
    for (const auto& joint : arm.joints) traj.joint_names.push_back(joint.name);
    std::size_t k = 0;
    while (k + 1 < schedule.size() && schedule[k + 1].second <= part.first) ++k;
    for (; k < schedule.size(); ++k) {
      const auto [t, i] = schedule[k];
      traj.points.push_back({t, line.q[i], line.qd[i]});
      if (i >= last) break;
    }
    const auto& path = *part.action->path;
    const auto& ws = part.timing.waypoint_sample;
    traj.grasp_t = arrivalTime(schedule, part.first + ws[path.grasp_index]);
    if (path.release_index < path.waypoints.size())
      traj.release_t = arrivalTime(schedule, part.first + ws[path.release_index]);
    out.steps[part.step].trajectories[a] = std::move(traj);
  }
}

}  // namespace

ObjectSet pathHits(collision::CollisionWorld& world, const task::Action& action) {
  const planning::ActionPath& path = *action.path;
  ObjectSet own;
  own.set(static_cast<std::size_t>(action.object));
  ObjectSet hits;
  const collision::Attachment carried{action.object, path.tcp_T_object};
  collision::Attachment lifting = carried;
  lifting.lifting = true;
  for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
    const collision::Attachment* held =
        path.carriedOn(k) ? (path.touchesSupport(k) ? &lifting : &carried) : nullptr;
    hits |=
        world.certifyMotion({path.arm, path.waypoints[k], path.waypoints[k + 1], held, false, own})
            .hits;
  }
  return hits & ~own;
}

std::optional<TimedPlan> schedulePlan(collision::CollisionWorld& world, const task::Plan& plan,
                                      const ExecutionSettings& settings, double beat) {
  return schedulePlan(world, plan, settings, beat, [&world](const task::Action& action) {
    return pathHits(world, action) | action.blocking_set;
  });
}

std::optional<TimedPlan> schedulePlan(collision::CollisionWorld& world, const task::Plan& plan,
                                      const ExecutionSettings& settings, double beat,
                                      const NeededObjects& needed) {
  const robot::RobotModel& robot = world.robot();
  std::array<Timeline, kNumArms> lines;
  for (int a = 0; a < kNumArms; ++a) lines[a] = makeTimeline(robot.arms[a], a, plan, settings);
  // makeTimeline's `held` points into its own parts; moving the timeline keeps the parts'
  // heap storage, so the pointers stay valid.
  const std::vector<Precedence> order = precedences(lines, needed);
  if (lowerBound(lines, order) >= beat - 1e-9) return std::nullopt;

  CoordinationSettings cs;
  cs.margin_cells = settings.coordination_margin_cells;
  cs.max_checks = settings.max_schedule_checks;
  auto cells = std::make_shared<detail::CertifiedCells>(
      world, settings.arms_clearance, cs.margin_cells >= 1 ? 0.5 : 1.0, lines[0].q, lines[0].held,
      lines[1].q, lines[1].held);
  cs.forbidden = [&order](std::size_t i, std::size_t j) {
    for (const Precedence& p : order) {
      const std::size_t mine = p.waiter == 0 ? i : j, other = p.waiter == 0 ? j : i;
      if (mine > p.start && other <= p.release) return true;
    }
    return false;
  };
  const CellCollision collides = [cells](std::size_t i, std::size_t j) { return (*cells)(i, j); };
  const CoordinationResult r =
      coordinate(lines[0].t, lines[1].t, lines[0].rest, lines[1].rest, collides, cs);
  if (!r.found || r.duration >= beat) return std::nullopt;

  TimedPlan out;
  out.steps.resize(plan.steps.size());
  for (int a = 0; a < kNumArms; ++a)
    placeTrajectories(robot.arms[a], lines[a], armSchedule(r.path, r.times, a), a, out);
  for (TimedStep& st : out.steps) {
    st.coordination = Coordination::Scheduled;
    double start = 1e300, end = 0.0;
    for (const auto& traj : st.trajectories)
      if (traj) {
        start = std::min(start, traj->points.front().t);
        end = std::max(end, traj->points.back().t);
      }
    st.start_t = start < 1e300 ? start : 0.0;
    st.duration = end - st.start_t;
    out.makespan = std::max(out.makespan, end);
  }
  return out;
}

}  // namespace duet::execution
