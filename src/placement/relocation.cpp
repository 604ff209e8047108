#include "duet/placement/relocation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "duet/collision/collision_context.hpp"
#include "duet/core/error.hpp"
#include "duet/planning/connect.hpp"
#include "duet/robot/kinematics.hpp"
#include "place_geometry.hpp"

namespace duet::placement {
namespace {

using planning::ActionPath;

constexpr double kStoodOnTable = 0.01;  // m

bool same(const JointVector& x, const JointVector& y) {
  return (x - y).cwiseAbs().maxCoeff() < 1e-12;
}

/// One removal of the plan, in plan order.
struct Removal {
  std::size_t step;
  task::Action* action;
};

/// The scene as it stands while one removal is planned, with copies of its object at the
/// candidate place poses (ghosts), and a collision world over it.
struct PlacingWorld {
  scene::Scene scene;
  std::unique_ptr<collision::CollisionWorld> collision;
  std::unique_ptr<planning::PlanningWorld> planning;  ///< over `collision`, for free motions
  ObjectSet standing;  ///< what the arm must not touch (ghosts aside)
  ObjectSet ghosts;
  ObjectId first_ghost = 0;
};

/// A candidate: the object at `pose`, the arm at `place` there (on the lift's IK branch).
struct Candidate {
  Pose pose;
  JointVector place;
  ObjectId ghost = -1;
};

class Relocator {
 public:
  Relocator(const collision::CollisionWorld& world, task::Plan& plan, scene::Dispose dispose,
            const planning::PlannerSettings& planner, const PlacementSettings& settings)
      : world_(world),
        context_(world.model()),
        dispose_(dispose),
        planner_(planner),
        grasp_(planner.grasp),
        settings_(settings) {
    const auto& scene = world.scene();
    current_ = scene.objects;
    for (std::size_t s = 0; s < plan.steps.size(); ++s)
      for (auto& a : plan.steps[s].actions)
        if (a) removals_.push_back({s, &*a});
  }

  RelocationOutcome run() {
    RelocationOutcome out;
    for (std::size_t i = 0; i < removals_.size(); ++i) {
      task::Action& action = *removals_[i].action;
      if (action.kind != planning::ActionKind::Remove || !action.path) continue;
      if (auto path = relocate(i)) {
        action.path = std::make_shared<const ActionPath>(std::move(*path));
        current_[static_cast<std::size_t>(action.object)].pose = *action.path->place_pose;
        placed_.set(static_cast<std::size_t>(action.object));
        ++out.relocated;
        continue;
      }
      if (dispose_ == scene::Dispose::RelocateOrDrop) {
        ++out.dropped;
        continue;
      }
      out.solved = false;
      out.reason = world_.scene().objects[static_cast<std::size_t>(action.object)].id +
                   ": no place on the table for it (" + why_ +
                   "; --dispose relocate,drop drops such objects)";
      return out;
    }
    return out;
  }

 private:
  const robot::ArmModel& arm(ArmId a) const { return world_.robot().arms[a]; }

  /// Objects removed before step `step` (dropped or set down elsewhere).
  ObjectSet removedBefore(std::size_t step) const {
    ObjectSet out;
    for (const Removal& r : removals_)
      if (r.step < step) out.set(static_cast<std::size_t>(r.action->object));
    return out;
  }

  /// The other arm's action in the same step, when it was relocated already.
  const task::Action* concurrentPlaced(std::size_t index) const {
    for (std::size_t j = 0; j < index; ++j)
      if (removals_[j].step == removals_[index].step && removals_[j].action->path &&
          removals_[j].action->path->place_pose)
        return removals_[j].action;
    return nullptr;
  }

  /// The paths a place pose for removal `index` must stay clear of: every path of the other
  /// arm, and this arm's later ones.
  std::vector<const ActionPath*> laterPaths(std::size_t index) const {
    const ArmId me = removals_[index].action->arm;
    std::vector<const ActionPath*> out;
    for (std::size_t j = 0; j < removals_.size(); ++j) {
      const task::Action& a = *removals_[j].action;
      if (!a.path || j == index) continue;
      if (a.arm != me || j > index) out.push_back(a.path.get());
    }
    return out;
  }

