#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "duet/planning/planning_world.hpp"

namespace duet::planning::testing {

/// A PlanningWorld whose "arms" are point robots in the plane (q = (x, y), dof 2) among discs:
/// answers are computed independently of any planning code, so constructed scenes have known
/// blocking sets. A carried disc keeps its offset from the point; it collides with other discs
/// (removable: hits; fixed: fixed collision).
class DiscWorld final : public PlanningWorld {
 public:
  struct Disc {
    double x, y, r;
  };
  struct Arm {
    JointVector lo = Eigen::Vector2d(-1.0, -1.0), hi = Eigen::Vector2d(1.0, 1.0);
    JointVector home = Eigen::Vector2d(-0.9, 0.0), drop = Eigen::Vector2d(-0.9, 0.9);
    /// Approach directions (rad) this arm may grasp from; empty: all of `approach_angles`.
    std::vector<double> approach_angles{0.0, M_PI / 2, M_PI, 3 * M_PI / 2};
  };

  std::vector<Disc> objects, fixed;
  Arm arms[kNumArms];
  double grasp_gap = 0.01, pregrasp_gap = 0.08, lift_gap = 0.03;
  std::uint64_t checks = 0;

  int numObjects() const override { return static_cast<int>(objects.size()); }
  std::string objectName(ObjectId o) const override {
    return std::string("O").append(std::to_string(o + 1));
  }
  int dof(ArmId) const override { return 2; }
  JointVector lowerLimits(ArmId a) const override { return arms[a].lo; }
  JointVector upperLimits(ArmId a) const override { return arms[a].hi; }
  JointVector home(ArmId a) const override { return arms[a].home; }
  JointVector drop(ArmId a) const override { return arms[a].drop; }

  std::vector<grasp::GraspCandidate> graspCandidates(ArmId arm, ObjectId object) override {
    std::vector<grasp::GraspCandidate> out;
    const Disc& d = objects[static_cast<std::size_t>(object)];
    int index = 0;
    for (double a : arms[arm].approach_angles) {
      const Eigen::Vector2d dir(std::cos(a), std::sin(a)), c(d.x, d.y);
      grasp::GraspCandidate g;
      g.grasp_index = index++;
      g.grasp = c + (d.r + grasp_gap) * dir;
      g.pregrasp = c + (d.r + pregrasp_gap) * dir;
      g.lift = c + (d.r + lift_gap) * dir;
      g.object_T_tcp = Pose::Identity();
      g.object_T_tcp.translation() = Eigen::Vector3d(g.grasp[0] - c[0], g.grasp[1] - c[1], 0.0);
      bool ok = true;
      for (const JointVector* q : {&g.grasp, &g.pregrasp, &g.lift})
        for (int j = 0; j < 2; ++j)
          if ((*q)[j] < arms[arm].lo[j] || (*q)[j] > arms[arm].hi[j]) ok = false;
      if (ok && !checkState({arm, g.grasp}).fixed_collision) out.push_back(g);
    }
    return out;
  }

  collision::CheckResult checkState(const collision::StateCheck& check) override {
    const ArmId arm = check.arm;
    const JointVector& q = check.q;
    const collision::Attachment* att = check.attached;
    ++checks;
    collision::CheckResult r;
    for (int j = 0; j < 2; ++j)
      if (q[j] < arms[arm].lo[j] - 1e-9 || q[j] > arms[arm].hi[j] + 1e-9) r.fixed_collision = true;
    const auto inside = [](double x, double y, const Disc& d, double extra) {
      return std::hypot(x - d.x, y - d.y) < d.r + extra;
    };
    for (const Disc& f : fixed)
      if (inside(q[0], q[1], f, 0.0)) r.fixed_collision = true;
    for (std::size_t o = 0; o < objects.size(); ++o)
      if (static_cast<int>(o) != (att ? att->object : -1) && inside(q[0], q[1], objects[o], 0.0))
        r.hits.set(o);
    if (att) {
      const Disc& carried = objects[static_cast<std::size_t>(att->object)];
      const Eigen::Vector3d t = att->tcp_T_object.translation();
      const double cx = q[0] + t.x(), cy = q[1] + t.y();
      for (const Disc& f : fixed)
        if (inside(cx, cy, f, carried.r)) r.fixed_collision = true;
      for (std::size_t o = 0; o < objects.size(); ++o)
        if (static_cast<int>(o) != att->object && inside(cx, cy, objects[o], carried.r))
          r.hits.set(o);
    }
    return r;
  }

  collision::CheckResult checkMotion(const collision::MotionCheck& check,
                                     double resolution) override {
    const JointVector &a = check.from, &b = check.to;
    const double span = (b - a).cwiseAbs().maxCoeff();
    const int steps = std::max(1, static_cast<int>(std::ceil(span / resolution)));
    collision::CheckResult r;
    for (int i = 0; i <= steps; ++i) {
      const JointVector q = a + (b - a) * (static_cast<double>(i) / steps);
      const auto s = checkState({check.arm, q, check.attached});
      r.hits |= s.hits;
      if (s.fixed_collision) {
        r.fixed_collision = true;
        if (check.stop_on_fixed) break;
      }
    }
    return r;
  }

  std::uint64_t collisionChecks() const override { return checks; }

  /// A closed ring of fixed discs around (x, y) at radius `ring`, leaving out the discs whose
  /// angle is within `gap_half` of each of `gaps` (rad).
  void addFixedRing(double x, double y, double ring, double r, std::vector<double> gaps,
                    double gap_half) {
    const int n = static_cast<int>(std::ceil(2 * M_PI * ring / (1.5 * r)));
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n;
      bool skip = false;
      for (double g : gaps)
        if (std::abs(std::remainder(a - g, 2 * M_PI)) < gap_half) skip = true;
      if (!skip) fixed.push_back({x + ring * std::cos(a), y + ring * std::sin(a), r});
    }
  }
};

}  // namespace duet::planning::testing
