// Discrete checks: one configuration (checkState), a sampled motion (checkMotion,
// checkCarriedMotion) and arm against arm (armsCollide, snapshots).

#include <cmath>

#include "clearance.hpp"
#include "discrete_checks.hpp"
#include "duet/collision/collision_world.hpp"
#include "duet/core/error.hpp"
#include "motion_bounds.hpp"

namespace duet::collision {

using detail::Aabb;
using detail::ArmState;
using detail::Body;

namespace detail {

bool fixedCollision(Query& q, ArmId arm, std::string* what, bool bodies,
                    std::vector<FixedContact>* all) {
  const CollisionModel::Data& m = q.m;
  const ArmState& d = q.posed(arm);
  const ArmBodies& k = *d.model;
  const int n_cells = static_cast<int>(m.cells.size());
  using With = FixedContact::With;
  // True when the search stops here (the first contact), false when every one is collected.
  const auto describe = [&](With with, std::string text) {
    if (all) {
      all->push_back({with, std::move(text)});
      return false;
    }
    if (what) *what = std::move(text);
    return true;
  };
  const auto cellName = [&](int c) {
    return c == m.table ? std::string("table") : "cell body '" + m.cells[c].name() + "'";
  };
  const auto cellWith = [&](int c) { return c == m.table ? With::Table : With::Cell; };
  const bool bp = m.settings.broad_phase;  // group boxes are broad phase too
  // Without `bodies`, of the arm's bodies only those carrying adds (the closed hand's).
  const auto skip = [&](int i) { return !bodies && !k.closed_only[static_cast<std::size_t>(i)]; };
  for (std::size_t g = 0; g < k.groups.size(); ++g) {
    const Aabb& box = d.group_box[g];
    for (int c = 0; c < n_cells; ++c) {
      if (bp && !box.overlaps(m.cells[c].box)) continue;
      for (int i : k.groups[g].members)
        if (!skip(i) && !k.cell_excluded[i * n_cells + c] && q.touch(d.bodies[i], m.cells[c]) &&
            describe(cellWith(c), "'" + d.bodies[i].name() + "' vs " + cellName(c)))
          return true;
    }
    for (const Body& f : m.fixed) {
      if (bp && !box.overlaps(f.box)) continue;
      for (int i : k.groups[g].members)
        if (!skip(i) && q.touch(d.bodies[i], f) &&
            describe(With::FixedObject,
                     "'" + d.bodies[i].name() + "' vs fixed object '" + f.name() + "'"))
          return true;
    }
  }
  if (k.parked && !k.parked->empty() && (!bp || d.box.overlaps(k.parked_box))) {
    // `x` is one of the arm's bodies, or its carried object (`carried`).
    const auto parkedHits = [&](const Body& x, bool carried) {
      if (bp && !x.box.overlaps(k.parked_box)) return false;
      for (const Body& p : *k.parked)
        if (q.touch(x, p) &&
            describe(With::OtherArm, (carried ? "carried object" : "'" + x.name() + "'") +
                                         " vs the other arm at home ('" + p.name() + "')"))
          return true;
      return false;
    };
    for (std::size_t g = 0; g < k.groups.size(); ++g) {
      if (bp && !d.group_box[g].overlaps(k.parked_box)) continue;
      for (int i : k.groups[g].members)
        if (!skip(i) && parkedHits(d.bodies[i], false)) return true;
    }
    if (d.carried && parkedHits(*d.carried, true)) return true;
  }
  for (const auto& sg : k.self_groups) {
    const Body& x = d.bodies[sg.i];
    if (bp && !x.box.overlaps(d.group_box[static_cast<std::size_t>(sg.group)])) continue;
    for (int j : sg.js)
      if (!(skip(sg.i) && skip(j)) && q.touch(x, d.bodies[j]) &&
          describe(With::Self, "self '" + x.name() + "' vs '" + d.bodies[j].name() + "'"))
        return true;
  }
  if (d.carried) {
    const Body& c = *d.carried;
    for (int i = 0; i < n_cells; ++i)
      if ((i == m.table && d.lifted ? q.touch(*d.lifted, m.exact_table) : q.touch(c, m.cells[i])) &&
          describe(With::Carried, "carried object vs " + cellName(i)))
        return true;
    for (const Body& f : m.fixed)
      if (q.touch(c, f) &&
          describe(With::Carried, "carried object vs fixed object '" + f.name() + "'"))
        return true;
    for (int i = 0; i < static_cast<int>(d.bodies.size()); ++i)
      if (!k.holds[i] && q.touch(c, d.bodies[i]) &&
          describe(With::Carried, "carried object vs '" + d.bodies[i].name() + "'"))
        return true;
  }
  return false;
}

void removableHits(Query& q, ArmId arm, ObjectSet& hits, bool bodies) {
  const CollisionModel::Data& m = q.m;
  const ArmState& d = q.posed(arm);
  const ArmBodies& k = *d.model;
  const bool bp = m.settings.broad_phase;
  const auto check = [&](int o) {
    const Body& obj = m.removable[o];
    if (bp && !d.box.overlaps(obj.box)) return;
    bool hit = d.carried && q.touch(*d.carried, obj);
    for (std::size_t g = 0; !hit && g < k.groups.size(); ++g) {
      if (bp && !d.group_box[g].overlaps(obj.box)) continue;
      for (int i : k.groups[g].members)
        if ((bodies || k.closed_only[static_cast<std::size_t>(i)]) &&
            (hit = q.touch(d.bodies[i], obj)))
          break;
    }
    if (hit) hits.set(o);
  };
  if (bp && m.object_grid.used()) {
    // Only objects whose boxes overlap a group's box or the carried object's can be hit.
    ObjectSet near;
    if (d.carried) m.object_grid.collect(d.carried->box, 0.0, near);
    for (const Aabb& box : d.group_box) m.object_grid.collect(box, 0.0, near);
    near &= ~hits;
    if (d.carried_id >= 0) near.reset(static_cast<std::size_t>(d.carried_id));
    for (std::size_t o = near._Find_first(); o < near.size(); o = near._Find_next(o))
      check(static_cast<int>(o));
    return;
  }
  for (int o = 0; o < static_cast<int>(m.removable.size()); ++o)
    if (o != d.carried_id && !hits.test(o)) check(o);
}

namespace {

/// Arm against arm: true when a body of one (hands and carried objects included) is within
/// `distance` of the other's (distance 0: touches it). Within a distance is decided by the
/// clearance oracle, which falls back on FCL's exact answer near it.
bool armsWithin(Query& q, double distance) {
  const ArmState& p = q.posed(0);
  const ArmState& r = q.posed(1);
  const bool bp = q.m.settings.broad_phase;
  const double d2 = distance * distance;
  const auto apart = [&](const Aabb& x, const Aabb& y) {
    return distance > 0.0 ? detail::aabbGapSquared(x, y) > d2 : !x.overlaps(y);
  };
  const auto near = [&](const Body& x, const Body& y) {
    if (distance <= 0.0) return q.touch(x, y);
    if (bp && apart(x.box, y.box)) return false;
    return detail::clearance(x, y, distance, distance, q.fcl) < 0.0;
  };
  if (bp && apart(p.box, r.box)) return false;
  const auto bodyVsArm = [&](const Body& x, const ArmState& other) {
    if (bp && apart(x.box, other.box)) return false;
    const ArmBodies& k = *other.model;
    for (std::size_t g = 0; g < k.groups.size(); ++g) {
      if (bp && apart(x.box, other.group_box[g])) continue;
      for (int j : k.groups[g].members)
        if (near(x, other.bodies[j])) return true;
    }
    return other.carried && near(x, *other.carried);
  };
  const ArmBodies& k = *p.model;
  for (std::size_t g = 0; g < k.groups.size(); ++g) {
    if (bp && apart(p.group_box[g], r.box)) continue;
    for (int i : k.groups[g].members)
      if (bodyVsArm(p.bodies[i], r)) return true;
  }
  return p.carried && bodyVsArm(*p.carried, r);
}

/// checkMotion's sampling: `steps` samples' worth of segments, both ends included.
CheckResult sampleMotion(Query& q, const MotionCheck& check, double steps, bool bodies) {
  checkArm(check.arm);
  const JointVector &a = check.from, &b = check.to;
  const int segments = a.size() == 0 ? 0 : static_cast<int>(std::ceil(std::max(0.0, steps - 1e-9)));
  CheckResult out;
  out.hits = check.ignore;
  JointVector& s = q.select(check.arm, check.attached != nullptr).sample;
  const robot::ArmModel& model = q.m.robot->arms[static_cast<std::size_t>(check.arm)];
  for (int i = 0; i <= segments; ++i) {
    const double t = segments == 0 ? 0.0 : static_cast<double>(i) / segments;
    s.noalias() = a + t * (b - a);
    if (i == segments) s = b;  // exact end
    q.c.count(check.arm);
    q.pose(model, check.arm, s, check.attached);
    if (!out.fixed_collision) out.fixed_collision = fixedCollision(q, check.arm, nullptr, bodies);
    removableHits(q, check.arm, out.hits, bodies);
    if (out.fixed_collision && check.stop_on_fixed) break;
  }
  out.hits &= ~check.ignore;
  return out;
}

double motionSteps(const MotionCheck& check, double resolution) {
  DUET_THROW_UNLESS(resolution > 0.0 && std::isfinite(resolution),
                    "collision world: motion resolution must be positive");
  DUET_THROW_UNLESS(check.from.size() == check.to.size(),
                    "collision world: motion ends differ in size");
  const double span = check.from.size() == 0 ? 0.0 : (check.to - check.from).cwiseAbs().maxCoeff();
  return span / resolution;
}

}  // namespace
}  // namespace detail

std::vector<FixedContact> CollisionWorld::describeFixedCollisions(CollisionContext& context,
                                                                  const StateCheck& check) const {
  detail::checkArm(check.arm);
  detail::Query q(*model_, context);
  q.pose(robot().arms[static_cast<std::size_t>(check.arm)], check.arm, check.q, check.attached);
  std::vector<FixedContact> out;
  detail::fixedCollision(q, check.arm, nullptr, true, &out);
  return out;
}

CheckResult CollisionWorld::checkState(CollisionContext& context, const StateCheck& check) const {
  detail::checkArm(check.arm);
  detail::Query q(*model_, context);
  q.c.count(check.arm);
  q.pose(robot().arms[static_cast<std::size_t>(check.arm)], check.arm, check.q, check.attached);
  CheckResult out;
  out.fixed_collision = detail::fixedCollision(q, check.arm, nullptr, true);
  detail::removableHits(q, check.arm, out.hits, true);
  return out;
}

CheckResult CollisionWorld::checkMotion(CollisionContext& context, const MotionCheck& check,
                                        double resolution) const {
  detail::Query q(*model_, context);
  return detail::sampleMotion(q, check, detail::motionSteps(check, resolution), true);
}

CheckResult CollisionWorld::checkCarriedMotion(CollisionContext& context, const MotionCheck& check,
                                               double resolution) const {
  DUET_THROW_UNLESS(check.attached != nullptr,
                    "collision world: checkCarriedMotion needs an attachment");
  detail::Query q(*model_, context);
  return detail::sampleMotion(q, check, detail::motionSteps(check, resolution), false);
}

std::string CollisionWorld::describeFixedCollision(CollisionContext& context,
                                                   const StateCheck& check) const {
  detail::checkArm(check.arm);
  detail::Query q(*model_, context);
  q.pose(robot().arms[static_cast<std::size_t>(check.arm)], check.arm, check.q, check.attached);
  std::string what;
  detail::fixedCollision(q, check.arm, &what, true);
  return what;
}

struct ArmSnapshot::Data {
  const CollisionModel* model = nullptr;
  ArmId arm = 0;
  bool closed = false;  // the hand's preshape
  std::vector<Body::Placement> bodies;
  std::vector<Aabb> groups;
  Aabb box;
  ObjectId carried = -1;
  Body::Placement carried_at{};
};

ArmSnapshot::ArmSnapshot() = default;
ArmSnapshot::~ArmSnapshot() = default;
ArmSnapshot::ArmSnapshot(ArmSnapshot&&) noexcept = default;
ArmSnapshot& ArmSnapshot::operator=(ArmSnapshot&&) noexcept = default;

ArmSnapshot CollisionWorld::snapshot(CollisionContext& context, const StateCheck& check) const {
  detail::checkArm(check.arm);
  detail::Query q(*model_, context);
  q.pose(robot().arms[static_cast<std::size_t>(check.arm)], check.arm, check.q, check.attached);
  const ArmState& d = q.posed(check.arm);
  ArmSnapshot out;
  out.data_ = std::make_unique<ArmSnapshot::Data>();
  ArmSnapshot::Data& s = *out.data_;
  s.model = model_.get();
  s.arm = check.arm;
  s.closed = check.attached != nullptr;
  s.bodies.reserve(d.bodies.size());
  for (const Body& b : d.bodies) s.bodies.push_back(b.placement());
  s.groups = d.group_box;
  s.box = d.box;
  s.carried = d.carried_id;
  if (d.carried) s.carried_at = d.carried->placement();
  return out;
}

bool CollisionWorld::armsCollide(CollisionContext& context, const ArmSnapshot& first,
                                 const ArmSnapshot& second) const {
  return armsWithin(context, first, second, 0.0);
}

bool CollisionWorld::armsWithin(CollisionContext& context, const ArmSnapshot& first,
                                const ArmSnapshot& second, double distance) const {
  const ArmSnapshot* snaps[kNumArms] = {&first, &second};
  for (int a = 0; a < kNumArms; ++a) {
    DUET_THROW_UNLESS(snaps[a]->data_ && snaps[a]->data_->arm == a,
                      "collision world: arm against arm needs a snapshot of R1, then one of R2");
    DUET_THROW_UNLESS(snaps[a]->data_->model == model_.get(),
                      "collision world: arm against arm needs snapshots of this world's model");
  }
  detail::Query q(*model_, context);
  q.c.count(kNumArms);
  if (settings().broad_phase) {
    const Aabb &x = first.data_->box, &y = second.data_->box;
    if (distance > 0.0 ? detail::aabbGapSquared(x, y) > distance * distance : !x.overlaps(y))
      return false;
  }
  for (int a = 0; a < kNumArms; ++a) {
    const ArmSnapshot::Data& s = *snaps[a]->data_;
    ArmState& d = q.select(a, s.closed);
    for (std::size_t i = 0; i < d.bodies.size(); ++i) d.bodies[i].restore(s.bodies[i]);
    d.group_box = s.groups;
    d.box = s.box;
    d.carried_id = s.carried;
    d.carried = nullptr;
    d.lifted = nullptr;  // arm against arm does not look at the table
    if (s.carried >= 0) {
      d.carried_slot.geo = &q.m.carried[static_cast<std::size_t>(s.carried)];
      d.carried = &d.carried_slot;
      d.carried->restore(s.carried_at);
    }
  }
  return detail::armsWithin(q, distance);
}

bool CollisionWorld::armsCollide(CollisionContext& context, const ArmsCheck& check) const {
  return armsWithin(context, check, 0.0);
}

bool CollisionWorld::armsWithin(CollisionContext& context, const ArmsCheck& check,
                                double distance) const {
  detail::Query q(*model_, context);
  q.c.count(kNumArms);
  q.pose(robot().arms[0], 0, check.q1, check.attached1);
  q.pose(robot().arms[1], 1, check.q2, check.attached2);
  return detail::armsWithin(q, distance);
}

double CollisionWorld::sweepBound(ArmId arm, const JointVector& a, const JointVector& b,
                                  const Attachment* attached) const {
  detail::checkArm(arm);
  const CollisionModel::Data& m = model_->data();
  const auto& preshapes = m.arms[static_cast<std::size_t>(arm)];
  const int n = static_cast<int>(a.size());
  DUET_THROW_UNLESS(b.size() == a.size() && n == preshapes[0].dof,
                    "collision world: sweepBound needs two configurations of the arm's " +
                        std::to_string(preshapes[0].dof) + " joints");
  const double carried = attached ? detail::carriedExtra(m, attached) : -1.0;
  double bound = 0.0;
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    double lever = 0.0;
    for (const detail::ArmBodies& bodies : preshapes) {
      for (const auto& group : bodies.groups) lever = std::max(lever, group.lever[k]);
      if (carried >= 0.0) lever = std::max(lever, bodies.tcp_lever[k] + carried);
    }
    bound += std::abs(b[j] - a[j]) * lever;
  }
  return bound;
}

}  // namespace duet::collision