  PlacingWorld placingWorld(std::size_t index, const std::vector<Pose>& ghost_poses) const {
    const task::Action& action = *removals_[index].action;
    const ObjectSet gone = removedBefore(removals_[index].step);
    PlacingWorld w;
    w.scene = world_.scene();
    w.scene.objects = current_;
    for (std::size_t o = 0; o < current_.size(); ++o)
      if ((!gone.test(o) || placed_.test(o)) && static_cast<ObjectId>(o) != action.object)
        w.standing.set(o);
    if (const task::Action* other = concurrentPlaced(index)) {
      // Where it stood (until its grasp) and where it stands (from its release).
      scene::Object shadow = current_[static_cast<std::size_t>(other->object)];
      shadow.id += "@place";
      w.scene.objects[static_cast<std::size_t>(other->object)].pose =
          world_.scene().objects[static_cast<std::size_t>(other->object)].pose;
      w.standing.set(w.scene.objects.size());
      w.scene.objects.push_back(std::move(shadow));
    }
    // A target the other arm grasped in an earlier step stands in its hand where that arm
    // rests (the parked arm of the collision model holds nothing).
    for (const Removal& r : removals_) {
      const task::Action& held = *r.action;
      if (r.step >= removals_[index].step || held.arm == action.arm ||
          held.kind != planning::ActionKind::Grasp || !held.path)
        continue;
      scene::Object shadow = world_.scene().objects[static_cast<std::size_t>(held.object)];
      shadow.id += "@held";
      shadow.pose =
          robot::tcpPose(arm(held.arm), held.path->waypoints.back()) * held.path->tcp_T_object;
      w.standing.set(w.scene.objects.size());
      w.scene.objects.push_back(std::move(shadow));
    }
    w.first_ghost = static_cast<ObjectId>(w.scene.objects.size());
    for (std::size_t g = 0; g < ghost_poses.size(); ++g) {
      scene::Object ghost = world_.scene().objects[static_cast<std::size_t>(action.object)];
      ghost.id += "@" + std::to_string(g);
      ghost.pose = ghost_poses[g];
      w.ghosts.set(w.scene.objects.size());
      w.scene.objects.push_back(std::move(ghost));
    }
    w.collision =
        std::make_unique<collision::CollisionWorld>(world_.robot(), w.scene, world_.settings());
    w.planning = planning::makePlanningWorld(*w.collision, grasp_);
    return w;
  }

  /// Certified free of fixed geometry and of `standing` (everything else ignored).
  static bool free(PlacingWorld& w, ArmId a, const JointVector& from, const JointVector& to,
                   const collision::Attachment* held, const ObjectSet& standing) {
    ObjectSet ignore;
    for (std::size_t o = 0; o < w.scene.objects.size(); ++o)
      if (!standing.test(o)) ignore.set(o);
    const auto r = w.collision->certifyMotion({a, from, to, held, true, ignore});
    return !r.fixed_collision && r.hits.none();
  }

  static bool freePath(PlacingWorld& w, ArmId a, const std::vector<JointVector>& pts,
                       const collision::Attachment* held, const ObjectSet& standing) {
    for (std::size_t k = 0; k + 1 < pts.size(); ++k)
      if (!free(w, a, pts[k], pts[k + 1], held, standing)) return false;
    return true;
  }

  std::optional<JointVector> raised(ArmId a, const JointVector& q, double dz) const {
    const Pose up = Eigen::Translation3d(0, 0, dz) * robot::tcpPose(arm(a), q);
    return robot::inverseKinematicsFrom(arm(a), up, q);
  }

