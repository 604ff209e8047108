// Independent re-simulation of a plan (the rules are in validator.hpp and docs/validation.md):
// its own forward kinematics over the model's chains and FCL directly. It uses no
// CollisionWorld, planner, grasp, task or execution code.
#include "duet/validate/validator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <utility>

#include "duet/core/error.hpp"
#include "grasp_rule.hpp"
#include "place_rule.hpp"
#include "replay_actions.hpp"
#include "replay_geometry.hpp"
#include "replay_support.hpp"

namespace duet::validate {
namespace {

using detail::ArmAction;
using detail::fmt;
using detail::Geom;
using detail::inQuotes;
using detail::interpolate;

struct Violation {
  double t = 0.0;
  std::string message;
};

/// Rule C's refinement: level l grows moving bodies by sweep_tolerance / 2 / 4^l, for samples
/// 4^l times as dense; a pair still touching at the last level is within 0.03 mm.
constexpr int kLevels = 4;

/// What each arm is doing at one time.
struct ArmState {
  JointVector q;
  const ArmAction* action = nullptr;  // the one whose trajectory has started (the last)
  bool closed = false;                // the hand's preshape
  ObjectId carried = -1;
  const ArmAction* holder = nullptr;  // the action carrying it
};

class Replayer {
 public:
  Replayer(const robot::RobotModel& robot, const scene::Scene& scene, const ReplayPlan& plan,
           const ValidationSettings& settings)
      : robot_(robot), scene_(scene), plan_(plan), settings_(settings) {}

  ValidationResult run() {
    if (plan_.status == "no_solution") {
      result_.note = "no_solution plan: nothing to replay";
      return result_;
    }
    DUET_THROW_UNLESS(settings_.sweep_tolerance > 0.0,
                      "validation settings: sweep_tolerance must be > 0");
    buildGeometry();
    if (collectActions()) return result_;  // structural violation
    detail::checkKinematics(robot_, actions_, settings_,
                            [this](double t, std::string m) { candidate(t, std::move(m)); });
    checkPlacements();
    replay();
    if (result_.valid) checkEnd();
    return result_;
  }

 private:
  void setViolation(std::optional<double> t, const std::string& message) {
    result_.valid = false;
    result_.violation_t = t;
    result_.first_violation = t ? "t=" + fmt(*t) + " s: " + message : message;
  }
  void candidate(double t, std::string message) {
    if (!earliest_ || t < earliest_->t) earliest_ = Violation{t, std::move(message)};
  }
  std::string stepLabel(std::size_t step) const { return "step " + std::to_string(step + 1); }

  double growth(int level) const { return 0.5 * settings_.sweep_tolerance / std::pow(4.0, level); }

