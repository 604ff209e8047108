// One mcr query in named steps: search the layered graph (densifying the roadmap when it finds
// nothing), reconstruct the path, shortcut and certify it phase by phase (re-running the search
// when certification contradicts a label), and give the answer.
#include <memory>
#include <string>
#include <utility>

#include "duet/core/error.hpp"
#include "mcr_impl.hpp"

namespace duet::planning {

namespace mcr = detail::mcr;
namespace layer = detail::mcr::layer;
namespace motion = detail::mcr::motion;
using mcr::candOf;
using mcr::pack;
using mcr::typeOf;
using mcr::vertOf;

namespace {

/// Where a segment of a reconstructed path comes from: the cached label, state and
/// certification flag of the graph edge it follows, and what it carries.
struct SegRef {
  ObjectSet* label = nullptr;
  std::uint8_t* state = nullptr;
  bool* certified = nullptr;
  const collision::Attachment* attached = nullptr;
  bool roadmap = false;  ///< a roadmap edge (nothing carried)
};

/// Certification rounds of one query: a fixed collision or a larger cover found by
/// certification re-runs the search with the corrected labels.
constexpr int kCertifyRounds = 16;

SegRef roadmapRef(mcr::Roadmap& rm, int e) {
  mcr::Edge& ed = rm.edges[static_cast<std::size_t>(e)];
  return {&ed.label, &ed.state, &ed.certified, nullptr, true};
}

}  // namespace

void McrPlanner::Impl::ensureDropHome(ArmId arm, Roadmap& rm) {
  if (rm.dh_known) return;
  mcr::LayeredGraph g{world, settings, arm,      rm, nullptr, ActionKind::Remove,
                      0,     nullptr,  &rm.q[0], {}};
  const auto r = searchers[static_cast<std::size_t>(arm)].search(
      g, pack(layer::kReach, 0, 1), rm.vlabel[1], ObjectSet{}, settings.mcr_mode,
      settings.max_labels);
  rm.dh_known = true;
  rm.dh_free = r.found && r.cover.none();
  rm.dh_vertices.clear();
  rm.dh_edges.clear();
  if (rm.dh_free) {
    for (auto n : r.path) rm.dh_vertices.push_back(vertOf(n));
    for (auto t : r.tokens) rm.dh_edges.push_back(vertOf(t));
    rm.dh_len = r.length;
  }
}

/// The state of one query between its steps.
struct McrPlanner::Impl::QueryRun {
  Impl& impl;
  const MotionQuery& q;
  MotionResult& result;
  Roadmap& rm;
  ObjectCache* oc;
  /// The objects a blocking set may hold; before the grasp the object is an obstacle too:
  /// there labels keep it (keep_before), and a path touching it (self) is invalid.
  ObjectSet keep, self, keep_before;
  int densified = 0;

  // The search's path (search) and its waypoints with the graph edge of each segment and the
  // phase boundaries (reconstruct).
  McrSearchResult found{};
  std::vector<JointVector> pts{};
  std::vector<SegRef> refs{};
  std::size_t pre = 0, gr = 0, lift = 0, drop = 0;
  const detail::Candidate* cand = nullptr;
  // The answer (certify): waypoints, the certified label of each segment, the hand's events.
  bool last_round = false;
  bool redo = false;
  std::vector<JointVector> out{};
  std::vector<ObjectSet> out_labels{};
  std::size_t grasp_index = 0, release_index = 0;

  /// Step 1: searches the layered graph (exact, then greedy if the label budget ran out); while
  /// nothing is found, densifies the roadmap around the object's grasps and searches again.
  void search();
  /// Step 2: the waypoints of the search's path, the graph edge of each segment, the phases.
  void reconstruct();
  /// Step 3: the answer phase by phase (each with its own attachment): shortcuts on the
  /// search's cover, each certified, and where none applies the search path's own segment,
  /// certified (cached across queries). False when a kept segment turns out invalid, or
  /// hitting more than the search counted: the search runs again on the corrected labels (in
  /// the last round a larger cover is accepted).
  bool certify();
  /// Step 4: the certified path and its blocking set.
  void answer();

