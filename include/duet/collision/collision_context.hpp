#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include "duet/collision/collision_model.hpp"

namespace duet::collision {

/// Everything a query of a CollisionModel changes: the arms' poses, a motion's sweeps and step
/// caches, FCL's result objects and the collision-check counters. One per thread (Drake's
/// CollisionCheckerContext); a context is bound to the model it was made for, which must
/// outlive it. Counters may be read from any thread.
class CollisionContext {
 public:
  explicit CollisionContext(const CollisionModel& model);
  ~CollisionContext();
  CollisionContext(const CollisionContext&) = delete;
  CollisionContext& operator=(const CollisionContext&) = delete;

  const CollisionModel& model() const { return model_; }

  /// Collision checks (one per configuration tested) made with this context: for arm `arm`,
  /// and arm against arm.
  std::uint64_t checks(ArmId arm) const;
  std::uint64_t armsChecks() const;

  struct Data;  ///< the implementation's (src/collision/context_data.hpp)
  Data& data() { return *data_; }

 private:
  const CollisionModel& model_;
  std::unique_ptr<Data> data_;
};

}  // namespace duet::collision