  void buildGeometry() {
    for (int level = 0; level < kLevels; ++level)  // moving bodies, grown (rule C, sampling)
      for (int a = 0; a < kNumArms; ++a)
        for (const auto& b : robot_.arms[a].bodies)
          grown_bodies_[level][a].emplace_back(b.name, b.shape, growth(level));
    for (int a = 0; a < kNumArms; ++a) {
      const auto& arm = robot_.arms[a];
      for (const auto& [body, cell] : arm.cell_exclusions) excluded_[a].insert({body, cell});
      self_pairs_[a] = detail::selfPairs(arm);
      const int hand_joint = arm.tip >= 0 ? arm.links[static_cast<std::size_t>(arm.tip)].joint : -2;
      for (const auto& b : arm.bodies)
        rigid_with_hand_[a].push_back(arm.links[static_cast<std::size_t>(b.link)].joint ==
                                      hand_joint);
    }
    table_ = -1;
    for (const auto& c : robot_.cell_bodies) {
      std::string lower = c.name;
      std::transform(lower.begin(), lower.end(), lower.begin(),
                     [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
      if (table_ < 0 && lower.find("table") != std::string::npos)
        table_ = static_cast<int>(fixed_.size());
      fixed_.emplace_back("cell body " + inQuotes(c.name), c.shape, 0.0, c.origin);
    }
    num_cells_ = fixed_.size();
    if (table_ < 0) {
      const auto& t = robot_.table;
      Pose pose = Pose::Identity();
      pose.translation() << 0.5 * (t.x_min + t.x_max), 0.5 * (t.y_min + t.y_max),
          -0.5 * t.thickness;
      table_ = static_cast<int>(fixed_.size());
      fixed_.emplace_back("the table",
                          Shape::box(t.x_max - t.x_min, t.y_max - t.y_min, t.thickness), 0.0, pose);
    }
    for (const auto& f : scene_.fixed)
      fixed_.emplace_back("fixed object " + inQuotes(f.id), f.shape, 0.0, f.pose);
    for (const auto& o : scene_.objects) {
      objects_.emplace_back(o.id, o.shape, 0.0, o.pose);
      for (int level = 0; level < kLevels; ++level)
        grown_carried_[level].emplace_back(o.id, o.shape, growth(level), o.pose);
      lifted_.emplace_back(o.id, o.shape, -settings_.carried_tolerance, o.pose);
    }
  }

  ObjectId objectIndex(const std::string& name) const {
    for (std::size_t i = 0; i < scene_.objects.size(); ++i)
      if (scene_.objects[i].id == name) return static_cast<ObjectId>(i);
    return -1;
  }
  bool isTarget(ObjectId o) const {
    return std::find(scene_.targets.begin(), scene_.targets.end(), o) != scene_.targets.end();
  }

  /// Builds the per-arm action lists; returns true (with the verdict set) on a structural
  /// violation that makes replay meaningless. Other violations become time-stamped candidates.
  bool collectActions() {
    std::map<ObjectId, std::pair<std::size_t, int>> seen;  // object -> its last (action, arm)
    double plan_end = -std::numeric_limits<double>::infinity();
    for (const auto& step : plan_.steps)
      for (const auto& act : step.arms)
        if (act && act->trajectory && !act->trajectory->t.empty())
          plan_end = std::max(plan_end, act->trajectory->t.back());
    for (std::size_t s = 0; s < plan_.steps.size(); ++s) {
      for (int a = 0; a < kNumArms; ++a) {
        const auto& act = plan_.steps[s].arms[a];
        if (!act) continue;
        const std::string where = stepLabel(s) + ": " + armName(a);
        const ObjectId o = objectIndex(act->object);
        DUET_THROW_UNLESS(o >= 0, plan_.source + ": steps[" + std::to_string(s) + "]." +
                                      armName(a) + ".object: '" + act->object +
                                      "' is not a removable object of scene '" + scene_.name + "'");
        DUET_THROW_UNLESS(act->trajectory.has_value(),
                          plan_.source + ": steps[" + std::to_string(s) + "]." + armName(a) +
                              ": no trajectory (an abstract plan cannot be replayed)");
        const ReplayTrajectory& traj = *act->trajectory;
        const auto& arm = robot_.arms[a];
        std::vector<std::string> expected;
        for (const auto& j : arm.joints) expected.push_back(j.name);
        if (traj.joint_names != expected) {
          std::string got, want;
          for (const auto& n : traj.joint_names) got += (got.empty() ? "" : ", ") + n;
          for (const auto& n : expected) want += (want.empty() ? "" : ", ") + n;
          setViolation(std::nullopt, where + " trajectory joint names [" + got +
                                         "] do not match the URDF's [" + want + "]");
          return true;
        }
        for (std::size_t k = 1; k < traj.t.size(); ++k)
          if (!(traj.t[k] > traj.t[k - 1])) {
            setViolation(traj.t[k],
                         where + " trajectory times not increasing at point " + std::to_string(k));
            return true;
          }
        ArmAction aa;
        aa.step = s;
        aa.object = o;
        aa.remove = act->action == "remove";
        aa.traj = &traj;
        aa.t0 = traj.t.front();
        aa.t1 = traj.t.back();
        aa.grasp_t = *act->grasp_t;
        aa.release_t = act->release_t;
        aa.close_t = act->close_t.value_or(aa.grasp_t);
        aa.open_t = act->open_t ? act->open_t : act->release_t;
        constexpr double eps = 1e-9;
        if (aa.grasp_t < aa.t0 - eps || aa.grasp_t > aa.t1 + eps)
          candidate(aa.t0, where + " grasp_t " + fmt(aa.grasp_t) +
                               " s is outside its trajectory [" + fmt(aa.t0) + ", " + fmt(aa.t1) +
                               "] s");
        if (aa.release_t && (*aa.release_t < aa.grasp_t - eps || *aa.release_t > aa.t1 + eps))
          candidate(aa.t0, where + " release_t " + fmt(*aa.release_t) +
                               " s is not between grasp_t and the trajectory's end");
        if (aa.close_t > aa.grasp_t + eps)
          candidate(aa.grasp_t, where + " grasps at " + fmt(aa.grasp_t) +
                                    " s with the hand still open (close_t " + fmt(aa.close_t) +
                                    " s)");
        if (aa.close_t < aa.t0 - eps)
          candidate(aa.t0, where + " close_t " + fmt(aa.close_t) + " s is before its trajectory");
        if (aa.release_t && (!aa.open_t || *aa.open_t < *aa.release_t - eps))
          candidate(aa.open_t ? *aa.open_t : aa.t0,
                    where + " opens the hand before it releases the object");
        if (!aa.remove && aa.release_t)
          candidate(*aa.release_t, where + " releases target " + inQuotes(act->object));
        if (!aa.remove && aa.open_t && *aa.open_t < plan_end - eps)
          candidate(*aa.open_t, where + " opens the hand at " + fmt(*aa.open_t) +
                                    " s while it holds target " + inQuotes(act->object) +
                                    " (the plan ends at " + fmt(plan_end) + " s)");
        if (aa.remove && isTarget(o))
          candidate(aa.t0, where + " removes target " + inQuotes(act->object) +
                               " (targets are grasped and held)");
        if (!aa.remove && !isTarget(o))
          candidate(aa.t0, where + " grasps " + inQuotes(act->object) + ", which is not a target");
        aa.stood = scene_.objects[o].pose;
        if (const auto it = seen.find(o); it != seen.end()) {
          const ArmAction& before = actions_[it->second.second][it->second.first];
          if (!before.place_pose)
            candidate(aa.t0, where + " acts on " + inQuotes(act->object) + " again (first in " +
                                 stepLabel(before.step) + " by " + armName(it->second.second) +
                                 ")");
          else if (aa.grasp_t < *before.release_t - eps)
            candidate(aa.grasp_t, where + " grasps " + inQuotes(act->object) + " at " +
                                      fmt(aa.grasp_t) + " s, before " + stepLabel(before.step) +
                                      " by " + armName(it->second.second) + " sets it down at " +
                                      fmt(*before.release_t) + " s");
          else
            aa.stood = *before.place_pose;
        }
        seen[o] = {actions_[a].size(), a};
        aa.place_pose = act->place_pose;
        if (aa.place_pose && (!aa.remove || !aa.release_t))
          candidate(aa.grasp_t, where + " has a place_pose for " + inQuotes(act->object) +
                                    " but is not a removal that releases it (P1)");
        if (!actions_[a].empty()) {
          const ArmAction& prev = actions_[a].back();
          if (!prev.remove)
            candidate(aa.t0, where + " acts after grasping its target " +
                                 inQuotes(scene_.objects[prev.object].id));
          if (aa.t0 < prev.t1 - eps)
            candidate(aa.t0, where + " trajectory starts before its previous one ends at t=" +
                                 fmt(prev.t1) + " s");
        }
        // The carried object's pose in the hand, from the TCP pose at grasp_t (rule G).
        std::vector<Pose> links;
        detail::linkPoses(arm, interpolate(traj, aa.grasp_t), links);
        const Pose tcp = detail::tcpOf(arm, links);
        aa.tcp_T_object = tcp.inverse() * aa.stood;
        scene::Object standing = scene_.objects[o];
        standing.pose = aa.stood;
        const std::string off = detail::graspProblem(tcp, standing, settings_);
        if (!off.empty())
          candidate(aa.grasp_t, where + " grasps " + inQuotes(act->object) + " with " + off);
        if (aa.place_pose && aa.release_t) {
          detail::linkPoses(arm, interpolate(traj, *aa.release_t), links);
          aa.let_go = detail::tcpOf(arm, links) * aa.tcp_T_object;
        }
        actions_[a].push_back(aa);
      }
    }
    return false;
  }

  /// The state of arm `a` at time t.
  ArmState stateAt(int a, double t) const {
    ArmState s;
    for (const ArmAction& act : actions_[a]) {
      if (act.t0 <= t) s.action = &act;
      if (t >= act.grasp_t && (!act.release_t || t < *act.release_t)) {
        s.carried = act.object;
        s.holder = &act;
      }
      if (t >= act.close_t && (!act.open_t || t < *act.open_t)) s.closed = true;
    }
    s.q = s.action ? interpolate(*s.action->traj, t) : robot_.arms[a].home;
    return s;
  }

  /// Where object o stands at time t: its scene pose until it is grasped, the place_pose of
  /// the action that last released it; none while carried and once dropped.
  const Pose* standing(ObjectId o, double t) const {
    const ArmAction* last = nullptr;
    for (int a = 0; a < kNumArms; ++a)
      for (const ArmAction& act : actions_[a])
        if (act.object == o && t >= act.grasp_t && (!last || act.grasp_t >= last->grasp_t))
          last = &act;
    if (!last) return &scene_.objects[static_cast<std::size_t>(o)].pose;
    if (last->release_t && t >= *last->release_t && last->place_pose) return &*last->place_pose;
    return nullptr;
  }

  /// Places objects_ where they stand at t; `here[o]` says whether o stands.
  void poseObjects(double t, std::vector<char>& here) {
    here.assign(scene_.objects.size(), 0);
    object_at_.resize(scene_.objects.size(), nullptr);
    for (std::size_t o = 0; o < here.size(); ++o) {
      const Pose* at = standing(static_cast<ObjectId>(o), t);
      here[o] = at != nullptr;
      if (at && at != object_at_[o]) objects_[o].place(*at);
      if (at) object_at_[o] = at;
    }
  }

  /// Rule P at each placed removal's release_t: where the object is set down (P1 in
  /// collectActions).
  void checkPlacements() {
    std::vector<char> here;
    for (int a = 0; a < kNumArms; ++a)
      for (const ArmAction& act : actions_[a]) {
        if (!act.place_pose || !act.release_t || !act.remove) continue;
        const double t = *act.release_t;
        const auto& obj = scene_.objects[static_cast<std::size_t>(act.object)];
        const std::string what =
            stepLabel(act.step) + ": " + armName(a) + " sets " + inQuotes(obj.id) + " down ";
        const std::string bad = detail::placeProblem(obj.shape, act.stood, *act.place_pose,
                                                     robot_.table, scene_.place_regions, settings_);
        if (!bad.empty()) {
          candidate(t, what + bad);
          continue;
        }
        const Geom placed(obj.id, obj.shape, 0.0, *act.place_pose);  // P5
        poseObjects(t, here);
        std::string clash;
        for (std::size_t o = 0; o < here.size() && clash.empty(); ++o)
          if (here[o] && static_cast<ObjectId>(o) != act.object && hit(placed, objects_[o]))
            clash = "object " + inQuotes(objects_[o].name);
        for (std::size_t f = 0; f < fixed_.size() && clash.empty(); ++f)
          if (static_cast<int>(f) != table_ && hit(placed, fixed_[f])) clash = fixed_[f].name;
        if (!clash.empty()) {
          candidate(t, what + "touching " + clash + " (P5)");
          continue;
        }
        const Pose& held = *act.let_go;  // P6
        const double off = (held.translation() - act.place_pose->translation()).norm();
        const double turn =
            Eigen::AngleAxisd(act.place_pose->linear().transpose() * held.linear()).angle();
        if (off > settings_.place_tolerance || std::abs(turn) > settings_.place_angle_tolerance)
          candidate(t, stepLabel(act.step) + ": " + armName(a) + " lets " + inQuotes(obj.id) +
                           " go " + fmt(off * 1000, 1) + " mm and " + fmt(std::abs(turn)) +
                           " rad from its place_pose (P6: within " +
                           fmt(settings_.place_tolerance * 1000, 1) + " mm and " +
                           fmt(settings_.place_angle_tolerance) + " rad)");
      }
  }

  bool exists(int a, std::size_t body, bool closed) const {
    const auto p = robot_.arms[a].bodies[body].preshape;
    return p == robot::HandPreshape::Any || (p == robot::HandPreshape::Closed) == closed;
  }

  bool hit(const Geom& x, const Geom& y) { return detail::touch(x, y, result_.pair_checks); }

  /// Rule C at time t with the bodies grown for `level`; returns the first collision found.
  std::optional<std::string> checkAt(double t, int level) {
    auto& arm_bodies = grown_bodies_[level];
    auto& carried = grown_carried_[level];
    std::array<ArmState, kNumArms> st;
    for (int a = 0; a < kNumArms; ++a) {
      st[a] = stateAt(a, t);
      const auto& arm = robot_.arms[a];
      detail::linkPoses(arm, st[a].q, links_);
      for (std::size_t b = 0; b < arm.bodies.size(); ++b) {
        const auto& body = arm.bodies[b];
        arm_bodies[a][b].place(links_[static_cast<std::size_t>(body.link)] * body.origin);
      }
      if (st[a].carried >= 0) {
        const Pose at = detail::tcpOf(arm, links_) * st[a].holder->tcp_T_object;
        carried[st[a].carried].place(at);
        lifted_[st[a].carried].place(at);
        const ArmAction& holder = *st[a].holder;
        const auto near = [&](const Pose& p) {
          return (at.translation() - p.translation()).norm() <= settings_.stand_tolerance;
        };
        near_stand_[a] = near(holder.stood) || (holder.let_go && near(*holder.let_go));
      }
    }
    const auto label = [&](int a) {
      return stepLabel(st[a].action ? st[a].action->step : 0) + ": " + armName(a);
    };
    std::vector<char>& here = here_;
    poseObjects(t, here);
    for (int a = 0; a < kNumArms; ++a) {
      auto& bodies = arm_bodies[a];
      const bool closed = st[a].closed;
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        if (!exists(a, b, closed)) continue;
        for (std::size_t f = 0; f < fixed_.size(); ++f) {  // C1
          if (f < num_cells_ && excluded_[a].count({static_cast<int>(b), static_cast<int>(f)}))
            continue;
          if (hit(bodies[b], fixed_[f]))
            return label(a) + " body " + inQuotes(bodies[b].name) + " hits " + fixed_[f].name;
        }
        for (std::size_t o = 0; o < objects_.size(); ++o)
          if (here[o] && hit(bodies[b], objects_[o]))
            return label(a) + " body " + inQuotes(bodies[b].name) + " hits object " +
                   inQuotes(objects_[o].name) +
                   (st[a].action && st[a].action->object == static_cast<ObjectId>(o) &&
                            t < st[a].action->grasp_t
                        ? " before grasping it"
                        : "");
      }
      for (const auto& [i, j] : self_pairs_[a])  // C2
        if (exists(a, static_cast<std::size_t>(i), closed) &&
            exists(a, static_cast<std::size_t>(j), closed) && hit(bodies[i], bodies[j]))
          return label(a) + " self-collision: " + inQuotes(bodies[i].name) + " and " +
                 inQuotes(bodies[j].name);
      if (st[a].carried >= 0) {  // C4
        const Geom& c = carried[st[a].carried];
        for (std::size_t f = 0; f < fixed_.size(); ++f) {
          const bool table = static_cast<int>(f) == table_;
          if (table && near_stand_[a] ? hit(lifted_[st[a].carried], fixed_[f]) : hit(c, fixed_[f]))
            return label(a) + ": carried object " + inQuotes(c.name) + " hits " + fixed_[f].name;
        }
        for (std::size_t o = 0; o < objects_.size(); ++o)
          if (here[o] && hit(c, objects_[o]))
            return label(a) + ": carried object " + inQuotes(c.name) + " hits object " +
                   inQuotes(objects_[o].name);
        for (std::size_t b = 0; b < bodies.size(); ++b)
          if (!rigid_with_hand_[a][b] && exists(a, b, closed) && hit(c, bodies[b]))
            return label(a) + ": carried object " + inQuotes(c.name) + " hits its arm's body " +
                   inQuotes(bodies[b].name);
      }
    }
    const std::string both = stepLabel(std::max(st[0].action ? st[0].action->step : 0,
                                                st[1].action ? st[1].action->step : 0)) +
                             ": ";
    for (std::size_t i = 0; i < arm_bodies[0].size(); ++i) {  // C3
      if (!exists(0, i, st[0].closed)) continue;
      for (std::size_t j = 0; j < arm_bodies[1].size(); ++j)
        if (exists(1, j, st[1].closed) && hit(arm_bodies[0][i], arm_bodies[1][j]))
          return both + "R1 body " + inQuotes(arm_bodies[0][i].name) + " hits R2 body " +
                 inQuotes(arm_bodies[1][j].name);
    }
    for (int a = 0; a < kNumArms; ++a) {
      const int other = 1 - a;
      if (st[other].carried < 0) continue;
      const Geom& c = carried[st[other].carried];
      for (std::size_t b = 0; b < arm_bodies[a].size(); ++b)
        if (exists(a, b, st[a].closed) && hit(arm_bodies[a][b], c))
          return both + armName(a) + " body " + inQuotes(arm_bodies[a][b].name) + " hits object " +
                 inQuotes(c.name) + " carried by " + armName(other);
    }
    if (st[0].carried >= 0 && st[1].carried >= 0 &&
        hit(carried[st[0].carried], carried[st[1].carried]))
      return both + "object " + inQuotes(carried[st[0].carried].name) +
             " carried by R1 hits object " + inQuotes(carried[st[1].carried].name) +
             " carried by R2";
    return std::nullopt;
  }

  /// The sample times: every point and event, each interval split so that no body point (nor a
  /// carried object) moves more than sweep_tolerance within it. Over an interval from q with
  /// travel dq, a point r_j(q) from joint j's axis stays within r_j(q) + sum_k>j |dq_k| L_k of
  /// it (L: leverBounds), so it moves at most sum_j |dq_j| (r_j(q) + sum_k>j |dq_k| L_k).
  std::vector<double> sampleTimes(double end) const {
    std::vector<double> times{0.0, end};
    for (int a = 0; a < kNumArms; ++a) {
      const auto& arm = robot_.arms[a];
      const auto dof = static_cast<std::size_t>(arm.dof());
      for (const ArmAction& act : actions_[a]) {
        const double object_radius =
            detail::boundingRadius(scene_.objects[static_cast<std::size_t>(act.object)].shape);
        const std::vector<double> lever =
            detail::leverBounds(arm, act.tcp_T_object.translation().norm() + object_radius);
        const ReplayTrajectory& tr = *act.traj;
        // Each event (the hand closing, grasping, releasing, opening) is sampled just before
        // it too: a sample stands for the instants around it, and the state changes there.
        const auto event = [&](double e) {
          times.push_back(e);
          times.push_back(std::max(0.0, e - 1e-9));
        };
        for (double e : {act.grasp_t, act.close_t}) event(e);
        for (const auto& e : {act.release_t, act.open_t})
          if (e) event(*e);
        for (std::size_t k = 0; k < tr.t.size(); ++k) {
          times.push_back(tr.t[k]);
          if (k + 1 == tr.t.size()) break;
          const std::vector<double> r =
              detail::axisDistances(arm, tr.q[k], act.tcp_T_object, object_radius);
          double travel = 0.0, beyond = 0.0;  // beyond: sum over later joints of |dq| L
          for (std::size_t j = dof; j-- > 0;) {
            const double dq = std::abs(tr.q[k + 1][static_cast<Eigen::Index>(j)] -
                                       tr.q[k][static_cast<Eigen::Index>(j)]);
            travel += dq * (r[j] + beyond);
            beyond += dq * lever[j];
          }
          const double pieces = std::ceil(travel / settings_.sweep_tolerance);
          DUET_THROW_UNLESS(times.size() + pieces < 5e7,
                            plan_.source + ": the plan moves too far to replay");
          for (int i = 1; i < static_cast<int>(pieces); ++i)
            times.push_back(tr.t[k] + (tr.t[k + 1] - tr.t[k]) * i / pieces);
        }
      }
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(),
                            [](double x, double y) { return std::abs(x - y) < 1e-12; }),
                times.end());
    return times;
  }

