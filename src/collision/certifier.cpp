// Continuous certification (CollisionWorld::certifyMotion): conservative advancement along a
// straight joint-space motion, with the clearance oracle (clearance.cpp) and the motion bounds
// (motion_bounds.cpp).

#include <algorithm>
#include <cmath>

#include "clearance.hpp"
#include "duet/collision/collision_world.hpp"
#include "duet/core/error.hpp"
#include "motion_bounds.hpp"
#include "posing.hpp"

namespace duet::collision {
namespace detail {
namespace {

/// At the posed configuration of a motion with the sweeps in its state: adds the removable
/// objects within the margin to `out.hits` and sets out.fixed_collision (fixed geometry is
/// skipped once it is set); returns how far (in motion parameter, at most `limit`) the motion
/// can advance before anything not yet reported could be touched.
double advance(Query& q, ArmId arm, CheckResult& out, double limit) {
  const CollisionModel::Data& m = q.m;
  ArmState& d = q.posed(arm);
  const ArmBodies& k = *d.model;
  const double margin = m.settings.certify_margin;
  double step = limit;
  const double d_max = d.max_sweep;
  d.limiter = {nullptr, nullptr};
  // One pair: contact, or a step bound from its clearance (sweep: the pair's relative one).
  const auto pair = [&](const Body& x, const Body& y, double sweep, const Approach& a) {
    if (sweep <= 0.0) return q.touch(x, y);  // they keep their distance: decide as checkState
    const double c = clearance(x, y, step * sweep, margin, q.fcl);
    if (c < 0.0) return true;
    if (!(c < step * sweep)) return false;
    // The directional bound costs more than the generic one: pairs of the arm (often at a
    // fixed distance) always try it, an obstacle only when it limited the previous step too.
    const auto key = std::make_pair(&x, &y);
    double f = c / sweep;
    if (a.relative || key == d.last_limiter) f = std::max(f, directionalStep(d, x, y, a, limit));
    if (f < step) {
      step = f;
      d.limiter = key;
    }
    return false;
  };
  const std::size_t dof = d.travel.size();
  const auto bodyApproach = [&](std::size_t i, int first, int skip) {
    return Approach{d.growth.data() + static_cast<std::size_t>(k.group_of[i]) * dof, first,
                    k.body_joint[i], skip, static_cast<int>(i)};
  };
  const int carried_index = static_cast<int>(d.bodies.size());
  const Approach carried_approach{d.carried_growth.data(), 0, k.tip_joint, -1, carried_index};
  const Approach lifted_approach{d.carried_growth.data(), 0, k.tip_joint, -1, carried_index + 1};
  // A static obstacle against every body (and the carried object); true on contact. The
  // table (`is_table`) meets a lifted object as the exact table against the shrunk object.
  const auto obstacle = [&](const Body& y, bool is_table, const char* excluded, int n_cells) {
    const double margin2 = margin * margin;
    // Far from it: g > margin and g >= step * sweep, compared squared.
    const auto far = [&](double g2, double sweep) {
      return g2 > margin2 && g2 >= (step * sweep) * (step * sweep);
    };
    if (far(aabbGapSquared(d.box, y.box), d_max)) return false;
    // A group's box bounds its bodies' clearance: skip groups that cannot shorten the step.
    for (std::size_t g = 0; g < k.groups.size(); ++g) {
      if (far(aabbGapSquared(d.group_box[g], y.box), d.group_sweep[g])) continue;
      for (int i : k.groups[g].members)
        if (!(excluded &&
              excluded[static_cast<std::size_t>(i) * static_cast<std::size_t>(n_cells)]) &&
            pair(d.bodies[i], y, d.group_sweep[g],
                 bodyApproach(static_cast<std::size_t>(i), 0, -1)))
          return true;
    }
    if (!d.carried) return false;
    return is_table && d.lifted ? pair(*d.lifted, m.exact_table, d.carried_sweep, lifted_approach)
                                : pair(*d.carried, y, d.carried_sweep, carried_approach);
  };
  if (!out.fixed_collision) {
    const int n_cells = static_cast<int>(m.cells.size());
    bool fixed = false;
    for (int c = 0; c < n_cells && !fixed; ++c)
      fixed = obstacle(m.cells[c], c == m.table, k.cell_excluded.data() + c, n_cells);
    for (std::size_t f = 0; f < m.fixed.size() && !fixed; ++f)
      fixed = obstacle(m.fixed[f], false, nullptr, 0);
    // The parked arm as a whole first: it is rarely near.
    const bool parked = k.parked && !k.parked->empty();
    const double parked_gap = parked ? aabbGap(d.box, k.parked_box) : 1e300;
    if (parked_gap <= margin || parked_gap < step * d_max)
      for (std::size_t p = 0; p < k.parked->size() && !fixed; ++p)
        fixed = obstacle((*k.parked)[p], false, nullptr, 0);
    // Self pairs: the distal body approaches the proximal one through the joints between;
    // a first joint the proximal body lies on the axis of turns it into itself.
    const auto after = [&](std::size_t j) {
      const int first = k.body_joint[j] + 1;
      return std::make_pair(first, k.on_next_axis[j] ? first : -1);
    };
    for (std::size_t n = 0; n < k.self_pairs.size() && !fixed; ++n) {
      auto [i, j] = k.self_pairs[n];
      if (k.body_joint[i] < k.body_joint[j]) std::swap(i, j);  // i distal
      const auto [first, skip] = after(static_cast<std::size_t>(j));
      Approach a = bodyApproach(static_cast<std::size_t>(i), first, skip);
      a.relative = true;
      fixed = pair(d.bodies[i], d.bodies[j], d.self_sweep[n], a);
    }
    if (d.carried)
      for (std::size_t i = 0; i < d.bodies.size() && !fixed; ++i)
        if (!k.holds[i]) {
          const auto [first, skip] = after(i);
          fixed = pair(
              *d.carried, d.bodies[i], d.carried_rel[i],
              Approach{d.carried_growth.data(), first, k.tip_joint, skip, carried_index, true});
        }
    out.fixed_collision = fixed;
  }
  if (m.object_grid.used()) {
    // The objects `obstacle` does not pass over at the largest step (`limit`): within a
    // group's sweep or the margin of its box, or the carried object's of its box.
    const double grow = (1.0 + 1e-9) * limit;
    ObjectSet near;
    for (std::size_t g = 0; g < k.groups.size(); ++g)
      m.object_grid.collect(d.group_box[g], std::max(margin, grow * d.group_sweep[g]) + 1e-12,
                            near);
    if (d.carried)
      m.object_grid.collect(d.carried->box, std::max(margin, grow * d.carried_sweep) + 1e-12, near);
    near &= ~out.hits;
    if (d.carried_id >= 0) near.reset(static_cast<std::size_t>(d.carried_id));
    for (std::size_t o = near._Find_first(); o < near.size(); o = near._Find_next(o))
      if (obstacle(m.removable[o], false, nullptr, 0)) out.hits.set(o);
  } else {
    for (int o = 0; o < static_cast<int>(m.removable.size()); ++o) {
      if (o == d.carried_id || out.hits.test(o)) continue;
      if (obstacle(m.removable[o], false, nullptr, 0)) out.hits.set(o);
    }
  }
  d.last_limiter = d.limiter;
  return step;
}

}  // namespace

double carriedExtra(const CollisionModel::Data& m, const Attachment* attached) {
  if (!attached || attached->object < 0 || attached->object >= static_cast<int>(m.removable.size()))
    return 0.0;
  return attached->tcp_T_object.translation().norm() +
         shapeExtent(m.carried[static_cast<std::size_t>(attached->object)].shape);
}

}  // namespace detail

CheckResult CollisionWorld::certifyMotion(CollisionContext& context,
                                          const MotionCheck& check) const {
  const ArmId arm = check.arm;
  const JointVector &a = check.from, &b = check.to;
  const Attachment* attached = check.attached;
  detail::checkArm(arm);
  DUET_THROW_UNLESS(a.size() == b.size(), "collision world: motion ends differ in size");
  const robot::ArmModel& model = robot().arms[static_cast<std::size_t>(arm)];
  DUET_THROW_UNLESS(a.size() == model.dof(), "collision world: arm " + model.name + ": expected " +
                                                 std::to_string(model.dof()) +
                                                 " joint values, got " + std::to_string(a.size()));
  detail::Query q(*model_, context);
  detail::ArmState& d = q.select(arm, attached != nullptr);
  detail::startSweeps(d, a, b, attached != nullptr, detail::carriedExtra(q.m, attached));
  d.last_limiter = {nullptr, nullptr};  // each motion on its own: answers independent of history
  CheckResult out;
  out.hits = check.ignore;  // reported objects are not looked at again
  JointVector& s = d.sample;
  // Each step is bounded by the levers of its own start configuration, valid for `horizon`
  // of the motion parameter; the horizon doubles while steps reach it.
  double horizon = 1.0;
  for (double t = 0.0;;) {
    s.noalias() = a + t * (b - a);
    if (t >= 1.0) s = b;  // exact end
    q.c.count(arm);
    q.pose(model, arm, s, attached);
    const double span = std::min(horizon, 1.0 - t);
    detail::stepSweeps(d, model, span);
    const double step = detail::advance(q, arm, out, span);
    if ((out.fixed_collision && check.stop_on_fixed) || t >= 1.0) break;
    t = std::min(1.0, t + step);
    horizon = 2.0 * step;
  }
  out.hits &= ~check.ignore;
  return out;
}

}  // namespace duet::collision
