// Independent re-simulation of a plan: its own forward kinematics over the model's chains and
// FCL directly. It uses no CollisionWorld, planner, task or execution code.
#include "duet/validate/validator.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <utility>

#include "duet/core/error.hpp"

namespace duet::validate {
namespace {

std::string fmt(double v, int digits = 3) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

std::shared_ptr<fcl::CollisionGeometryd> makeShape(const Shape& s, double shrink) {
  constexpr double kMin = 1e-4;
  const auto& d = s.dims;
  switch (s.type) {
    case ShapeType::Box:
      return std::make_shared<fcl::Boxd>(std::max(kMin, d.x() - 2 * shrink),
                                         std::max(kMin, d.y() - 2 * shrink),
                                         std::max(kMin, d.z() - 2 * shrink));
    case ShapeType::Cylinder:
      return std::make_shared<fcl::Cylinderd>(std::max(kMin, d.x() - shrink),
                                              std::max(kMin, d.y() - 2 * shrink));
    case ShapeType::Capsule:
      return std::make_shared<fcl::Capsuled>(std::max(kMin, d.x() - shrink), d.y());
    case ShapeType::Sphere:
      return std::make_shared<fcl::Sphered>(std::max(kMin, d.x() - shrink));
  }
  return nullptr;
}

/// Radius of a sphere around the shape's centre that contains it.
double boundingRadius(const Shape& s) {
  const auto& d = s.dims;
  switch (s.type) {
    case ShapeType::Box:
      return 0.5 * d.norm();
    case ShapeType::Cylinder:
      return std::hypot(d.x(), 0.5 * d.y());
    case ShapeType::Capsule:
      return d.x() + 0.5 * d.y();
    case ShapeType::Sphere:
      return d.x();
  }
  return 0.0;
}

/// A grasp frame may lie this far (m) outside the object's bounding sphere.
constexpr double kGraspSlack = 0.05;

/// One collision shape placed in the world.
struct Geom {
  std::string name;
  std::shared_ptr<fcl::CollisionGeometryd> shape;
  std::unique_ptr<fcl::CollisionObjectd> object;

  Geom(std::string n, const Shape& s, double shrink, const Pose& pose = Pose::Identity())
      : name(std::move(n)),
        shape(makeShape(s, shrink)),
        object(std::make_unique<fcl::CollisionObjectd>(shape)) {
    place(pose);
  }
  void place(const Pose& pose) {
    object->setTransform(pose.rotation(), pose.translation());
    object->computeAABB();
  }
};

/// The validator's own forward kinematics (ArmModel's documented chain semantics): joint frame
/// j = frame j-1 * origin_j * Rot(axis_j, q_j), frame -1 = base_pose; link = frame * offset.
void linkPoses(const robot::ArmModel& arm, const JointVector& q, std::vector<Pose>& links) {
  std::vector<Pose> frames(arm.joints.size());
  Pose current = arm.base_pose;
  for (std::size_t j = 0; j < arm.joints.size(); ++j) {
    current = current * arm.joints[j].origin;
    current.rotate(
        Eigen::AngleAxisd(q[static_cast<Eigen::Index>(j)], arm.joints[j].axis.normalized()));
    frames[j] = current;
  }
  links.resize(arm.links.size());
  for (std::size_t l = 0; l < arm.links.size(); ++l) {
    const auto& link = arm.links[l];
    links[l] = (link.joint < 0 ? arm.base_pose : frames[static_cast<std::size_t>(link.joint)]) *
               link.offset;
  }
}

Pose tcpOf(const robot::ArmModel& arm, const std::vector<Pose>& links) {
  return links[static_cast<std::size_t>(arm.tip)] * arm.tip_to_tcp;
}

JointVector interpolate(const ReplayTrajectory& traj, double t) {
  if (t <= traj.t.front()) return traj.q.front();
  if (t >= traj.t.back()) return traj.q.back();
  const auto it = std::upper_bound(traj.t.begin(), traj.t.end(), t);
  const std::size_t k = static_cast<std::size_t>(it - traj.t.begin());
  const double u = (t - traj.t[k - 1]) / (traj.t[k] - traj.t[k - 1]);
  return traj.q[k - 1] + u * (traj.q[k] - traj.q[k - 1]);
}

/// One action of one arm, on the plan's clock.
struct ArmAction {
  std::size_t step = 0;
  ObjectId object = -1;
  bool remove = true;
  const ReplayTrajectory* traj = nullptr;
  double t0 = 0.0, t1 = 0.0, grasp_t = 0.0;
  std::optional<double> release_t;
  Pose tcp_T_object = Pose::Identity();
};

struct Violation {
  double t = 0.0;
  std::string message;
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
    buildGeometry();
    if (collectActions()) return result_;  // structural violation
    checkKinematics();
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

