#include "duet/io/world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <tuple>

#include "duet/core/error.hpp"
#include "duet/execution/makespan_search.hpp"
#include "duet/execution/schedule.hpp"
#include "duet/execution/timing.hpp"
#include "duet/grasp/grasps.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/io/scene_io.hpp"
#include "duet/planning/planner_factory.hpp"

namespace duet {

std::vector<std::string> World::objectNames() const {
  std::vector<std::string> names;
  for (const auto& object : scene.objects) names.push_back(object.id);
  return names;
}

Settings World::settings(const PlanOptions& options) const {
  Settings s;
  s.planner.grasp = grasp;
  if (robot.roadmap_size > 0) s.planner.roadmap_size = robot.roadmap_size;
  if (robot.roadmap_budget > 0) s.planner.roadmap_budget = robot.roadmap_budget;
  if (options.budget) s.planner.roadmap_budget = *options.budget;
  s.planner.kind = options.planner;
  s.planner.seed = options.seed.value_or(scene.seed);
  s.task.optimal = options.optimal;
  s.objective = options.objective;
  s.dispose = options.dispose.value_or(scene.dispose);
  return s;
}

const char* objectiveName(Objective objective) {
  return objective == Objective::Makespan ? "makespan" : "removals";
}

Objective parseObjective(const std::string& name) {
  if (name == "removals") return Objective::Removals;
  if (name == "makespan") return Objective::Makespan;
  throw Error("objective: expected removals or makespan, got '" + name + "'");
}

std::string robotReference(const scene::Scene& scene) {
  const std::filesystem::path robot(scene.robot);
  const bool is_path = scene.robot.find('/') != std::string::npos || robot.has_extension();
  if (!is_path || robot.is_absolute() || scene.source.empty()) return scene.robot;
  return (std::filesystem::path(scene.source).parent_path() / robot).string();
}

namespace {

/// Configurations of arm `arm` the rest check samples to tell a pair that collides everywhere
/// (a geometry artefact) from one that collides at its configuration only: as the sampled
/// self-collision check draws them (uniform within the limits, seeded, the same on every
/// platform).
constexpr int kRestSamples = 1000;

/// How many of kRestSamples configurations of `arm` have each of `contacts` (by text).
std::vector<int> sampledContacts(collision::CollisionWorld& world, ArmId arm,
                                 const std::vector<collision::FixedContact>& contacts) {
  const robot::ArmModel& model = world.robot().arms[static_cast<std::size_t>(arm)];
  std::mt19937_64 rng(1);
  std::vector<int> hits(contacts.size(), 0);
  JointVector q(model.dof());
  for (int s = 0; s < kRestSamples; ++s) {
    for (int j = 0; j < model.dof(); ++j) {
      const auto& limits = model.joints[static_cast<std::size_t>(j)].limits;
      const double unit = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      q[j] = limits.lower + (limits.upper - limits.lower) * unit;
    }
    const auto found = world.describeFixedCollisions({arm, q});
    for (std::size_t c = 0; c < contacts.size(); ++c)
      for (const auto& f : found)
        if (f.text == contacts[c].text) ++hits[c];
  }
  return hits;
}

/// What to do about `contact`, found in `hits` of kRestSamples configurations, at `key`.
std::string restAdvice(const collision::FixedContact& contact, int hits, const std::string& key) {
  using With = collision::FixedContact::With;
  if (hits < kRestSamples) return "collides only at this configuration (change " + key + ")";
  switch (contact.with) {
    case With::Self:
      return "collides in every sampled configuration (a geometry artefact: exclude the pair in "
             "self_collision_exclusions)";
    case With::Cell:
    case With::Table:
      return "collides in every sampled configuration (a geometry artefact: exclude the pair in "
             "cell_exclusions)";
    case With::OtherArm:
      return "collides in every sampled configuration (change the other arm's home)";
    default:
      return "collides in every sampled configuration (move the fixed object)";
  }
}

/// Each arm's home and drop must be clear of the table, the cell, the fixed objects, itself and
/// the other arm at home: a plan starts and ends at home and every removal passes the drop.
/// Every collision of every such configuration is reported at once, in one Error: per
/// configuration a line naming the key, then one line per colliding pair and what to do.
void checkRestConfigurations(collision::CollisionWorld& world, const robot::RobotModel& robot) {
  std::string message;
  for (int a = 0; a < kNumArms; ++a) {
    const robot::ArmModel& arm = robot.arms[static_cast<std::size_t>(a)];
    for (const auto& [key, q, line] :
         {std::tuple<const char*, const JointVector&, int>{"home", arm.home, arm.home_line},
          {"drop", arm.drop, arm.drop_line}}) {
      if (!world.checkState({a, q}).fixed_collision) continue;
      const auto contacts = world.describeFixedCollisions({a, q});
      if (contacts.empty()) continue;  // not reached: the same model found one
      const auto hits = sampledContacts(world, a, contacts);
      std::string where = robot.source;
      if (line > 0) where.append(":").append(std::to_string(line));
      const std::string got = contacts.size() == 1
                                  ? "a collision: " + contacts[0].text
                                  : std::to_string(contacts.size()) +
                                        " collisions: " + contacts[0].text + " and " +
                                        std::to_string(contacts.size() - 1) + " more";
      if (!message.empty()) message += "\n";
      message += where + ": key 'arms." + arm.name + "." + key +
                 "': expected a configuration clear of the table, the cell, the fixed objects, "
                 "the arm itself and the other arm at home, got " +
                 got + " (below)";
      for (std::size_t c = 0; c < contacts.size(); ++c)
        message += "\n  " + contacts[c].text + ": " + restAdvice(contacts[c], hits[c], key);
    }
  }
  if (!message.empty()) throw Error(message);
}

/// `counts` as "20 a, 15 b", most frequent first (then by name).
std::string mostFrequentFirst(const std::map<std::string, int>& counts, std::size_t limit) {
  std::vector<std::pair<int, std::string>> order;
  for (const auto& [what, n] : counts) order.emplace_back(-n, what);
  std::sort(order.begin(), order.end());
  std::string text;
  for (std::size_t i = 0; i < order.size() && i < limit; ++i)
    text += (text.empty() ? "" : ", ") + std::to_string(-order[i].first) + " " + order[i].second;
  return text;
}

/// Why none of an object's grasps is reachable by `arm`: how many grasps failed for each reason,
/// the bodies the grasp configurations hit most, and, when no grasp has an IK solution at all,
/// what the TCP frame must be.
std::string unreachableSummary(const std::vector<grasp::GraspReport>& reports,
                               const robot::ArmModel& arm) {
  if (reports.empty()) return "no grasp";
  std::map<std::string, int> reasons, hit;
  for (const auto& r : reports) {
    ++reasons[r.reason.empty() ? "unreachable" : r.reason];
    // A fixed collision reads "'<arm body>' vs <what it hits>" (or "self '<a>' vs '<b>'").
    for (const std::string& h : r.fixed_hits)
      if (const std::size_t vs = h.find("' vs "); vs != std::string::npos)
        ++hit[h.rfind("self ", 0) == 0 ? "self (" + h.substr(5) + ")" : h.substr(vs + 5)];
  }
  std::string text = mostFrequentFirst(reasons, reasons.size());
  if (!hit.empty()) text += "; IK solutions at the grasp hit: " + mostFrequentFirst(hit, 3);
  if (reasons.size() == 1 && reasons.begin()->first == "no IK")
    text += "; no grasp pose has an IK solution: either the object is out of reach, or tcp_link '" +
            arm.tcp_link +
            "' is not a grasp frame (Duet's TCP: x along the approach, into the object; z along "
            "the axis the fingers wrap)";
  return text;
}

}  // namespace

std::unique_ptr<World> loadWorld(scene::Scene scene, const io::XacroArgs& xacro_args) {
  auto world = std::make_unique<World>();
  world->scene = std::move(scene);
  world->robot = io::loadRobot(robotReference(world->scene), xacro_args);
  io::checkSceneGeometry(world->scene, world->robot);
  world->collision = std::make_unique<collision::CollisionWorld>(world->robot, world->scene);
  checkRestConfigurations(*world->collision, world->robot);
  world->known_grasps =
      checkTargetsReachable(*world->collision, world->grasp, &world->unreachable_targets);
  return world;
}

std::unique_ptr<World> loadWorld(const std::string& scene_path, const io::XacroArgs& xacro_args) {
  return loadWorld(io::loadScene(scene_path), xacro_args);
}

planning::KnownGrasps checkTargetsReachable(collision::CollisionWorld& world,
                                            const grasp::GraspSettings& settings,
                                            std::map<ObjectId, std::string>* unreachable) {
  planning::KnownGrasps known{settings, {}};
  const auto& scene = world.scene();
  for (ObjectId target : scene.targets) {
    std::string why;
    bool reachable = false;
    for (int arm = 0; arm < kNumArms && !reachable; ++arm) {
      const auto assigned = scene.assign.find(target);
      if (assigned != scene.assign.end() && assigned->second != arm) continue;
      std::vector<grasp::GraspReport> reports;
      auto candidates = grasp::graspCandidates(world, arm, target, settings, &reports);
      reachable = !candidates.empty();
      known.candidates[{arm, target}] = std::move(candidates);
      if (!reachable)
        why += (why.empty() ? "" : "; ") + armName(arm) + ": " +
               unreachableSummary(reports, world.robot().arms[static_cast<std::size_t>(arm)]);
    }
    if (!reachable && unreachable)
      (*unreachable)[target] =
          scene.objects.at(target).id + ": unreachable: no arm has a reachable grasp (" + why + ")";
  }
  return known;
}

PlanRun planWorld(World& world, const Settings& settings) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanRun run;
  {  // the planner's teardown (mcr's roadmaps and threads) counts too
    auto planner =
        planning::makeMotionPlanner(settings.planner, *world.collision, world.known_grasps);
    const task::TaskProblem problem{world.scene.targets, world.scene.assign};
    run.plan = task::planTasks(*planner, problem, settings.task);
    if (settings.objective == Objective::Makespan && run.plan.status == task::PlanStatus::Solved)
      run.timed = execution::planMakespan(*world.collision, *planner, problem.targets,
                                          problem.assign, settings.execution, run.plan);
  }
  // A target that no allowed arm has a reachable grasp of proves "no solution" by itself,
  // whatever else the search relied on; the reason gives the grasps' failures.
  if (!world.unreachable_targets.empty() && run.plan.status == task::PlanStatus::NoSolution) {
    run.plan.reason = world.unreachable_targets.begin()->second + " (proven)";
    run.plan.proven = true;
  }
  if (run.plan.status == task::PlanStatus::Solved && settings.dispose != scene::Dispose::Drop) {
    // The plan's removals (the makespan search's, timed with their drop paths) set down on
    // the table; the timing is then redone for the new paths.
    const auto placed = placement::relocatePlan(*world.collision, run.plan, settings.dispose,
                                                settings.planner, settings.placement);
    run.timed.reset();
    if (!placed.solved) {
      run.plan.status = task::PlanStatus::NoSolution;
      run.plan.steps.clear();
      run.plan.proven = false;
      run.plan.reason = placed.reason + " (not proven: place poses are searched on a " +
                        std::to_string(std::lround(settings.placement.grid_step * 1000.0)) +
                        " mm grid, for the task plan found with the objects dropped)";
    } else if (settings.objective == Objective::Makespan) {
      run.timed = execution::timePlan(*world.collision, run.plan, settings.execution);
      if (auto scheduled = execution::schedulePlan(*world.collision, run.plan, settings.execution,
                                                   run.timed->makespan))
        run.timed = std::move(*scheduled);
    }
  }
  if (run.plan.status == task::PlanStatus::Solved && !run.timed)
    run.timed = execution::timePlan(*world.collision, run.plan, settings.execution);
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

}  // namespace duet