  std::optional<std::string> check(double t, int level) {
    ++result_.samples_checked;
    return checkAt(t, level);
  }

  /// [a, b] moves no body point more than sweep_tolerance / 4^level, and a grown check at one of
  /// its ends (`at_a`, `at_b`) found a collision: it is split in 4 and its pieces checked with
  /// bodies grown 4 times less, down to the last level, where a collision is reported.
  std::optional<Violation> refine(double a, double b, int level,
                                  const std::optional<std::string>& at_a,
                                  const std::optional<std::string>& at_b) {
    if (level + 1 == kLevels) return at_a ? Violation{a, *at_a} : Violation{b, *at_b};
    std::optional<std::string> left = at_a ? check(a, level + 1) : std::nullopt;
    for (int i = 1; i <= 4; ++i) {
      const double s = i == 4 ? b : a + (b - a) * i / 4.0;
      std::optional<std::string> right = check(s, level + 1);
      if (left || right)
        if (auto v = refine(a + (b - a) * (i - 1) / 4.0, s, level + 1, left, right)) return v;
      left = std::move(right);
    }
    return std::nullopt;
  }

  void replay() {
    double end = 0.0;
    for (int a = 0; a < kNumArms; ++a)
      for (const ArmAction& act : actions_[a]) end = std::max(end, act.t1);
    result_.duration = end;
    const std::vector<double> times = sampleTimes(end);
    std::optional<std::string> previous = check(times.front(), 0);
    std::optional<Violation> found;
    if (previous && times.size() == 1) found = Violation{times.front(), *previous};
    for (std::size_t k = 1; k < times.size() && !found; ++k) {
      if (earliest_ && times[k - 1] > earliest_->t) break;
      std::optional<std::string> here = check(times[k], 0);
      if (previous || here) found = refine(times[k - 1], times[k], 0, previous, here);
      previous = std::move(here);
    }
    if (found && !(earliest_ && earliest_->t <= found->t)) {
      setViolation(found->t, found->message);
      return;
    }
    if (earliest_) setViolation(earliest_->t, earliest_->message);
  }