  /// A certified route from -> ... -> to: straight, through raised waypoints, or along `along`
  /// (the drop path's carry or return) as far as one of its waypoints and straight from there.
  /// `forward`: the route leaves `from` along `along` (a carry); else it joins `along` and
  /// follows it to `to` (a return).
  std::optional<std::vector<JointVector>> route(
      PlacingWorld& w, ArmId a, const JointVector& from, const JointVector& to,
      const std::vector<JointVector>& along, bool forward, const collision::Attachment* held,
      const ObjectSet& standing, std::vector<std::vector<JointVector>> extra = {}) const {
    std::vector<std::vector<JointVector>> tries;
    tries.push_back({from, to});
    if (auto f = raised(a, from, settings_.raise))
      if (auto t = raised(a, to, settings_.raise)) tries.push_back({from, *f, *t, to});
    if (forward)
      for (std::size_t k = 1; k < along.size(); ++k) {
        std::vector<JointVector> r(along.begin(), along.begin() + static_cast<long>(k) + 1);
        r.push_back(to);
        tries.push_back(std::move(r));
      }
    else
      for (std::size_t k = along.size() - 1; k-- > 0;) {
        std::vector<JointVector> r{from};
        r.insert(r.end(), along.begin() + static_cast<long>(k), along.end());
        tries.push_back(std::move(r));
      }
    if (auto f = raised(a, from, settings_.raise)) tries.push_back({from, *f, to});
    if (auto t = raised(a, to, settings_.raise)) tries.push_back({from, *t, to});
    tries.insert(tries.end(), extra.begin(), extra.end());
    // The quickest first: the joint-space length, and a stop at every waypoint.
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t i = 0; i < tries.size(); ++i) {
      auto& r = tries[i];
      r.erase(std::unique(r.begin(), r.end(), same), r.end());
      double cost = 0.0;
      for (std::size_t k = 0; k + 1 < r.size(); ++k)
        cost += (r[k + 1] - r[k]).cwiseAbs().maxCoeff() + settings_.waypoint_cost;
      order.emplace_back(cost, i);
    }
    std::stable_sort(order.begin(), order.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [cost, i] : order)
      if (freePath(w, a, tries[i], held, standing)) return tries[i];
    if (connects_ >= settings_.max_connects) return std::nullopt;
    planning::ConnectQuery q{a,
                             from,
                             to,
                             std::nullopt,
                             standing,
                             planner_.seed * 7919 + static_cast<std::uint64_t>(++connects_),
                             settings_.connect_iterations};
    if (held) q.attached = *held;
    return planning::connect(*w.planning, planner_, q);
  }

  /// Candidate spots of `batch` in order, with an IK solution each.
  std::vector<Candidate> candidates(std::size_t index, std::size_t& next_spot) {
    const task::Action& action = *removals_[index].action;
    const ActionPath& path = *action.path;
    const ArmId a = action.arm;
    const JointVector& lift = path.waypoints[path.grasp_index + 1];
    const Pose object_T_tcp = path.tcp_T_object.inverse();
    std::vector<Candidate> out;
    // Ghosts share the object set with the scene's objects and the shadows (at most three).
    const int room = static_cast<int>(kMaxObjects) - static_cast<int>(current_.size()) - 3;
    const int batch = std::min(settings_.batch, room);
    // IK of a spot out of reach costs the most (a numeric chain's restarts): a batch looks at
    // a bounded number of spots.
    const std::size_t last =
        std::min(spots_.size(), next_spot + 8 * static_cast<std::size_t>(batch));
    while (next_spot < last && static_cast<int>(out.size()) < batch) {
      const Spot& spot = spots_[next_spot++];
      for (int y = 0; y < settings_.yaw_tries; ++y) {
        const int k = (y + 1) / 2;
        const double turn = spot.bearing_turn + (y % 2 ? 1 : -1) * k * settings_.yaw_step;
        const Pose pose = placedPose(original_, spot.x, spot.y, turn, rest_);
        const Pose tcp = pose * object_T_tcp;
        // The solution nearest the lift whose arm and object are clear of the fixed geometry.
        std::vector<std::pair<double, JointVector>> solutions;
        for (const JointVector& q0 : robot::inverseKinematics(arm(a), tcp)) {
          JointVector q = robot::nearestEquivalent(arm(a), q0, lift);
          solutions.emplace_back((q - lift).cwiseAbs().maxCoeff(), std::move(q));
        }
        std::stable_sort(solutions.begin(), solutions.end(),
                         [](const auto& x, const auto& y) { return x.first < y.first; });
        const collision::Attachment lowering{action.object, path.tcp_T_object, true};
        std::optional<JointVector> best;
        for (const auto& [d, q] : solutions)
          if (!world_.checkState(context_, {a, q, &lowering}).fixed_collision) {
            best = q;
            break;
          }
        if (best) {
          out.push_back({pose, *best, -1});
          break;
        }
      }
    }
    return out;
  }

