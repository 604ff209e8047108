#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "duet/robot/robot_model.hpp"
#include "duet/scene/scene.hpp"

namespace duet::collision {

/// A removable object held in an arm's hand: it moves with the TCP. While an arm carries
/// something its hand is closed (the robot's Closed preshape bodies), else open.
struct Attachment {
  ObjectId object = -1;
  Pose tcp_T_object = Pose::Identity();  ///< TCP frame <- object frame (the grasp, inverted)
  /// The motion lifts the object from where it stood: it may touch the table it stands on, so
  /// the table is checked against it shrunk by CollisionSettings::attached_tolerance (for the
  /// lift from the grasp only; carried elsewhere it meets the padded table at its true size).
  bool lifting = false;
};

/// Answer for one configuration or motion of one arm.
struct CheckResult {
  bool fixed_collision = false;  ///< hits the table, the cell, a fixed object or itself
  ObjectSet hits;                ///< removable objects hit (never the attached one)
};

/// How a CollisionWorld decides (extension of the contract; the defaults are what the
/// two-argument constructor uses).
struct CollisionSettings {
  /// While lifting (Attachment::lifting) a carried object meets the exact table shrunk by this
  /// much (m) on every side, so the object standing on the table at the moment of grasp, and
  /// the lift from there, are not collisions. Against everything else, and against the table
  /// when not lifting, it is checked at its true size.
  double attached_tolerance = 0.002;
  /// Cheap bounding-volume rejection (AABBs, bounding capsules) before FCL's narrow phase and
  /// exact capsule/sphere tests without FCL. False: every pair goes to FCL (for benchmarks).
  bool broad_phase = true;
  /// The other arm, parked at its home configuration, is a fixed obstacle for checkState and
  /// checkMotion: every path planned for one arm is then free of the other arm at rest, so two
  /// actions of a step can always run one after the other. armsCollide is unaffected.
  bool other_arm_at_home = true;
  /// Everything an arm can hit (table, cell, fixed and removable objects, the parked arm) is
  /// inflated by this much (m) for the arm and what it carries; a lifted object is checked
  /// against the exact table (it stood on it).
  double padding = 0.0025;
  /// certifyMotion reports a contact where the arm (or what it carries) is within this distance
  /// (m) of the padded geometry at one of its samples, so its steps never shrink below
  /// margin / sweep.
  double certify_margin = 0.0005;
};

/// One arm posed once (its bodies' placements and what it carries), for many arm-against-arm
/// tests of the same configuration, as a coordination diagram makes (CollisionWorld::snapshot).
class ArmSnapshot {
 public:
  ArmSnapshot();
  ~ArmSnapshot();
  ArmSnapshot(ArmSnapshot&&) noexcept;
  ArmSnapshot& operator=(ArmSnapshot&&) noexcept;
  bool empty() const { return !data_; }

 private:
  friend class CollisionWorld;
  struct Data;
  std::unique_ptr<Data> data_;
};

/// FCL-backed collision queries for one arm at a time (and arm against arm), over the initial
/// scene. Owns FCL's footguns: transforms and bounding boxes are refreshed before each query,
/// results cleared, and collision checks counted per instance and arm. Calls for different arms
/// (checkState, checkMotion, certifyMotion, describeFixedCollision) may run concurrently, one
/// thread per arm; armsCollide must run alone. Beyond that give each thread its own instance
/// (the RobotModel and Scene are shared, read-only).
class CollisionWorld {
 public:
  /// Builds the collision geometry once. @throws duet::Error on a non-positive shape size or
  /// an object count above kMaxObjects.
  CollisionWorld(const robot::RobotModel& robot, const scene::Scene& scene);
  CollisionWorld(const robot::RobotModel& robot, const scene::Scene& scene,
                 const CollisionSettings& settings);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  const robot::RobotModel& robot() const { return robot_; }
  const scene::Scene& scene() const { return scene_; }

  /// Arm `arm` at `q`, optionally carrying `attached`: fixed collisions and every removable
  /// object it hits (all of them, not only the first).
  CheckResult checkState(ArmId arm, const JointVector& q, const Attachment* attached = nullptr);