  void checkEnd() {
    for (ObjectId target : scene_.targets) {
      const std::string name = inQuotes(scene_.objects[static_cast<std::size_t>(target)].id);
      int holder = -1;
      for (int a = 0; a < kNumArms; ++a)
        for (const ArmAction& act : actions_[a])
          if (act.object == target && !act.remove && !act.release_t) holder = a;
      if (holder < 0) {
        setViolation(std::nullopt, "at the end: target " + name + " is not held by any arm");
        return;
      }
      const auto assigned = scene_.assign.find(target);
      if (assigned != scene_.assign.end() && assigned->second != holder) {
        setViolation(std::nullopt, "at the end: target " + name + " is held by " + armName(holder) +
                                       ", assigned to " + armName(assigned->second));
        return;
      }
    }
  }

  const robot::RobotModel& robot_;
  const scene::Scene& scene_;
  const ReplayPlan& plan_;
  const ValidationSettings& settings_;
  ValidationResult result_;
  std::optional<Violation> earliest_;
  std::array<std::vector<ArmAction>, kNumArms> actions_;
  std::array<std::array<std::vector<Geom>, kNumArms>, kLevels> grown_bodies_;  // growth(level)
  std::array<std::set<std::pair<int, int>>, kNumArms> excluded_;
  std::array<std::vector<std::pair<int, int>>, kNumArms> self_pairs_;
  std::array<std::vector<char>, kNumArms> rigid_with_hand_;
  std::array<bool, kNumArms> near_stand_{};
  std::vector<Geom> fixed_;  // cell bodies first, then the table if the cell has none, then fixed
  std::size_t num_cells_ = 0;
  int table_ = -1;
  std::vector<Geom> objects_, lifted_;  // objects_: where they stand (object_at_)
  std::vector<const Pose*> object_at_;
  std::vector<char> here_;
  std::array<std::vector<Geom>, kLevels> grown_carried_;  // growth(level)
  std::vector<Pose> links_;
};

}  // namespace

std::string ValidationResult::summary() const {
  std::string s = std::to_string(samples_checked) + " samples over " + fmt(duration) + " s, " +
                  std::to_string(pair_checks) + " shape pairs tested";
  if (!note.empty()) s += " (" + note + ")";
  return s;
}

ValidationResult validatePlan(const robot::RobotModel& robot, const scene::Scene& scene,
                              const ReplayPlan& plan, const ValidationSettings& settings) {
  return Replayer(robot, scene, plan, settings).run();
}

}  // namespace duet::validate