 private:
  SegRef segmentRef(std::uint64_t token);
  bool keepSegment(std::size_t i, ObjectSet& label, const ObjectSet& mask);
  void certifyPhase(std::size_t a, std::size_t b, const collision::Attachment* att,
                    const ObjectSet& mask);
};

void McrPlanner::Impl::QueryRun::search() {
  McrSearcher& searcher = impl.searchers[static_cast<std::size_t>(q.arm)];
  LayerCosts& costs = impl.layer_costs[static_cast<std::size_t>(q.arm)];
  const PlannerSettings& settings = impl.settings;
  for (;;) {
    if (q.kind == ActionKind::Remove) impl.ensureDropHome(q.arm, rm);
    mcr::layerCosts(rm, *oc, q.kind, costs);
    mcr::LayeredGraph g{impl.world, settings, q.arm, rm, oc, q.kind, 0, &costs, &rm.q[0], self};
    found = searcher.search(g, pack(layer::kReach, 0, 0), rm.vlabel[0], ~keep, settings.mcr_mode,
                            settings.max_labels, q.avoid);
    ++result.stats.paths_computed;
    if (!found.found && found.truncated) {
      found = searcher.search(g, pack(layer::kReach, 0, 0), rm.vlabel[0], ~keep, McrMode::Greedy,
                              settings.max_labels, q.avoid);
      ++result.stats.paths_computed;
    }
    if (found.found || densified >= settings.max_densify_rounds || !impl.densify(q.arm, rm, *oc))
      break;
    ++densified;
    oc = &impl.objectCache(q.arm, q.object, rm);
  }
}

SegRef McrPlanner::Impl::QueryRun::segmentRef(std::uint64_t t) {
  const int tc = candOf(t), ti = vertOf(t);
  if (typeOf(t) == motion::kRoadmap) return roadmapRef(rm, ti);
  if (typeOf(t) == motion::kKnown) return {};
  mcr::CandidateCache& cc = oc->cands[static_cast<std::size_t>(tc)];
  const collision::Attachment* att = &cc.cand.attachment;
  switch (typeOf(t)) {
    case motion::kToPregrasp: {
      mcr::GraspConnection& c = cc.pre_conns[static_cast<std::size_t>(ti)];
      return {&c.label, &c.state, &c.certified, nullptr, false};
    }
    case motion::kApproach:
      return {&cc.approach_label, &cc.approach_state, &cc.approach_certified, nullptr, false};
    case motion::kLiftOff:
      return {&cc.lift_label, &cc.lift_state, &cc.lift_certified, &cc.cand.lifting, false};
    case motion::kFromLift: {
      mcr::GraspConnection& c = cc.lift_conns[static_cast<std::size_t>(ti)];
      return {&c.label, &c.state, &c.certified, att, false};
    }
    case motion::kCarry: {
      mcr::CarrySlot& slot = oc->carry[static_cast<std::size_t>(cc.carry_class)][ti];
      return {&slot.label, &slot.state, &slot.certified, att, false};
    }
    default:
      return {};
  }
}

void McrPlanner::Impl::QueryRun::reconstruct() {
  pts.clear();
  refs.clear();
  cand = nullptr;
  for (std::size_t k = 0; k < found.path.size(); ++k) {
    const std::uint64_t n = found.path[k];
    const std::uint64_t type = typeOf(n);
    if (k > 0) {
      const SegRef ref = segmentRef(found.tokens[k - 1]);
      if (type == layer::kReturn && typeOf(found.path[k - 1]) == layer::kCarry)
        continue;  // hand opens at drop
      if (type == layer::kGoal) {
        for (std::size_t e = 0; e < rm.dh_edges.size(); ++e) {
          refs.push_back(roadmapRef(rm, rm.dh_edges[e]));
          pts.push_back(rm.q[static_cast<std::size_t>(rm.dh_vertices[e + 1])]);
        }
        continue;
      }
      refs.push_back(ref);
    }
    switch (type) {
      case layer::kPregrasp:
        cand = &oc->cands[static_cast<std::size_t>(candOf(n))].cand;
        pre = pts.size();
        pts.push_back(cand->grasp.pregrasp);
        break;
      case layer::kGrasp:
        gr = pts.size();
        pts.push_back(cand->grasp.grasp);
        break;
      case layer::kLift:
        lift = pts.size();
        pts.push_back(cand->grasp.lift);
        break;
      default:
        if (type == layer::kCarry && vertOf(n) == 1 && q.kind == ActionKind::Remove)
          drop = pts.size();
        pts.push_back(rm.q[static_cast<std::size_t>(vertOf(n))]);
    }
  }
}

// A segment before the grasp that touches the object is invalid for this query; the search
// sees the certified label and leaves it.
bool McrPlanner::Impl::QueryRun::keepSegment(std::size_t i, ObjectSet& label,
                                             const ObjectSet& mask) {
  const SegRef& ref = refs[i];
  if (!ref.label) return false;  // cannot happen: every segment follows an evaluated edge
  if (!*ref.certified) {
    // Roadmap edges serve every object and the motions to the grasp look at this one; a
    // carried object is never reported.
    const auto r = detail::certify(impl.world, {q.arm, pts[i], pts[i + 1], ref.attached},
                                   result.stats.certification_checks);
    *ref.certified = true;
    *ref.label = r.hits;
    *ref.state = r.fixed_collision ? mcr::kInvalid : mcr::kValid;
    if (ref.roadmap) {
      rm.dh_known = false;  // the drop -> home path may have changed
      rm.invalidations += *ref.state == mcr::kInvalid;
    }
  }
  label = *ref.label & mask;
  return *ref.state != mcr::kInvalid && (label & self & mask).none() &&
         (last_round || isSubset(label, found.cover));
}

void McrPlanner::Impl::QueryRun::certifyPhase(std::size_t a, std::size_t b,
                                              const collision::Attachment* att,
                                              const ObjectSet& mask) {
  for (std::size_t i = a; i < b && !redo;) {
    std::size_t next = i + 1;
    ObjectSet label;
    bool cut = false;
    if (impl.settings.shortcut)
      for (std::size_t j = b; j >= i + 2 && !cut; --j)
        if ((cut = detail::certifiedShortcut(impl.world, {q.arm, pts[i], pts[j], att}, found.cover,
                                             mask, impl.settings.roadmap_resolution,
                                             result.stats.certification_checks, label)))
          next = j;
    if (!cut && !keepSegment(i, label, mask)) {
      redo = true;
      return;
    }
    out.push_back(pts[next]);
    out_labels.push_back(label);
    i = next;
  }
}

bool McrPlanner::Impl::QueryRun::certify() {
  out.clear();
  out_labels.clear();
  out.push_back(pts.front());
  redo = false;
  certifyPhase(0, pre, nullptr, keep_before);
  certifyPhase(pre, gr, nullptr, keep_before);
  grasp_index = out.size() - 1;
  certifyPhase(gr, lift, &cand->lifting, keep);
  if (q.kind == ActionKind::Remove) {
    certifyPhase(lift, drop, &cand->attachment, keep);
    release_index = out.size() - 1;
    certifyPhase(drop, pts.size() - 1, nullptr, keep);
  } else {
    certifyPhase(lift, pts.size() - 1, &cand->attachment, keep);  // carried home, held there
    release_index = out.size();
  }
  return !redo;
}

void McrPlanner::Impl::QueryRun::answer() {
  auto path = std::make_shared<ActionPath>();
  path->arm = q.arm;
  path->object = q.object;
  path->kind = q.kind;
  path->tcp_T_object = cand->attachment.tcp_T_object;
  path->grasp_index = grasp_index;
  path->release_index = release_index;
  path->waypoints = std::move(out);
  // Every segment is certified (a kept edge of the search path, or a certified shortcut): the
  // set is exactly what the path hits.
  for (const auto& l : out_labels) result.blocking_set |= l;
  result.blocking_set &= keep;
  result.status = MotionStatus::Found;
  result.proven = false;  // the smallest set on the roadmap, not over every path
  result.path = std::move(path);
}

MotionResult McrPlanner::Impl::query(const MotionQuery& q) {
  DUET_THROW_UNLESS(q.arm >= 0 && q.arm < kNumArms, "mcr: arm index " + std::to_string(q.arm));
  const detail::QueryMeter finish(world, q.arm);  // the first query of an arm builds its roadmap
  Roadmap& rm = roadmap(q.arm);
  MotionResult result;
  ObjectCache* oc = &objectCache(q.arm, q.object, rm);
  if (oc->cands.empty()) {
    result.reason = "no reachable grasp";
    return finish(result);
  }
  const ObjectSet keep = detail::keepMask(q.object, q.gone);
  const ObjectSet self = detail::ownObject(q.object);
  QueryRun run{*this, q, result, rm, oc, keep, self, keep | self};
  // Search, reconstruct, certify every segment of the path; repeat while certification
  // changes what the search relied on.
  for (int round = 0;; ++round) {
    run.search();
    if (!run.found.found) {
      result.reason = round > 0 ? "no certified path"
                                : "no path in the roadmap for any of " +
                                      std::to_string(run.oc->cands.size()) + " grasps";
      result.proven = false;  // on this roadmap, within its budget
      return finish(result);
    }
    run.reconstruct();
    run.last_round = round + 1 >= kCertifyRounds;
    if (run.certify()) break;
    if (run.last_round) {
      result.reason = "no certified path";
      result.proven = false;
      return finish(result);
    }
  }
  run.answer();
  return finish(result);
}

}  // namespace duet::planning