  /// The straight joint-space motion from `a` to `b`, sampled so that no joint moves more than
  /// `resolution` radians between samples (both ends included): the union of the answers.
  /// Stops early only when `stop_on_fixed` and a fixed collision is found.
  CheckResult checkMotion(ArmId arm, const JointVector& a, const JointVector& b, double resolution,
                          const Attachment* attached = nullptr, bool stop_on_fixed = true);

  /// checkMotion for what carrying `attached` adds: the carried object's collisions (table,
  /// cell, fixed and removable objects, the parked arm, the arm's own links) and those of the
  /// closed hand's bodies (HandPreshape::Closed). With the answer of checkMotion for the same
  /// motion and resolution without it (the open hand's), the union holds checkMotion's answer
  /// with it (and what the open-only bodies hit), at about half the cost.
  CheckResult checkCarriedMotion(ArmId arm, const JointVector& a, const JointVector& b,
                                 double resolution, const Attachment& attached,
                                 bool stop_on_fixed = true);

  /// The straight motion from `a` to `b` checked continuously, by conservative advancement:
  /// from each sample the motion advances only as far as the clearance of every body to
  /// everything not yet reported allows. How far a body point can move over a step is bounded
  /// per rigid group and joint from the step's own configuration (distance from the joint's
  /// axis, grown by the later joints' levers); a pair near contact may step further by a
  /// bound along a separating direction (see docs/architecture.md). What it reports is
  /// everything the arm touches anywhere along the motion, plus what it is within
  /// settings().certify_margin of at one of its samples: a motion certified free is free
  /// everywhere in between, not only at its samples. Objects in `ignore` are neither looked at
  /// nor reported.
  CheckResult certifyMotion(ArmId arm, const JointVector& a, const JointVector& b,
                            const Attachment* attached = nullptr, bool stop_on_fixed = true,
                            const ObjectSet& ignore = {});

  /// True when the two arms (hands, carried objects included) touch each other.
  bool armsCollide(const JointVector& q1, const Attachment* attached1, const JointVector& q2,
                   const Attachment* attached2);

  /// Arm `arm` posed at `q` (carrying `attached`), kept for armsCollide below.
  ArmSnapshot snapshot(ArmId arm, const JointVector& q, const Attachment* attached = nullptr);
  /// armsCollide for snapshots of R1 (`first`) and R2 (`second`) taken from this world: the
  /// same answer without posing either arm again.
  bool armsCollide(const ArmSnapshot& first, const ArmSnapshot& second);

  /// Collision checks (one per configuration tested) made by this instance: in all, and for
  /// arm `arm` alone (armsCollide counts for neither arm).
  std::uint64_t collisionChecks() const;
  std::uint64_t collisionChecks(ArmId arm) const;

  /// Diagnostics (not counted as a check): what the first fixed collision of arm `arm` at `q`
  /// is, e.g. "table", "cell body 'mount'", "fixed object 'post'", "self 'a' 'b'",
  /// "carried object vs 'table'"; empty when there is none.
  std::string describeFixedCollision(ArmId arm, const JointVector& q,
                                     const Attachment* attached = nullptr);

  const CollisionSettings& settings() const;

 private:
  CheckResult sampleMotion(ArmId arm, const JointVector& a, const JointVector& b, double steps,
                           const Attachment* attached, bool stop_on_fixed, bool bodies = true);

  void count(int slot) {
    checks_[static_cast<std::size_t>(slot)].n.fetch_add(1, std::memory_order_relaxed);
  }

  struct Impl;
  const robot::RobotModel& robot_;
  const scene::Scene& scene_;
  std::unique_ptr<Impl> impl_;
  /// Per arm, then armsCollide; each slot written by one thread at a time, on its own cache
  /// line (no false sharing between the arms' threads).
  struct alignas(64) Counter {
    std::atomic<std::uint64_t> n{0};
  };
  std::array<Counter, kNumArms + 1> checks_{};
};

}  // namespace duet::collision
