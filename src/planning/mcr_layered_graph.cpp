// The per-object part of mcr's layered graph (grasp candidates, their connections to the
// roadmap), its edge labels and its heuristic.
#include <algorithm>
#include <initializer_list>
#include <string>

#include "duet/core/error.hpp"
#include "mcr_impl.hpp"

namespace duet::planning {
namespace detail::mcr {
namespace {

/// Attachments collide alike when the object's frame sits at the same place in the TCP frame
/// and, for objects symmetric about z, with the same z axis (else the same rotation).
bool sameAttachment(const Pose& a, const Pose& b, bool symmetric_z) {
  if ((a.translation() - b.translation()).norm() > 1e-6) return false;
  if (symmetric_z) return (a.linear().col(2) - b.linear().col(2)).norm() < 1e-6;
  return (a.linear() - b.linear()).norm() < 1e-6;
}

}  // namespace

bool LayeredGraph::evaluateEdge(std::uint64_t token, ObjectSet& label) {
  const std::uint64_t type = typeOf(token);
  const int c = candOf(token), i = vertOf(token);
  const double res = settings.roadmap_resolution;
  // The motions beside the object (to the pre-grasp, the approach, the lift and from it)
  // pass close to it and its neighbours: sampled twice as finely, their labels are seldom
  // contradicted by certification (which costs a search).
  const double near = 0.5 * res;
  PlanningWorld& w = world;
  const auto apply = [&](const collision::CheckResult& r, std::uint8_t& state, ObjectSet& l) {
    state = r.fixed_collision ? kInvalid : kValid;
    l = r.hits;
    label = l;
    return state == kValid;
  };
  if (type == motion::kRoadmap) {
    Edge& e = rm.edges[static_cast<std::size_t>(i)];
    if (e.state == kUnknown) evaluateRoadmapEdge(world, settings, arm, rm, e);
    label = e.label;
    return e.state == kValid && !(c == 1 && touchesOwn(label));
  }
  CandidateCache& cc = oc->cands[static_cast<std::size_t>(c)];
  const auto& g = cc.cand.grasp;
  const collision::Attachment* att = &cc.cand.attachment;
  switch (type) {
    case motion::kToPregrasp: {
      GraspConnection& conn = cc.pre_conns[static_cast<std::size_t>(i)];
      return apply(w.checkMotion({arm, rm.q[static_cast<std::size_t>(conn.v)], g.pregrasp}, near),
                   conn.state, conn.label) &&
             !touchesOwn(label);
    }
    case motion::kApproach:
      return apply(w.checkMotion({arm, g.pregrasp, g.grasp}, near), cc.approach_state,
                   cc.approach_label) &&
             !touchesOwn(label);
    case motion::kLiftOff:
      return apply(w.checkMotion({arm, g.grasp, g.lift, &cc.cand.lifting}, near), cc.lift_state,
                   cc.lift_label);
    case motion::kFromLift: {
      GraspConnection& conn = cc.lift_conns[static_cast<std::size_t>(i)];
      return apply(w.checkMotion({arm, g.lift, rm.q[static_cast<std::size_t>(conn.v)], att}, near),
                   conn.state, conn.label);
    }
    case motion::kCarry: {
      // The arm's part is the roadmap edge's label (same motion, same samples): only the
      // carried object is checked.
      Edge& e = rm.edges[static_cast<std::size_t>(i)];
      if (e.state == kUnknown) evaluateRoadmapEdge(world, settings, arm, rm, e);
      auto& slot = oc->carry[static_cast<std::size_t>(cc.carry_class)][i];
      if (e.state == kInvalid) {
        slot.state = kInvalid;
        return false;
      }
      collision::CheckResult r = w.checkCarriedMotion(
          {arm, rm.q[static_cast<std::size_t>(e.u)], rm.q[static_cast<std::size_t>(e.v)], att},
          res);
      r.hits |= e.label;
      return apply(r, slot.state, slot.label);
    }
    default:
      label.reset();
      return true;
  }
}

void layerCosts(Roadmap& rm, const ObjectCache& oc, ActionKind kind, LayerCosts& h) {
  const std::size_t n = rm.q.size();
  updateRoadmapDistances(rm);
  h.back = &rm.d_home;
  if (kind == ActionKind::Remove) {  // carried to drop, then home
    h.carry = &rm.d_drop;
    h.carry_tail = rm.dh_free ? rm.dh_len : rm.d_home[1];
  } else {  // carried home
    h.carry = &rm.d_home;
    h.carry_tail = 0.0;
  }
  h.reach.assign(n, -1.0);
  const std::size_t nc = oc.cands.size();
  h.pre.assign(nc, kInf);
  h.gr.assign(nc, kInf);
  h.lift.assign(nc, kInf);
  for (std::size_t c = 0; c < nc; ++c) {
    const CandidateCache& cc = oc.cands[c];
    for (const GraspConnection& conn : cc.lift_conns)
      if (conn.state != kInvalid)
        h.lift[c] = std::min(
            h.lift[c], conn.len + (*h.carry)[static_cast<std::size_t>(conn.v)] + h.carry_tail);
    if (cc.lift_state != kInvalid) h.gr[c] = cc.lift_len + h.lift[c];
    if (cc.approach_state != kInvalid) h.pre[c] = cc.approach_len + h.gr[c];
  }
}

}  // namespace detail::mcr

using detail::mcr::CandidateCache;
using detail::mcr::GraspConnection;

McrPlanner::Impl::ObjectCache& McrPlanner::Impl::objectCache(ArmId arm, ObjectId object,
                                                             Roadmap& rm) {
  auto& list = objects[static_cast<std::size_t>(arm)];
  DUET_THROW_UNLESS(object >= 0 && object < static_cast<int>(list.size()),
                    "mcr: object index " + std::to_string(object) + " out of range");
  ObjectCache& oc = list[static_cast<std::size_t>(object)];
  if (!oc.loaded) {
    const bool symmetric = world.symmetricAboutZ(object);
    std::vector<Pose> classes;
    for (auto& c : detail::prepareCandidates(world, arm, object)) {
      CandidateCache cc;
      cc.cand = std::move(c);
      const Pose& t = cc.cand.attachment.tcp_T_object;
      std::size_t k = 0;
      while (k < classes.size() && !detail::mcr::sameAttachment(classes[k], t, symmetric)) ++k;
      if (k == classes.size()) classes.push_back(t);
      cc.carry_class = static_cast<int>(k);
      const auto& g = cc.cand.grasp;
      cc.pregrasp_hits = world.checkState({arm, g.pregrasp}).hits;
      cc.lift_hits = world.checkState({arm, g.lift, &cc.cand.attachment}).hits;
      cc.approach_len = detail::distance(g.pregrasp, g.grasp);
      cc.lift_len = detail::distance(g.grasp, g.lift);
      oc.cands.push_back(std::move(cc));
    }
    oc.carry.resize(classes.size());
    oc.loaded = true;
  }
  if (oc.version != rm.version) {
    oc.pre_at_vertex.assign(rm.q.size(), {});
    const int n = static_cast<int>(rm.q.size());
    for (std::size_t c = 0; c < oc.cands.size(); ++c) {
      CandidateCache& cc = oc.cands[c];
      const auto connect = [&](const JointVector& q, std::initializer_list<int> always,
                               std::vector<GraspConnection>& conns) {
        std::vector<GraspConnection> old = std::move(conns);
        conns.clear();
        auto nn = nearest(rm, q, n, -1, settings.k_grasp_neighbors);
        for (int a : always)
          if (std::none_of(nn.begin(), nn.end(), [&](const auto& p) { return p.second == a; }))
            nn.emplace_back(0.0, a);
        for (const auto& [d, v] : nn) {
          GraspConnection conn{
              v, detail::distance(q, rm.q[static_cast<std::size_t>(v)]), {}, detail::mcr::kUnknown};
          for (const GraspConnection& o : old)
            if (o.v == v) conn = o;  // keep what is known
          conns.push_back(conn);
        }
        // Connections are never dropped (the roadmap only grows): the graph searched after a
        // growth contains the one before.
        for (const GraspConnection& o : old)
          if (std::none_of(conns.begin(), conns.end(),
                           [&](const GraspConnection& x) { return x.v == o.v; }))
            conns.push_back(o);
      };
      connect(cc.cand.grasp.pregrasp, {0}, cc.pre_conns);
      for (std::size_t i = 0; i < cc.pre_conns.size(); ++i)
        oc.pre_at_vertex[static_cast<std::size_t>(cc.pre_conns[i].v)].emplace_back(
            static_cast<int>(c), static_cast<int>(i));
      // Lift -> drop (removal) and lift -> home (a target is carried home and held there).
      connect(cc.cand.grasp.lift, {1, 0}, cc.lift_conns);
    }
    oc.version = rm.version;
  }
  return oc;
}

}  // namespace duet::planning