  std::optional<ActionPath> relocate(std::size_t index) {
    const task::Action& action = *removals_[index].action;
    const ActionPath& path = *action.path;
    const ArmId a = action.arm;
    DUET_THROW_UNLESS(
        path.grasp_index + 1 < path.release_index && path.release_index < path.waypoints.size(),
        "relocatePlan: expected a removal's path with a lift and a drop");
    const scene::Object& object = world_.scene().objects[static_cast<std::size_t>(action.object)];
    original_ = object.pose;
    rest_ = restOffset(object.shape, object.pose.linear());
    // An object that stood on the table (its lowest point within kStoodOnTable of the top) is
    // set down at the height it stood at; one that stood higher (a shelf), on the table top.
    if (const double bottom = object.pose.translation().z() - rest_;
        bottom > 0.0 && bottom <= kStoodOnTable)
      rest_ += bottom;
    spots_ = placeSpots(world_.robot().table, world_.scene().place_regions, object,
                        robot::tcpPose(arm(a), path.waypoints[path.grasp_index]),
                        arm(a).base_pose.translation(), settings_.grid_step);
    // Quick test against what stands: centres farther apart than both footprints.
    {
      const ObjectSet gone = removedBefore(removals_[index].step);
      std::vector<std::pair<Eigen::Vector2d, double>> discs;
      auto addDisc = [&](const scene::Object& o) {
        discs.push_back({o.pose.translation().head<2>(), footprint(o.shape, o.pose.linear())});
      };
      for (std::size_t o = 0; o < current_.size(); ++o)
        if ((!gone.test(o) || placed_.test(o)) && static_cast<ObjectId>(o) != action.object)
          addDisc(current_[o]);
      if (const task::Action* other = concurrentPlaced(index))
        addDisc(world_.scene().objects[static_cast<std::size_t>(other->object)]);
      const double mine = footprint(object.shape, object.pose.linear());
      auto gap = [&](const Spot& s) {
        double g = std::numeric_limits<double>::infinity();
        for (const auto& [c, r] : discs)
          g = std::min(g, (Eigen::Vector2d(s.x, s.y) - c).norm() - mine - r);
        return g;
      };
      // Fixed objects: their box on the table, where they come lower than the hand's room
      // above the object set down.
      std::vector<Eigen::AlignedBox2d> boxes;
      const double top = 2.0 * rest_ + settings_.raise;
      for (const scene::Object& f : world_.scene().fixed) {
        const Eigen::AlignedBox3d local = localBox(f.shape);
        const Eigen::Vector3d half = f.pose.linear().cwiseAbs() * (0.5 * local.sizes());
        const Eigen::Vector3d c = f.pose * local.center();
        if (c.z() - half.z() < top)
          boxes.emplace_back(c.head<2>() - half.head<2>(), c.head<2>() + half.head<2>());
      }
      std::erase_if(spots_, [&](const Spot& s) {
        const Eigen::Vector2d p(s.x, s.y);
        for (const auto& b : boxes)
          if (b.exteriorDistance(p) < mine + settings_.spacing) return true;
        return gap(s) < settings_.spacing;
      });
      // Spots with room for the hand beside the object first, each part nearest first.
      std::stable_partition(spots_.begin(), spots_.end(),
                            [&](const Spot& s) { return gap(s) >= settings_.hand_room; });
    }
    why_ = spots_.empty() ? "no free spot of the place regions" : "";
    const std::vector<const ActionPath*> later = laterPaths(index);
    std::size_t next_spot = 0;
    int tried = 0, blocking = 0;
    fails_ = {};
    connects_ = 0;
    for (int b = 0; b < settings_.max_batches && next_spot < spots_.size(); ++b) {
      std::vector<Candidate> batch = candidates(index, next_spot);
      if (batch.empty()) break;
      std::vector<Pose> poses;
      for (const Candidate& c : batch) poses.push_back(c.pose);
      PlacingWorld w = placingWorld(index, poses);
      for (std::size_t c = 0; c < batch.size(); ++c)
        batch[c].ghost = w.first_ghost + static_cast<ObjectId>(c);
      // The rest of the plan against every ghost at once, sampled; the kept one is certified.
      ObjectSet others = ~w.ghosts;
      ObjectSet hit;
      for (const ActionPath* p : later) hit |= touched(w, *p, others, false);
      for (const Candidate& c : batch) {
        if (hit.test(static_cast<std::size_t>(c.ghost))) {
          ++blocking;
          continue;
        }
        ++tried;
        if (auto out = attempt(w, index, c, later)) return out;
      }
    }
    if (why_.empty()) {
      why_ = std::to_string(spots_.size()) + " free spots, " + std::to_string(blocking) +
             " of them in the way of the rest of the plan";
      for (int k = 0; k < kStages; ++k)
        if (fails_[k]) why_ += ", " + std::to_string(fails_[k]) + " " + kStageNames[k];
      if (tried == 0 && blocking == 0) why_ += ", none reachable (no IK)";
    }
    return std::nullopt;
  }

