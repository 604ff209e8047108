#pragma once

// Posing an arm in a context, and the pair test every check uses.

#include <string>

#include "context_data.hpp"
#include "duet/collision/requests.hpp"
#include "kernels/dispatch.hpp"

namespace duet::collision::detail {

/// A model and a context, as every query sees them.
struct Query {
  const CollisionModel::Data& m;
  CollisionContext::Data& c;
  fcl_pair::Queries fcl;

  Query(const CollisionModel& model, CollisionContext& context);

  /// Most pairs fail the box test: it is inlined at every call, the rest is one call.
  [[gnu::always_inline]] bool touch(const Body& x, const Body& y) {
    if (m.settings.broad_phase && !x.box.overlaps(y.box)) return false;
    return touchBeyondBoxes(x, y);
  }
  [[gnu::noinline]] bool touchBeyondBoxes(const Body& x, const Body& y) {
    return detail::touch(x, y, m.settings.broad_phase, fcl);
  }

  /// The arm's state in the hand's preshape: closed exactly while it carries something.
  ArmState& select(ArmId arm, bool closed) {
    c.arms[static_cast<std::size_t>(arm)] =
        &c.preshapes[static_cast<std::size_t>(arm)][closed ? 1 : 0];
    return *c.arms[static_cast<std::size_t>(arm)];
  }
  ArmState& posed(ArmId arm) { return *c.arms[static_cast<std::size_t>(arm)]; }

  /// Places the arm's bodies (and what it carries) at `q`. @throws duet::Error on a wrong
  /// joint count or an attached object the scene does not have.
  void pose(const robot::ArmModel& model, ArmId arm, const JointVector& q,
            const Attachment* attached);
};

/// @throws duet::Error unless 0 <= arm < kNumArms.
void checkArm(ArmId arm);

}  // namespace duet::collision::detail