  void buildGeometry() {
    for (int a = 0; a < kNumArms; ++a) {
      for (const auto& b : robot_.arms[a].bodies) arm_bodies_[a].emplace_back(b.name, b.shape, 0.0);
      for (const auto& [body, cell] : robot_.arms[a].cell_exclusions)
        excluded_[a].insert({body, cell});
    }
    bool has_table = false;
    for (const auto& c : robot_.cell_bodies) {
      std::string lower = c.name;
      std::transform(lower.begin(), lower.end(), lower.begin(),
                     [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
      has_table = has_table || lower.find("table") != std::string::npos;
      fixed_.emplace_back("cell body " + inQuotes(c.name), c.shape, 0.0, c.origin);
    }
    num_cells_ = fixed_.size();
    if (!has_table) {
      const auto& t = robot_.table;
      Pose pose = Pose::Identity();
      pose.translation() << 0.5 * (t.x_min + t.x_max), 0.5 * (t.y_min + t.y_max),
          -0.5 * t.thickness;
      fixed_.emplace_back("the table",
                          Shape::box(t.x_max - t.x_min, t.y_max - t.y_min, t.thickness), 0.0, pose);
    }
    for (const auto& f : scene_.fixed)
      fixed_.emplace_back("fixed object " + inQuotes(f.id), f.shape, 0.0, f.pose);
    for (const auto& o : scene_.objects) {
      objects_.emplace_back(o.id, o.shape, 0.0, o.pose);
      carried_.emplace_back(o.id, o.shape, settings_.carried_tolerance, o.pose);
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
    std::map<ObjectId, std::pair<std::size_t, int>> seen;  // object -> (step, arm)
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
        constexpr double eps = 1e-9;
        if (aa.grasp_t < aa.t0 - eps || aa.grasp_t > aa.t1 + eps)
          candidate(aa.t0, where + " grasp_t " + fmt(aa.grasp_t) +
                               " s is outside its trajectory [" + fmt(aa.t0) + ", " + fmt(aa.t1) +
                               "] s");
        if (aa.release_t && (*aa.release_t < aa.grasp_t - eps || *aa.release_t > aa.t1 + eps))
          candidate(aa.t0, where + " release_t " + fmt(*aa.release_t) +
                               " s is not between grasp_t and the trajectory's end");
        if (!aa.remove && aa.release_t)
          candidate(*aa.release_t, where + " releases target " + inQuotes(act->object));
        if (aa.remove && isTarget(o))
          candidate(aa.t0, where + " removes target " + inQuotes(act->object) +
                               " (targets are grasped and held)");
        if (!aa.remove && !isTarget(o))
          candidate(aa.t0, where + " grasps " + inQuotes(act->object) + ", which is not a target");
        if (const auto it = seen.find(o); it != seen.end())
          candidate(aa.t0, where + " acts on " + inQuotes(act->object) + " again (first in " +
                               stepLabel(it->second.first) + " by " + armName(it->second.second) +
                               ")");
        else
          seen[o] = {s, a};
        if (!actions_[a].empty()) {
          const ArmAction& prev = actions_[a].back();
          if (!prev.remove)
            candidate(aa.t0, where + " acts after grasping its target " +
                                 inQuotes(scene_.objects[prev.object].id));
          if (aa.t0 < prev.t1 - eps)
            candidate(aa.t0, where + " trajectory starts before its previous one ends at t=" +
                                 fmt(prev.t1) + " s");
        }
        // The carried object's pose in the hand, from the TCP pose at grasp_t.
        std::vector<Pose> links;
        linkPoses(arm, interpolate(traj, aa.grasp_t), links);
        aa.tcp_T_object = tcpOf(arm, links).inverse() * scene_.objects[o].pose;
        const double reach = aa.tcp_T_object.translation().norm();
        if (reach > boundingRadius(scene_.objects[o].shape) + kGraspSlack)
          candidate(aa.grasp_t, where + " grasps " + inQuotes(act->object) + " with its TCP " +
                                    fmt(reach) + " m from the object's centre");
        actions_[a].push_back(aa);
      }
    }
    return false;
  }

  void checkKinematics() {
    for (int a = 0; a < kNumArms; ++a) {
      const auto& arm = robot_.arms[a];
      JointVector previous = arm.home;
      for (const ArmAction& act : actions_[a]) {
        const ReplayTrajectory& tr = *act.traj;
        const std::string where = stepLabel(act.step) + ": " + armName(a);
        if (previous.size() == tr.q.front().size()) {
          const double jump = (tr.q.front() - previous).cwiseAbs().maxCoeff();
          if (jump > settings_.continuity_tolerance)
            candidate(act.t0, where + " trajectory starts " + fmt(jump, 4) +
                                  " rad away from where the arm is");
        }
        for (std::size_t k = 0; k < tr.t.size(); ++k) {
          for (int j = 0; j < arm.dof(); ++j) {
            const auto& lim = arm.joints[static_cast<std::size_t>(j)].limits;
            const double v = tr.q[k][j];
            if (v < lim.lower - settings_.position_tolerance ||
                v > lim.upper + settings_.position_tolerance) {
              candidate(tr.t[k], where + " joint " + inQuotes(arm.joints[j].name) + " at " +
                                     fmt(v, 4) + " rad is outside its limits [" +
                                     fmt(lim.lower, 4) + ", " + fmt(lim.upper, 4) + "]");
              break;
            }
            if (k == 0) continue;
            const double speed = std::abs(v - tr.q[k - 1][j]) / (tr.t[k] - tr.t[k - 1]);
            if (speed > lim.max_velocity * (1 + settings_.velocity_tolerance) + 1e-6) {
              candidate(tr.t[k - 1], where + " joint " + inQuotes(arm.joints[j].name) +
                                         " moves at " + fmt(speed, 4) + " rad/s, limit " +
                                         fmt(lim.max_velocity, 4) + " rad/s");
              break;
            }
          }
        }
        previous = tr.q.back();
      }
    }
  }

  bool hit(const Geom& a, const Geom& b) {
    if (!a.object->getAABB().overlap(b.object->getAABB())) return false;
    ++result_.pair_checks;
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(a.object.get(), b.object.get(), request, result);
    return result.isCollision();
  }

  /// The arm's action whose trajectory has started by t (the last such), or null.
  const ArmAction* activeAction(int a, double t) const {
    const ArmAction* out = nullptr;
    for (const ArmAction& act : actions_[a])
      if (act.t0 <= t) out = &act;
    return out;
  }

  /// Checks the world at time t; returns the first collision found.
  std::optional<std::string> checkAt(double t) {
    std::array<JointVector, kNumArms> q;
    std::array<int, kNumArms> carried{-1, -1};
    std::array<ObjectId, kNumArms> own{-1, -1};  // the object of the current (or held) action
    std::array<std::size_t, kNumArms> step{0, 0};
    std::vector<char> present(scene_.objects.size(), 1);
    for (int a = 0; a < kNumArms; ++a)
      for (const ArmAction& act : actions_[a]) {
        if (act.remove && act.release_t && t >= *act.release_t) present[act.object] = 0;
        if (t >= act.grasp_t && (!act.release_t || t < *act.release_t)) {
          carried[a] = act.object;
          present[act.object] = 0;
        }
      }
    for (int a = 0; a < kNumArms; ++a) {
      const auto& arm = robot_.arms[a];
      const ArmAction* act = activeAction(a, t);
      q[a] = act ? interpolate(*act->traj, t) : arm.home;
      if (act) {
        step[a] = act->step;
        if (t <= act->t1 || !act->remove) own[a] = act->object;
      }
      linkPoses(arm, q[a], links_);
      for (std::size_t b = 0; b < arm.bodies.size(); ++b) {
        const auto& body = arm.bodies[b];
        arm_bodies_[a][b].place(body.link < 0
                                    ? body.origin
                                    : links_[static_cast<std::size_t>(body.link)] * body.origin);
      }
      if (carried[a] >= 0) {
        const ArmAction* holder = nullptr;
        for (const ArmAction& x : actions_[a])
          if (x.object == carried[a]) holder = &x;
        carried_[carried[a]].place(tcpOf(arm, links_) * holder->tcp_T_object);
      }
    }
    auto label = [&](int a) { return stepLabel(step[a]) + ": " + armName(a); };
    for (int a = 0; a < kNumArms; ++a) {
      auto& bodies = arm_bodies_[a];
      for (std::size_t b = 0; b < bodies.size(); ++b) {
        for (std::size_t f = 0; f < fixed_.size(); ++f) {
          if (f < num_cells_ && excluded_[a].count({static_cast<int>(b), static_cast<int>(f)}))
            continue;
          if (hit(bodies[b], fixed_[f]))
            return label(a) + " body " + inQuotes(bodies[b].name) + " hits " + fixed_[f].name;
        }
      }
      for (const auto& [i, j] : robot_.arms[a].self_pairs)
        if (hit(bodies[static_cast<std::size_t>(i)], bodies[static_cast<std::size_t>(j)]))
          return label(a) + " self-collision: " + inQuotes(bodies[i].name) + " and " +
                 inQuotes(bodies[j].name);
      for (std::size_t o = 0; o < objects_.size(); ++o) {
        if (!present[o] || static_cast<ObjectId>(o) == own[a]) continue;
        for (auto& body : bodies)
          if (hit(body, objects_[o]))
            return label(a) + " body " + inQuotes(body.name) + " hits object " +
                   inQuotes(objects_[o].name);
      }
      if (carried[a] >= 0) {
        Geom& c = carried_[carried[a]];
        for (const auto& f : fixed_)
          if (hit(c, f))
            return label(a) + ": carried object " + inQuotes(c.name) + " hits " + f.name;
        for (std::size_t o = 0; o < objects_.size(); ++o)
          if (present[o] && hit(c, objects_[o]))
            return label(a) + ": carried object " + inQuotes(c.name) + " hits object " +
                   inQuotes(objects_[o].name);
      }
    }
    const std::string both = stepLabel(std::max(step[0], step[1])) + ": ";
    for (auto& b1 : arm_bodies_[0]) {
      for (auto& b2 : arm_bodies_[1])
        if (hit(b1, b2))
          return both + "R1 body " + inQuotes(b1.name) + " hits R2 body " + inQuotes(b2.name);
    }
    for (int a = 0; a < kNumArms; ++a) {
      const int other = 1 - a;
      if (carried[other] < 0) continue;
      Geom& c = carried_[carried[other]];
      for (auto& body : arm_bodies_[a])
        if (hit(body, c))
          return both + armName(a) + " body " + inQuotes(body.name) + " hits object " +
                 inQuotes(c.name) + " carried by " + armName(other);
    }
    if (carried[0] >= 0 && carried[1] >= 0 && hit(carried_[carried[0]], carried_[carried[1]]))
      return both + "object " + inQuotes(carried_[carried[0]].name) +
             " carried by R1 hits object " + inQuotes(carried_[carried[1]].name) + " carried by R2";
    return std::nullopt;
  }

  void replay() {
    double end = 0.0;
    std::vector<double> times;
    for (int a = 0; a < kNumArms; ++a)
      for (const ArmAction& act : actions_[a]) {
        end = std::max(end, act.t1);
        times.insert(times.end(), act.traj->t.begin(), act.traj->t.end());
        times.push_back(act.grasp_t);
        if (act.release_t) times.push_back(*act.release_t);
      }
    result_.duration = end;
    DUET_THROW_UNLESS(end / settings_.sample_period < 5e7,
                      plan_.source + ": plan lasts " + fmt(end) + " s, too long to replay");
    DUET_THROW_UNLESS(settings_.sample_period > 0.0,
                      "validation settings: sample_period must be > 0");
    for (double t = 0.0; t < end; t += settings_.sample_period) times.push_back(t);
    times.push_back(0.0);
    times.push_back(end);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(),
                            [](double x, double y) { return std::abs(x - y) < 1e-12; }),
                times.end());
    for (double t : times) {
      if (earliest_ && t > earliest_->t) break;
      ++result_.samples_checked;
      if (auto v = checkAt(t)) {
        setViolation(t, *v);
        return;
      }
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
  std::array<std::vector<Geom>, kNumArms> arm_bodies_;
  std::array<std::set<std::pair<int, int>>, kNumArms> excluded_;
  std::vector<Geom> fixed_;  // cell bodies first, then the table if the cell has none, then fixed
  std::size_t num_cells_ = 0;
  std::vector<Geom> objects_, carried_;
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