  /// What of `w`'s objects outside `ignore` the path touches: sampled, or certified.
  ObjectSet touched(PlacingWorld& w, const ActionPath& p, const ObjectSet& ignore,
                    bool certified) const {
    const collision::Attachment carried{p.object, p.tcp_T_object};
    collision::Attachment lifting = carried;
    lifting.lifting = true;
    ObjectSet out;
    for (std::size_t k = 0; k + 1 < p.waypoints.size(); ++k) {
      const collision::Attachment* held =
          p.carriedOn(k) ? (p.touchesSupport(k) ? &lifting : &carried) : nullptr;
      const collision::MotionCheck check{p.arm, p.waypoints[k], p.waypoints[k + 1],
                                         held,  false,          ignore};
      out |= certified ? w.collision->certifyMotion(check).hits
                       : w.collision->checkMotion(check, settings_.prefilter_resolution).hits;
    }
    return out;
  }

  /// Why a candidate was given up, counted per removal for its "no place" reason.
  enum Stage { kPlace, kDescent, kRetreat, kCarry, kReturn, kInTheWay, kStages };
  static constexpr std::array<const char*, kStages> kStageNames = {
      "the arm or the object in collision there",
      "no certified descent",
      "no certified retreat",
      "no certified carry",
      "no certified way home",
      "in the way of the rest of the plan once certified"};
  mutable std::array<int, kStages> fails_{};
  std::nullopt_t fail(Stage stage) const {
    ++fails_[stage];
    return std::nullopt;
  }
  std::optional<ActionPath> attempt(PlacingWorld& w, std::size_t index, const Candidate& c,
                                    const std::vector<const ActionPath*>& later) const {
    const task::Action& action = *removals_[index].action;
    const ActionPath& path = *action.path;
    const ArmId a = action.arm;
    const JointVector& lift = path.waypoints[path.grasp_index + 1];
    const collision::Attachment carried{action.object, path.tcp_T_object};
    collision::Attachment lowering = carried;
    lowering.lifting = true;
    if (w.collision->checkState({a, c.place, &lowering}).fixed_collision) return fail(kPlace);
    const auto pre = raised(a, c.place, lift_height());
    if (!pre) return fail(kDescent);
    if (!free(w, a, *pre, c.place, &lowering, w.standing)) return fail(kDescent);
    ObjectSet after = w.standing;  // from the release on, the object stands at the ghost
    after.set(static_cast<std::size_t>(c.ghost));
    // The open hand backs off along the approach, or else rises.
    const Pose at = robot::tcpPose(arm(a), c.place);
    std::optional<JointVector> retreat;
    for (const Pose& away : {Pose(at * Eigen::Translation3d(-grasp_.pregrasp_distance, 0.0, 0.0)),
                             Pose(Eigen::Translation3d(0.0, 0.0, lift_height()) * at)})
      if (auto q = robot::inverseKinematicsFrom(arm(a), away, c.place);
          q && free(w, a, c.place, *q, nullptr, after)) {
        retreat = std::move(q);
        break;
      }
    if (!retreat) return fail(kRetreat);
    const std::vector<JointVector> carry_along(path.waypoints.begin() + path.grasp_index + 1,
                                               path.waypoints.begin() + path.release_index + 1);
    const auto carry = route(w, a, lift, *pre, carry_along, true, &carried, w.standing);
    if (!carry) return fail(kCarry);
    const std::vector<JointVector> return_along(path.waypoints.begin() + path.release_index,
                                                path.waypoints.end());
    // Back the way it came, the hand open: over the place, the carry reversed to the lift,
    // down to the pre-grasp where the object stood, and the approach reversed to home.
    std::vector<JointVector> way{*retreat, *pre};
    way.insert(way.end(), carry->rbegin() + 1, carry->rend());
    way.insert(way.end(), path.waypoints.rend() - static_cast<long>(path.grasp_index),
               path.waypoints.rend());
    const auto back_home = route(w, a, *retreat, path.waypoints.back(), return_along, false,
                                 nullptr, after, {std::move(way)});
    if (!back_home) return fail(kReturn);
    ObjectSet only = ~ObjectSet();
    only.reset(static_cast<std::size_t>(c.ghost));
    for (const ActionPath* p : later)
      if (touched(w, *p, only, true).any()) return fail(kInTheWay);

    ActionPath out = path;
    out.waypoints.assign(path.waypoints.begin(), path.waypoints.begin() + path.grasp_index + 2);
    out.waypoints.insert(out.waypoints.end(), carry->begin() + 1, carry->end());
    out.waypoints.push_back(c.place);
    out.release_index = out.waypoints.size() - 1;
    out.waypoints.insert(out.waypoints.end(), back_home->begin(), back_home->end());
    out.place_pose = c.pose;
    return out;
  }

