#include "action_tools.hpp"

#include <cmath>

namespace duet::planning::detail {

namespace {

/// Shifts every joint of `q` by the multiple of 2 pi, common to all of `qs`, that brings q
/// closest to `ref` while keeping each of `qs` inside [lo, hi].
void shiftTowards(const JointVector& ref, const JointVector& lo, const JointVector& hi,
                  std::vector<JointVector*> qs) {
  const double two_pi = 2.0 * M_PI;
  for (Eigen::Index j = 0; j < ref.size(); ++j) {
    const double q = (*qs.front())[j];
    const double k = std::round((ref[j] - q) / two_pi);
    for (double cand : {k, k - 1.0, k + 1.0, 0.0}) {
      bool ok = true;
      for (const JointVector* p : qs) {
        const double v = (*p)[j] + cand * two_pi;
        if (v < lo[j] - 1e-12 || v > hi[j] + 1e-12) ok = false;
      }
      if (!ok) continue;
      if (cand != 0.0)
        for (JointVector* p : qs) (*p)[j] += cand * two_pi;
      break;
    }
  }
}

}  // namespace

std::vector<Candidate> prepareCandidates(PlanningWorld& world, ArmId arm, ObjectId object) {
  const JointVector home = world.home(arm), lo = world.lowerLimits(arm),
                    hi = world.upperLimits(arm);
  std::vector<Candidate> out;
  for (auto& g : world.graspCandidates(arm, object)) {
    Candidate c;
    c.grasp = g;
    shiftTowards(home, lo, hi, {&c.grasp.pregrasp, &c.grasp.grasp, &c.grasp.lift});
    c.attachment.object = object;
    c.attachment.tcp_T_object = g.object_T_tcp.inverse();
    c.lifting = c.attachment;
    c.lifting.lifting = true;
    out.push_back(std::move(c));
  }
  return out;
}

ObjectSet keepMask(ObjectId object, const ObjectSet& gone) {
  ObjectSet keep = ~gone;
  if (object >= 0) keep.reset(static_cast<std::size_t>(object));
  return keep;
}

ObjectSet ownObject(ObjectId object) {
  ObjectSet own;
  if (object >= 0) own.set(static_cast<std::size_t>(object));
  return own;
}

void shortcut(PlanningWorld& world, ArmId arm, std::vector<JointVector>& points,
              std::vector<ObjectSet>& labels, const collision::Attachment* attached,
              const ObjectSet& allowed, const ObjectSet& keep, double resolution,
              std::uint64_t* certify_checks) {
  for (std::size_t i = 0; i + 2 < points.size(); ++i) {
    for (std::size_t j = points.size() - 1; j >= i + 2; --j) {
      ObjectSet hits;
      if (certify_checks) {
        if (!certifiedShortcut(world, {arm, points[i], points[j], attached}, allowed, keep,
                               resolution, *certify_checks, hits))
          continue;
      } else {
        const auto r = world.checkMotion({arm, points[i], points[j], attached}, resolution);
        hits = r.hits & keep;
        if (r.fixed_collision || !isSubset(hits, allowed)) continue;
      }
      points.erase(points.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                   points.begin() + static_cast<std::ptrdiff_t>(j));
      labels.erase(labels.begin() + static_cast<std::ptrdiff_t>(i) + 1,
                   labels.begin() + static_cast<std::ptrdiff_t>(j));
      labels[i] = hits;
      break;
    }
  }
}

bool certifiedShortcut(PlanningWorld& world, const collision::MotionCheck& motion,
                       const ObjectSet& allowed, const ObjectSet& keep, double resolution,
                       std::uint64_t& certify_checks, ObjectSet& label) {
  const auto r =
      world.checkMotion({motion.arm, motion.from, motion.to, motion.attached}, resolution);
  if (r.fixed_collision || !isSubset(r.hits & keep, allowed)) return false;
  const auto c = certify(world, {motion.arm, motion.from, motion.to, motion.attached, true, ~keep},
                         certify_checks);
  if (c.fixed_collision || !isSubset(c.hits & keep, allowed)) return false;
  label = c.hits & keep;
  return true;
}

collision::CheckResult certify(PlanningWorld& world, const collision::MotionCheck& motion,
                               std::uint64_t& checks) {
  const std::uint64_t c0 = world.collisionChecks(motion.arm);
  auto r = world.certifyMotion(motion);
  checks += world.collisionChecks(motion.arm) - c0;
  return r;
}

double pathLength(const std::vector<JointVector>& points) {
  double len = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) len += distance(points[i], points[i + 1]);
  return len;
}

}  // namespace duet::planning::detail