  double lift_height() const {
    return grasp_.robot_lift_height ? world_.robot().lift_height : grasp_.lift_height;
  }

  const collision::CollisionWorld& world_;
  collision::CollisionContext context_;  ///< for world_'s queries
  scene::Dispose dispose_;
  planning::PlannerSettings planner_;
  grasp::GraspSettings grasp_;
  PlacementSettings settings_;
  mutable int connects_ = 0;  ///< RRT-Connect calls for the removal being placed
  std::vector<Removal> removals_;
  std::vector<scene::Object> current_;  ///< every object where it stands after the last step
  ObjectSet placed_;                    ///< objects set down on the table so far
  // Of the removal being placed:
  Pose original_ = Pose::Identity();
  double rest_ = 0.0;
  std::vector<Spot> spots_;
  std::string why_;
};

}  // namespace

RelocationOutcome relocatePlan(const collision::CollisionWorld& world, task::Plan& plan,
                               scene::Dispose dispose, const planning::PlannerSettings& planner,
                               const PlacementSettings& settings) {
  if (dispose == scene::Dispose::Drop || plan.status != task::PlanStatus::Solved) return {};
  DUET_THROW_UNLESS(settings.grid_step > 0.0 && settings.batch > 0 && settings.max_batches > 0 &&
                        settings.yaw_tries > 0,
                    "relocatePlan: expected positive grid step, batch, batches and yaw tries");
  return Relocator(world, plan, dispose, planner, settings).run();
}

}  // namespace duet::placement
