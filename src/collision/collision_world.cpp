#include "duet/collision/collision_world.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "duet/core/error.hpp"
#include "duet/robot/kinematics.hpp"
#include "geometry.hpp"

namespace duet::collision {

namespace {

using detail::Aabb;

/// FCL geometry of `shape` shrunk by `shrink` on every side (never below a micrometre).
std::shared_ptr<fcl::CollisionGeometryd> makeGeometry(const Shape& shape, double shrink) {
  constexpr double kMin = 1e-6;
  const Eigen::Vector3d d = shape.dims;
  switch (shape.type) {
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
    default:
      return std::make_shared<fcl::Sphered>(std::max(kMin, d.x() - shrink));
  }
}

Shape shrunk(const Shape& shape, double s) {
  constexpr double kMin = 1e-6;
  Shape out = shape;
  switch (shape.type) {
    case ShapeType::Box:
      out.dims = (shape.dims.array() - 2 * s).max(kMin);
      break;
    case ShapeType::Cylinder:
      out.dims.x() = std::max(kMin, shape.dims.x() - s);
      out.dims.y() = std::max(kMin, shape.dims.y() - 2 * s);
      break;
    case ShapeType::Capsule:
    case ShapeType::Sphere:
      out.dims.x() = std::max(kMin, shape.dims.x() - s);
      break;
  }
  return out;
}

void checkShape(const Shape& shape, const std::string& what) {
  const int n = shape.type == ShapeType::Box ? 3 : shape.type == ShapeType::Sphere ? 1 : 2;
  for (int i = 0; i < n; ++i)
    DUET_THROW_UNLESS(std::isfinite(shape.dims[i]) && shape.dims[i] > 0.0,
                      "collision world: " + what + ": shape sizes must be positive and finite");
}

bool containsTable(const std::string& name) {
  std::string lower = name;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower.find("table") != std::string::npos;
}

/// Joint j's chain to link frame k's joint: the sum of the joint offsets after j up to k.
double chainLength(const robot::ArmModel& model, int j, int k) {
  double len = 0.0;
  for (int i = j + 1; i <= k; ++i)
    len += model.joints[static_cast<std::size_t>(i)].origin.translation().norm();
  return len;
}

/// Per joint j, a bound on the distance from joint j's axis of any point of `body` (0 for the
/// joints that do not move it): the chain from joint j to the body's link, plus the body's
/// offsets and extent. Configuration independent, so a motion changing joint j by dq moves no
/// point of the body more than lever[j] * |dq|.
std::vector<double> bodyLever(const robot::ArmModel& model, const robot::CollisionBody& body) {
  std::vector<double> lever(static_cast<std::size_t>(model.dof()), 0.0);
  const auto& link = model.links[static_cast<std::size_t>(body.link)];
  for (int j = 0; j <= link.joint && j < model.dof(); ++j)
    lever[static_cast<std::size_t>(j)] =
        chainLength(model, j, link.joint) + link.offset.translation().norm() +
        body.origin.translation().norm() + detail::shapeExtent(body.shape);
  return lever;
}

/// As bodyLever for the TCP point (a carried object adds its offset and extent to each).
std::vector<double> tcpLever(const robot::ArmModel& model) {
  std::vector<double> lever(static_cast<std::size_t>(model.dof()), 0.0);
  if (model.tip < 0) return lever;
  const auto& tip = model.links[static_cast<std::size_t>(model.tip)];
  for (int j = 0; j <= tip.joint && j < model.dof(); ++j)
    lever[static_cast<std::size_t>(j)] = chainLength(model, j, tip.joint) +
                                         tip.offset.translation().norm() +
                                         model.tip_to_tcp.translation().norm();
  return lever;
}

}  // namespace

/// One collision primitive with its FCL geometry, bounding volumes and current world pose.
struct Body {
  std::string name;
  Shape shape;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  int link = -1;                   // arm bodies: the joint whose frame carries it; -1: static
  Pose origin = Pose::Identity();  // that joint's frame <- shape (world <- shape when static)
  detail::BoundingCapsule bound;   // in the shape frame
  Eigen::Vector3d link_a = Eigen::Vector3d::Zero(), link_b = Eigen::Vector3d::Zero();  // in link
  // Current world placement (static bodies: set once).
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  Aabb box;

  void place(const Pose& world_T_shape) noexcept {
    world_ = world_T_shape;
    stale_ = nullptr;
    a = world_ * bound.a;
    b = world_ * bound.b;
    box = detail::shapeAabb(shape, world_);
  }
  /// Placed on a link at `world_T_link` (which must stay valid until the next placement):
  /// capsules and spheres need only their segment and box, so their pose waits until asked.
  void placeOn(const Pose& world_T_link) noexcept {
    if (!bound.exact) return place(world_T_link * origin);
    stale_ = &world_T_link;
    a = world_T_link * link_a;
    b = world_T_link * link_b;
    const Eigen::Vector3d r = Eigen::Vector3d::Constant(bound.radius);
    box = {a.cwiseMin(b) - r, a.cwiseMax(b) + r};
  }
  /// Where the body is: everything place/placeOn set.
  struct Placement {
    Eigen::Vector3d a, b;
    Aabb box;
    Pose world;
  };
  Placement placement() const noexcept { return {a, b, box, world()}; }
  void restore(const Placement& p) noexcept {
    a = p.a;
    b = p.b;
    box = p.box;
    world_ = p.world;
    stale_ = nullptr;
  }
  const Pose& world() const noexcept {
    if (stale_) {
      world_ = *stale_ * origin;
      stale_ = nullptr;
    }
    return world_;
  }

 private:
  mutable Pose world_ = Pose::Identity();
  mutable const Pose* stale_ = nullptr;  // link pose to compute world_ from, when pending
};

Body makeBody(std::string name, const Shape& shape, double shrink, int link, const Pose& origin) {
  checkShape(shape, name);
  Body body;
  body.name = std::move(name);
  body.shape = shrunk(shape, shrink);
  body.geometry = makeGeometry(shape, shrink);
  body.link = link;
  body.origin = origin;
  body.bound = detail::boundingCapsule(body.shape);
  body.link_a = origin * body.bound.a;
  body.link_b = origin * body.bound.b;
  body.place(origin);
  return body;
}

struct ArmData {
  std::vector<Pose> joint_frames;  // per joint, after its rotation (robot::jointFrames)
  Pose base_pose = Pose::Identity();
  int tip_joint = -1;
  Pose joint_T_tcp = Pose::Identity();  // the tip joint's frame <- TCP
  std::vector<Body> bodies;
  std::vector<char> holds;          // body rigid with the hand: never checked vs the carried object
  std::vector<char> closed_only;    // a body of the closed preshape (what carrying adds, too)
  std::vector<char> cell_excluded;  // bodies x cells
  std::vector<std::pair<int, int>> self_pairs;
  JointVector sample;                // checkMotion scratch
  Body* carried = nullptr;           // the attached object's body while posed (in carried_bodies)
  std::vector<Body> carried_bodies;  // one per removable object, at its true size
  /// While lifting (Attachment::lifting): the carried object shrunk by attached_tolerance, the
  /// body checked against the exact table it stood on (in lifted_bodies); else null.
  Body* lifted = nullptr;
  std::vector<Body> lifted_bodies;
  ObjectId carried_id = -1;
  Aabb box;                  // of every body (and the carried object)
  std::vector<Body> parked;  // the other arm's bodies at its home (other_arm_at_home)
  Aabb parked_box;
  std::vector<std::vector<double>> lever;  // per body, per joint (bodyLever)
  std::vector<double> tcp_lever;           // per joint (tcpLever)
  std::vector<int> body_joint;             // per body: the last joint moving it (-1: none)
  /// Bodies moved by the same joints (rigid together, e.g. the hand), with their joint box:
  /// one box test rejects the whole group.
  struct Group {
    Aabb box;
    std::vector<int> members;
    int joint = -1;  // the joint frame carrying it (-1: the arm's base)
    /// A sphere holding its bodies' capsules, in that frame, and its per-joint levers (the
    /// largest of its bodies').
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0.0;
    std::vector<double> lever;
  };
  std::vector<Group> groups;
  std::vector<int> group_of;  // per body
  struct SelfGroup {
    int i, group;
    std::vector<int> js;  // the bodies of `group` body i is checked against
  };
  std::vector<SelfGroup> self_groups;  // self_pairs grouped by (i, group of j)
  /// Per group: how far any of its points can move over the step (stepSweeps).
  std::vector<double> group_sweep;
  double max_sweep = 0.0;  // the largest sweep, the carried object's included
  double carried_sweep = 0.0;
  std::vector<double> self_sweep;   // per self pair: bound on the bodies' relative displacement
  std::vector<double> carried_rel;  // per body: the carried object's, relative to the body
  // certifyMotion's lever state (startSweeps, stepSweeps)
  std::vector<double> travel;  // per joint: |b - a|
  bool carrying = false;
  std::vector<double> carried_lever, carried_growth;  // per joint
  std::vector<double> growth;                         // per group, per joint
  std::vector<double> suffix;                         // per group, per joint + 1 (stepSweeps)
  std::array<Eigen::Vector3d, robot::kMaxArmDof> axis_org, axis_dir;  // posed joint axes
  /// Per body: its bounding capsule lies on the axis of the joint after its own, so that
  /// joint turns it into itself (relative to bodies it carries, distances do not change).
  std::vector<char> on_next_axis;
  /// Per body (and the carried object, last): for its capsule's two segment ends, per joint,
  /// travel * (distance from the axis + growth over the step), valid while reach_at == steps.
  std::vector<std::array<double, 2 * robot::kMaxArmDof>> reach;
  std::vector<std::uint64_t> reach_at;
  std::uint64_t steps = 0;
  /// The pair that limited the step being taken and the one before (advance).
  std::pair<const Body*, const Body*> limiter{nullptr, nullptr}, last_limiter{nullptr, nullptr};
  std::vector<double> carried_suffix;  // per joint + 1
};

struct CollisionWorld::Impl {
  CollisionSettings settings;
  /// Per arm, per hand preshape (0 open, 1 closed: while it carries something), the arm's
  /// bodies in that preshape; `arms` points at the one posed last.
  std::array<std::array<ArmData, 2>, kNumArms> preshapes;
  std::array<ArmData*, kNumArms> arms{};
  std::vector<Body> cells;      // the robot's cell bodies (+ the table when the model has none)
  int table = -1;               // index into cells
  Body exact_table;             // unpadded, for carried objects
  std::vector<Body> fixed;      // the scene's fixed objects
  std::vector<Body> removable;  // the scene's removable objects
  fcl::CollisionRequestd request;
  fcl::DistanceRequestd distance_request;

  bool collide(const Body& x, const Body& y) {
    if (settings.broad_phase) {
      if (!x.box.overlaps(y.box)) return false;
      const double rr = x.bound.radius + y.bound.radius;
      if (detail::segmentDistanceSquared(x.a, x.b, y.a, y.b) > rr * rr) return false;
      if (x.bound.exact && y.bound.exact) return true;
    }
    thread_local fcl::CollisionResultd result;  // one per arm thread
    result.clear();
    return fcl::collide(x.geometry.get(), x.world(), y.geometry.get(), y.world(), request, result) >
           0;
  }

  /// The hand is closed exactly while it carries something.
  ArmData& select(ArmId arm, const Attachment* attached) {
    arms[arm] = &preshapes[arm][attached ? 1 : 0];
    return *arms[arm];
  }

  void pose(const robot::ArmModel& model, ArmId arm, const JointVector& q,
            const Attachment* attached) {
    ArmData& d = select(arm, attached);
    DUET_THROW_UNLESS(q.size() == model.dof(), "collision world: arm " + model.name +
                                                   ": expected " + std::to_string(model.dof()) +
                                                   " joint values, got " +
                                                   std::to_string(q.size()));
    robot::jointFrames(model, q.data(), d.joint_frames.data());
    d.box = Aabb{};
    for (auto& g : d.groups) g.box = Aabb{};
    for (std::size_t i = 0; i < d.bodies.size(); ++i) {
      Body& body = d.bodies[i];  // its link is a joint index here, its origin joint <- shape
      body.placeOn(body.link < 0 ? d.base_pose : d.joint_frames[body.link]);
      d.groups[d.group_of[i]].box.extend(body.box);
    }
    for (const auto& g : d.groups) d.box.extend(g.box);
    d.carried = nullptr;
    d.lifted = nullptr;
    d.carried_id = -1;
    if (attached) {
      DUET_THROW_UNLESS(
          attached->object >= 0 && attached->object < static_cast<int>(removable.size()),
          "collision world: attached object " + std::to_string(attached->object) +
              " is not a removable object of the scene");
      d.carried = &d.carried_bodies[attached->object];
      d.carried_id = attached->object;
      const Pose world_T_tcp =
          (d.tip_joint < 0 ? d.base_pose : d.joint_frames[d.tip_joint]) * d.joint_T_tcp;
      d.carried->place(world_T_tcp * attached->tcp_T_object);
      d.box.extend(d.carried->box);
      if (attached->lifting) {
        d.lifted = &d.lifted_bodies[attached->object];
        d.lifted->place(world_T_tcp * attached->tcp_T_object);
      }
    }
  }

  /// First fixed collision of the posed arm; `what` gets its description when given.
  /// With `bodies` false only the carried object's fixed collisions (checkCarriedMotion).
  bool fixedCollision(ArmId arm, std::string* what, bool bodies = true) {
    ArmData& d = *arms[arm];
    const int n_cells = static_cast<int>(cells.size());
    const auto describe = [&](const std::string& text) {
      if (what) *what = text;
      return true;
    };
    const auto cellName = [&](int c) {
      return c == table ? std::string("table") : "cell body '" + cells[c].name + "'";
    };
    const bool bp = settings.broad_phase;  // group boxes are broad phase too
    // Without `bodies`, of the arm's bodies only those carrying adds (the closed hand's).
    const auto skip = [&](int i) { return !bodies && !d.closed_only[static_cast<std::size_t>(i)]; };
    for (const auto& g : d.groups) {
      for (int c = 0; c < n_cells; ++c) {
        if (bp && !g.box.overlaps(cells[c].box)) continue;
        for (int i : g.members)
          if (!skip(i) && !d.cell_excluded[i * n_cells + c] && collide(d.bodies[i], cells[c]))
            return describe("'" + d.bodies[i].name + "' vs " + cellName(c));
      }
      for (const Body& f : fixed) {
        if (bp && !g.box.overlaps(f.box)) continue;
        for (int i : g.members)
          if (!skip(i) && collide(d.bodies[i], f))
            return describe("'" + d.bodies[i].name + "' vs fixed object '" + f.name + "'");
      }
    }
    if (!d.parked.empty() && (!bp || d.box.overlaps(d.parked_box))) {
      const auto parkedHit = [&](const Body& x) -> const Body* {
        if (bp && !x.box.overlaps(d.parked_box)) return nullptr;
        for (const Body& p : d.parked)
          if (collide(x, p)) return &p;
        return nullptr;
      };
      for (const auto& g : d.groups) {
        if (bp && !g.box.overlaps(d.parked_box)) continue;
        for (int i : g.members)
          if (const Body* p = skip(i) ? nullptr : parkedHit(d.bodies[i]))
            return describe("'" + d.bodies[i].name + "' vs the other arm at home ('" + p->name +
                            "')");
      }
      if (d.carried)
        if (const Body* p = parkedHit(*d.carried))
          return describe("carried object vs the other arm at home ('" + p->name + "')");
    }
    for (const auto& sg : d.self_groups) {
      const Body& x = d.bodies[sg.i];
      if (bp && !x.box.overlaps(d.groups[sg.group].box)) continue;
      for (int j : sg.js)
        if (!(skip(sg.i) && skip(j)) && collide(x, d.bodies[j]))
          return describe("self '" + x.name + "' vs '" + d.bodies[j].name + "'");
    }
    if (d.carried) {
      const Body& c = *d.carried;
      for (int k = 0; k < n_cells; ++k)
        if (k == table && d.lifted ? collide(*d.lifted, exact_table) : collide(c, cells[k]))
          return describe("carried object vs " + cellName(k));
      for (const Body& f : fixed)
        if (collide(c, f)) return describe("carried object vs fixed object '" + f.name + "'");
      for (int i = 0; i < static_cast<int>(d.bodies.size()); ++i)
        if (!d.holds[i] && collide(c, d.bodies[i]))
          return describe("carried object vs '" + d.bodies[i].name + "'");
    }
    return false;
  }

  /// With `bodies` false only what the carried object hits.
  void removableHits(ArmId arm, ObjectSet& hits, bool bodies = true) {
    ArmData& d = *arms[arm];
    for (int o = 0; o < static_cast<int>(removable.size()); ++o) {
      if (o == d.carried_id || hits.test(o)) continue;
      const Body& obj = removable[o];
      if (settings.broad_phase && !d.box.overlaps(obj.box)) continue;
      bool hit = d.carried && collide(*d.carried, obj);
      for (std::size_t g = 0; !hit && g < d.groups.size(); ++g) {
        if (settings.broad_phase && !d.groups[g].box.overlaps(obj.box)) continue;
        for (int i : d.groups[g].members)
          if ((bodies || d.closed_only[static_cast<std::size_t>(i)]) &&
              (hit = collide(d.bodies[i], obj)))
            break;
      }
      if (hit) hits.set(o);
    }
  }

  // ---- conservative advancement (certifyMotion) ----

  /// A lower bound on the distance of x and y, refined with cheap bounds until it reaches
  /// `enough`; -1 when they are within settings.certify_margin of each other (then FCL's exact
  /// distance decides).
  double clearance(const Body& x, const Body& y, double enough) {
    const double margin = settings.certify_margin;
    enough = std::max(enough, margin);
    const double gap2 = detail::aabbGapSquared(x.box, y.box);
    if (gap2 > enough * enough) return std::sqrt(gap2);
    double lb = std::sqrt(gap2);
    const double rr = x.bound.radius + y.bound.radius;
    Eigen::Vector3d cx, cy;
    const double axes = std::sqrt(detail::segmentClosestPoints(x.a, x.b, y.a, y.b, cx, cy));
    const double capsules = axes - rr;
    lb = std::max(lb, capsules);
    if (lb > enough) return lb;
    // Exact: two capsules (spheres), or a capsule and a cylinder whose axis is nearest at an
    // inner point (then the cylinder's side is where its bounding capsule is).
    const auto sideOf = [&](const Body& c, const Eigen::Vector3d& at) {
      if (c.shape.type != ShapeType::Cylinder) return false;
      const Eigen::Vector3d axis = c.b - c.a;
      const double s = (at - c.a).dot(axis), len2 = axis.squaredNorm();
      return s > 1e-9 * len2 && s < (1.0 - 1e-9) * len2;
    };
    if ((x.bound.exact || sideOf(x, cx)) && (y.bound.exact || sideOf(y, cy)) &&
        !(sideOf(x, cx) && sideOf(y, cy)))
      return capsules > margin ? capsules : -1.0;
    lb = std::max({lb, detail::faceSeparation(x.shape, x.world(), y.a, y.b, y.bound.radius),
                   detail::faceSeparation(y.shape, y.world(), x.a, x.b, x.bound.radius)});
    if (lb > margin) return lb;
    // The separating axis through the capsules' nearest points, with the shapes' own supports.
    if (axes > 1e-12) {
      const Eigen::Vector3d n = (cx - cy) / axes;
      lb = std::max(
          lb, -detail::support(x.shape, x.world(), -n) - detail::support(y.shape, y.world(), n));
      if (lb > margin) return lb;
    }
    // FCL only to decide a contact, not for a longer step.
    thread_local fcl::CollisionResultd contact;
    contact.clear();
    if (fcl::collide(x.geometry.get(), x.world(), y.geometry.get(), y.world(), request, contact) >
        0)
      return -1.0;
    thread_local fcl::DistanceResultd dist;
    dist.clear();
    fcl::distance(x.geometry.get(), x.world(), y.geometry.get(), y.world(), distance_request, dist);
    // GJK's distance can overestimate (FCL issue #508): keep only what the separating axis
    // through its nearest points proves.
    Eigen::Vector3d n = dist.nearest_points[1] - dist.nearest_points[0];
    const double len = n.norm();
    if (!(len > 1e-12)) return -1.0;
    n /= len;
    const double sep =
        -detail::support(y.shape, y.world(), -n) - detail::support(x.shape, x.world(), n);
    return sep > margin ? std::max(lb, sep) : -1.0;
  }

  /// How a moving body x may approach y over a step of at most `span` (directionalStep): the
  /// joints first..last move x relative to y, `skip` (if not -1) turns y into itself, and
  /// growth[k] bounds how fast x's distance from joint k's axis grows.
  struct Approach {
    const double* growth;
    int first, last, skip;
    int index;              // x's slot in ArmData::reach (its body; the carried object's is last)
    bool relative = false;  // y is a body of the arm
  };

  /// A second step bound for a pair near contact, along a separating direction n fixed relative
  /// to y: x's extreme points (a box's corners, else its capsule's segment ends with the
  /// radius) each keep their gap beyond y's support along n until they have moved that far
  /// along n. A joint turning about an axis z through o moves a point p by at most
  /// |(p - o) x z| |n x z| along n per radian, the first factor growing by the later joints and
  /// the second by how far the earlier joints between turn z. Directions tried: between the
  /// capsules' nearest points, and y's face plane farthest from x. Returns the largest step
  /// they prove (0: none separates).
  double directionalStep(ArmData& d, const Body& x, const Body& y, const Approach& m, double span) {
    // Candidate directions first: the extreme points are needed only for those that separate.
    std::array<Eigen::Vector3d, 2> dirs;
    int n_dirs = 0;
    Eigen::Vector3d cx, cy;
    const double dist2 = detail::segmentClosestPoints(x.a, x.b, y.a, y.b, cx, cy);
    if (dist2 > 1e-24) dirs[n_dirs++] = (cx - cy) / std::sqrt(dist2);
    if (y.shape.type == ShapeType::Box || y.shape.type == ShapeType::Cylinder) {
      Eigen::Vector3d n;
      if (detail::faceSeparation(y.shape, y.world(), x.a, x.b, x.bound.radius, &n) > -1e299)
        dirs[n_dirs++] = n;
    }
    if (n_dirs == 0) return 0.0;
    // x's extreme points: its capsule's segment ends (with the radius), or a box's corners when
    // its capsule does not clear y along any candidate.
    std::array<Eigen::Vector3d, 8> pts;
    std::array<double, 2> sy;
    int n_pts = 2;
    double radius = x.bound.radius;
    pts[0] = x.a;
    pts[1] = x.b;
    bool capsule_clears = false;
    for (int c = 0; c < n_dirs; ++c) {
      sy[static_cast<std::size_t>(c)] =
          detail::support(y.shape, y.world(), dirs[static_cast<std::size_t>(c)]);
      const auto& n = dirs[static_cast<std::size_t>(c)];
      capsule_clears |= std::min(n.dot(x.a), n.dot(x.b)) - radius > sy[static_cast<std::size_t>(c)];
    }
    if (!capsule_clears) {
      if (x.shape.type != ShapeType::Box) return 0.0;
      const Pose& w = x.world();
      const Eigen::Vector3d h = 0.5 * x.shape.dims;
      for (int c = 0; c < 8; ++c)
        pts[static_cast<std::size_t>(c)] =
            w * Eigen::Vector3d((c & 1) ? h.x() : -h.x(), (c & 2) ? h.y() : -h.y(),
                                (c & 4) ? h.z() : -h.z());
      n_pts = 8;
      radius = 0.0;
    }
    // Per point and joint: travel * the distance from the axis at the end of the step (cached
    // per step for the segment ends, which serve every pair of the body).
    const std::size_t dof = d.travel.size();
    const auto reachOf = [&](const Eigen::Vector3d& pt, std::size_t k) {
      const Eigen::Vector3d v = pt - d.axis_org[k];
      const double along = v.dot(d.axis_dir[k]);
      return d.travel[k] *
             (std::sqrt(std::max(0.0, v.squaredNorm() - along * along)) + span * m.growth[k]);
    };
    std::array<double, 8 * robot::kMaxArmDof> corner_reach{};
    const double* reach = corner_reach.data();
    if (n_pts == 2) {
      auto& cached = d.reach[static_cast<std::size_t>(m.index)];
      if (d.reach_at[static_cast<std::size_t>(m.index)] != d.steps) {
        for (std::size_t k = 0; k < dof && static_cast<int>(k) <= m.last; ++k)
          if (d.travel[k] != 0.0) {
            cached[k] = reachOf(x.a, k);
            cached[dof + k] = reachOf(x.b, k);
          } else {
            cached[k] = cached[dof + k] = 0.0;
          }
        d.reach_at[static_cast<std::size_t>(m.index)] = d.steps;
      }
      reach = cached.data();
    } else {
      for (int p = 0; p < n_pts; ++p)
        for (std::size_t k = 0; k < dof && static_cast<int>(k) <= m.last; ++k)
          corner_reach[static_cast<std::size_t>(p) * dof + k] =
              d.travel[k] != 0.0 ? reachOf(pts[static_cast<std::size_t>(p)], k) : 0.0;
    }
    std::array<double, robot::kMaxArmDof> turn_before{};
    double turn = 0.0;
    for (int k = m.first; k <= m.last; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      turn_before[kk] = turn;
      if (k != m.skip) turn += d.travel[kk] * span;
    }
    double step = 0.0;
    for (int c = 0; c < n_dirs; ++c) {
      const Eigen::Vector3d& n = dirs[static_cast<std::size_t>(c)];
      std::array<double, robot::kMaxArmDof> tilt{};
      for (int k = m.first; k <= m.last; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        const double cz = n.dot(d.axis_dir[kk]);
        tilt[kk] = std::min(1.0, std::sqrt(std::max(0.0, 1.0 - cz * cz)) + turn_before[kk]);
      }
      double best = span;
      for (int p = 0; p < n_pts && best > step; ++p) {
        const double gap =
            n.dot(pts[static_cast<std::size_t>(p)]) - radius - sy[static_cast<std::size_t>(c)];
        if (!(gap > 0.0)) {
          best = 0.0;
          break;
        }
        double rate = 0.0;
        for (int k = m.first; k <= m.last; ++k)
          if (k != m.skip)
            rate += reach[static_cast<std::size_t>(p) * dof + static_cast<std::size_t>(k)] *
                    tilt[static_cast<std::size_t>(k)];
        if (rate > 0.0) best = std::min(best, gap / rate);
      }
      step = std::max(step, best);
    }
    return step;
  }

  /// At the posed configuration of a motion with the sweeps in `d`: adds the removable objects
  /// within the margin to `out.hits` and sets out.fixed_collision (fixed geometry is skipped
  /// once it is set); returns how far (in motion parameter, at most `limit`) the motion can
  /// advance before anything not yet reported could be touched.
  double advance(ArmId arm, CheckResult& out, double limit) {
    ArmData& d = *arms[arm];
    double step = limit;
    const double d_max = d.max_sweep;
    d.limiter = {nullptr, nullptr};
    // One pair: contact, or a step bound from its clearance (sweep: the pair's relative one).
    const auto pair = [&](const Body& x, const Body& y, double sweep, const Approach& m) {
      if (sweep <= 0.0) return collide(x, y);  // they keep their distance: decide as checkState
      const double c = clearance(x, y, step * sweep);
      if (c < 0.0) return true;
      if (!(c < step * sweep)) return false;
      // The directional bound costs more than the generic one: pairs of the arm (often at a
      // fixed distance) always try it, an obstacle only when it limited the previous step too.
      const auto key = std::make_pair(&x, &y);
      double f = c / sweep;
      if (m.relative || key == d.last_limiter) f = std::max(f, directionalStep(d, x, y, m, limit));
      if (f < step) {
        step = f;
        d.limiter = key;
      }
      return false;
    };
    const std::size_t dof = d.travel.size();
    const auto bodyApproach = [&](std::size_t i, int first, int skip) {
      return Approach{d.growth.data() + static_cast<std::size_t>(d.group_of[i]) * dof, first,
                      d.body_joint[i], skip, static_cast<int>(i)};
    };
    const int carried_index = static_cast<int>(d.bodies.size());
    const Approach carried_approach{d.carried_growth.data(), 0, d.tip_joint, -1, carried_index};
    const Approach lifted_approach{d.carried_growth.data(), 0, d.tip_joint, -1, carried_index + 1};
    // A static obstacle against every body (and the carried object); true on contact. The
    // table (`is_table`) meets a lifted object as the exact table against the shrunk object.
    const auto obstacle = [&](const Body& y, bool is_table, const char* excluded, int n_cells) {
      const double margin2 = settings.certify_margin * settings.certify_margin;
      // Far from it: g > margin and g >= step * sweep, compared squared.
      const auto far = [&](double g2, double sweep) {
        return g2 > margin2 && g2 >= (step * sweep) * (step * sweep);
      };
      if (far(detail::aabbGapSquared(d.box, y.box), d_max)) return false;
      // A group's box bounds its bodies' clearance: skip groups that cannot shorten the step.
      for (std::size_t k = 0; k < d.groups.size(); ++k) {
        if (far(detail::aabbGapSquared(d.groups[k].box, y.box), d.group_sweep[k])) continue;
        for (int i : d.groups[k].members)
          if (!(excluded &&
                excluded[static_cast<std::size_t>(i) * static_cast<std::size_t>(n_cells)]) &&
              pair(d.bodies[i], y, d.group_sweep[k],
                   bodyApproach(static_cast<std::size_t>(i), 0, -1)))
            return true;
      }
      if (!d.carried) return false;
      return is_table && d.lifted ? pair(*d.lifted, exact_table, d.carried_sweep, lifted_approach)
                                  : pair(*d.carried, y, d.carried_sweep, carried_approach);
    };
    if (!out.fixed_collision) {
      const int n_cells = static_cast<int>(cells.size());
      bool fixed = false;
      for (int c = 0; c < n_cells && !fixed; ++c)
        fixed = obstacle(cells[c], c == table, d.cell_excluded.data() + c, n_cells);
      for (std::size_t f = 0; f < this->fixed.size() && !fixed; ++f)
        fixed = obstacle(this->fixed[f], false, nullptr, 0);
      // The parked arm as a whole first: it is rarely near.
      const double parked_gap = d.parked.empty() ? 1e300 : detail::aabbGap(d.box, d.parked_box);
      if (parked_gap <= settings.certify_margin || parked_gap < step * d_max)
        for (std::size_t p = 0; p < d.parked.size() && !fixed; ++p)
          fixed = obstacle(d.parked[p], false, nullptr, 0);
      // Self pairs: the distal body approaches the proximal one through the joints between;
      // a first joint the proximal body lies on the axis of turns it into itself.
      const auto after = [&](std::size_t j) {
        const int first = d.body_joint[j] + 1;
        return std::make_pair(first, d.on_next_axis[j] ? first : -1);
      };
      for (std::size_t k = 0; k < d.self_pairs.size() && !fixed; ++k) {
        auto [i, j] = d.self_pairs[k];
        if (d.body_joint[i] < d.body_joint[j]) std::swap(i, j);  // i distal
        const auto [first, skip] = after(static_cast<std::size_t>(j));
        Approach m = bodyApproach(static_cast<std::size_t>(i), first, skip);
        m.relative = true;
        fixed = pair(d.bodies[i], d.bodies[j], d.self_sweep[k], m);
      }
      if (d.carried)
        for (std::size_t i = 0; i < d.bodies.size() && !fixed; ++i)
          if (!d.holds[i]) {
            const auto [first, skip] = after(i);
            fixed = pair(
                *d.carried, d.bodies[i], d.carried_rel[i],
                Approach{d.carried_growth.data(), first, d.tip_joint, skip, carried_index, true});
          }
      out.fixed_collision = fixed;
    }
    for (int o = 0; o < static_cast<int>(removable.size()); ++o) {
      if (o == d.carried_id || out.hits.test(o)) continue;
      if (obstacle(removable[o], false, nullptr, 0)) out.hits.set(o);
    }
    d.last_limiter = d.limiter;
    return step;
  }

  /// Per motion a -> b: the joints' travel and, per group (and the carried object) and joint,
  /// how fast a point's distance from that joint's axis can change (the levers of the joints
  /// after it).
  void startSweeps(ArmId arm, const JointVector& a, const JointVector& b, bool carrying,
                   double carried_extra) {
    ArmData& d = *arms[arm];
    const auto dof = static_cast<std::size_t>(a.size());
    d.travel.resize(dof);
    for (std::size_t j = 0; j < dof; ++j)
      d.travel[j] = std::abs(b[static_cast<Eigen::Index>(j)] - a[static_cast<Eigen::Index>(j)]);
    d.carrying = carrying;
    d.carried_lever.resize(dof);
    for (std::size_t j = 0; j < dof; ++j)
      d.carried_lever[j] = carrying ? d.tcp_lever[j] + carried_extra : 0.0;
    const auto growth = [&](const std::vector<double>& lever, double* g) {
      double acc = 0.0;
      for (std::size_t j = dof; j-- > 0;) {
        g[j] = acc;
        acc += lever[j] * d.travel[j];
      }
    };
    d.growth.resize(d.groups.size() * dof);
    for (std::size_t g = 0; g < d.groups.size(); ++g)
      growth(d.groups[g].lever, d.growth.data() + g * dof);
    d.carried_growth.resize(dof);
    growth(d.carried_lever, d.carried_growth.data());
  }

  /// The sweeps (ArmData::group_sweep and the rest) of a step of at most `span` from the posed
  /// configuration. A point at distance r from joint j's axis moves r |dq_j| per unit of the
  /// motion through that joint, and r grows at most by the later joints' levers: over the step
  /// each joint's lever is min(static lever, r + growth * span / 2), r bounded by the group's
  /// sphere (the carried object's capsule: distance from a line is convex along its segment).
  void stepSweeps(const robot::ArmModel& model, ArmId arm, double span) {
    ArmData& d = *arms[arm];
    const std::size_t dof = d.travel.size(), stride = dof + 1;
    ++d.steps;
    auto& org = d.axis_org;
    auto& dir = d.axis_dir;
    for (std::size_t j = 0; j < dof; ++j) {
      org[j] = d.joint_frames[j].translation();
      dir[j] = d.joint_frames[j].linear() * model.joints[j].axis;
    }
    // suffix[j]: displacement bound through joints j.. (0 past the last joint moving it), for
    // points within `radius` of the segment pa-pb.
    const auto levers = [&](const Eigen::Vector3d& pa, const Eigen::Vector3d& pb, double radius,
                            int last, const double* lever, const double* growth, double* suffix) {
      double acc = 0.0;
      const auto top = static_cast<std::size_t>(std::min<int>(last + 1, static_cast<int>(dof)));
      std::fill(suffix + top, suffix + stride, 0.0);
      for (std::size_t j = top; j-- > 0;) {
        if (d.travel[j] != 0.0) {
          const double r = std::sqrt(std::max((pa - org[j]).cross(dir[j]).squaredNorm(),
                                              (pb - org[j]).cross(dir[j]).squaredNorm())) +
                           radius;
          acc += std::min(lever[j], r + 0.5 * span * growth[j]) * d.travel[j];
        }
        suffix[j] = acc;
      }
      return acc;
    };
    d.suffix.resize(d.groups.size() * stride);
    d.carried_suffix.resize(stride);
    d.group_sweep.resize(d.groups.size());
    for (std::size_t g = 0; g < d.groups.size(); ++g) {
      const auto& group = d.groups[g];
      const Eigen::Vector3d c =
          (group.joint < 0 ? d.base_pose : d.joint_frames[static_cast<std::size_t>(group.joint)]) *
          group.center;
      d.group_sweep[g] = levers(c, c, group.radius, group.joint, group.lever.data(),
                                d.growth.data() + g * dof, d.suffix.data() + g * stride);
    }
    d.carried_sweep =
        d.carrying && d.carried
            ? levers(d.carried->a, d.carried->b, d.carried->bound.radius, d.tip_joint,
                     d.carried_lever.data(), d.carried_growth.data(), d.carried_suffix.data())
            : 0.0;
    if (!(d.carrying && d.carried))
      std::fill(d.carried_suffix.begin(), d.carried_suffix.end(), 0.0);
    // Two bodies of the arm move relative to each other only through the joints after the
    // last joint they share, so their relative displacement sums only those joints' levers.
    for (std::size_t k = 0; k < d.self_pairs.size(); ++k) {
      const auto [p, q] = d.self_pairs[k];
      const auto after = static_cast<std::size_t>(std::min(d.body_joint[p], d.body_joint[q]) + 1);
      d.self_sweep[k] = d.suffix[static_cast<std::size_t>(d.group_of[p]) * stride + after] +
                        d.suffix[static_cast<std::size_t>(d.group_of[q]) * stride + after];
    }
    for (std::size_t i = 0; i < d.bodies.size(); ++i)
      d.carried_rel[i] = d.carried_suffix[static_cast<std::size_t>(d.body_joint[i] + 1)];
    d.max_sweep = d.carrying ? d.carried_sweep : 0.0;
    for (double w : d.group_sweep) d.max_sweep = std::max(d.max_sweep, w);
  }

  bool armsTouch() {
    ArmData& p = *arms[0];
    ArmData& r = *arms[1];
    const bool bp = settings.broad_phase;
    if (bp && !p.box.overlaps(r.box)) return false;
    const auto bodyVsArm = [&](const Body& x, ArmData& other) {
      if (bp && !x.box.overlaps(other.box)) return false;
      for (const auto& g : other.groups) {
        if (bp && !x.box.overlaps(g.box)) continue;
        for (int j : g.members)
          if (collide(x, other.bodies[j])) return true;
      }
      return other.carried && collide(x, *other.carried);
    };
    for (const auto& g : p.groups) {
      if (bp && !g.box.overlaps(r.box)) continue;
      for (int i : g.members)
        if (bodyVsArm(p.bodies[i], r)) return true;
    }
    return p.carried && bodyVsArm(*p.carried, r);
  }
};

CollisionWorld::CollisionWorld(const robot::RobotModel& robot, const scene::Scene& scene)
    : CollisionWorld(robot, scene, CollisionSettings{}) {}

CollisionWorld::CollisionWorld(const robot::RobotModel& robot, const scene::Scene& scene,
                               const CollisionSettings& settings)
    : robot_(robot), scene_(scene), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.settings = settings;
  DUET_THROW_UNLESS(scene.objects.size() <= kMaxObjects,
                    "collision world: " + std::to_string(scene.objects.size()) +
                        " removable objects, at most " + std::to_string(kMaxObjects) +
                        " supported");
  DUET_THROW_UNLESS(settings.attached_tolerance >= 0.0,
                    "collision world: attached_tolerance must be non-negative");
  m.request.num_max_contacts = 1;
  m.request.enable_contact = false;
  m.request.gjk_solver_type = fcl::GST_LIBCCD;
  m.distance_request.gjk_solver_type = fcl::GST_LIBCCD;
  m.distance_request.enable_nearest_points = true;

  DUET_THROW_UNLESS(settings.padding >= 0.0 && settings.certify_margin > 0.0,
                    "collision world: padding must be non-negative, certify_margin positive");
  DUET_THROW_UNLESS(settings.certify_margin < settings.attached_tolerance,
                    "collision world: certify_margin must be below attached_tolerance (a carried "
                    "object starts that far from the table)");
  const double pad = -settings.padding;  // makeBody shrinks; a negative shrink inflates
  for (const auto& c : robot.cell_bodies) {
    if (m.table < 0 && containsTable(c.name)) {
      m.table = static_cast<int>(m.cells.size());
      m.exact_table = makeBody(c.name, c.shape, 0.0, -1, c.origin);
    }
    m.cells.push_back(makeBody(c.name, c.shape, pad, -1, c.origin));
  }
  if (m.table < 0) {
    const robot::Table& t = robot.table;
    Pose pose = Pose::Identity();
    pose.translation() =
        Eigen::Vector3d(0.5 * (t.x_min + t.x_max), 0.5 * (t.y_min + t.y_max), -0.5 * t.thickness);
    m.table = static_cast<int>(m.cells.size());
    const Shape box = Shape::box(t.x_max - t.x_min, t.y_max - t.y_min, t.thickness);
    m.exact_table = makeBody("table", box, 0.0, -1, pose);
    m.cells.push_back(makeBody("table", box, pad, -1, pose));
  }
  for (const auto& f : scene.fixed) m.fixed.push_back(makeBody(f.id, f.shape, pad, -1, f.pose));
  for (const auto& o : scene.objects)
    m.removable.push_back(makeBody(o.id, o.shape, pad, -1, o.pose));

  const int n_cells = static_cast<int>(m.cells.size());
  for (int a = 0; a < kNumArms; ++a) {
    const robot::ArmModel& model = robot.arms[a];
    for (const auto& j : model.joints)  // the step bounds take distances from unit axes
      DUET_THROW_UNLESS(std::abs(j.axis.norm() - 1.0) < 1e-9,
                        "collision world: arm " + model.name + ": joint '" + j.name +
                            "' has an axis of length " + std::to_string(j.axis.norm()) +
                            ", expected a unit vector");
    for (const auto& b : model.bodies)
      DUET_THROW_UNLESS(b.link >= 0 && b.link < static_cast<int>(model.links.size()),
                        "collision world: body '" + b.name + "' of arm " + model.name +
                            " names no link of the arm");
    m.arms[a] = &m.preshapes[a][0];
    for (int h = 0; h < 2; ++h) {
      ArmData& d = m.preshapes[a][h];
      // The model's bodies in this preshape, and the model's body index -> d.bodies index.
      const robot::HandPreshape absent =
          h == 0 ? robot::HandPreshape::Closed : robot::HandPreshape::Open;
      std::vector<const robot::CollisionBody*> kept;
      std::vector<int> index_of(model.bodies.size(), -1);
      for (std::size_t i = 0; i < model.bodies.size(); ++i)
        if (model.bodies[i].preshape != absent) {
          index_of[i] = static_cast<int>(kept.size());
          kept.push_back(&model.bodies[i]);
        }
      d.joint_frames.assign(static_cast<std::size_t>(model.dof()), Pose::Identity());
      d.base_pose = model.base_pose;
      if (model.tip >= 0) {
        const auto& tip = model.links[static_cast<std::size_t>(model.tip)];
        d.tip_joint = tip.joint;
        d.joint_T_tcp = tip.offset * model.tip_to_tcp;
      }
      d.sample = JointVector::Zero(model.dof());
      const int n_bodies = static_cast<int>(kept.size());
      for (const robot::CollisionBody* bp : kept) {
        const auto& b = *bp;
        // Placed on its link's joint frame directly: no link poses per check.
        const auto& link = model.links[static_cast<std::size_t>(b.link)];
        d.bodies.push_back(makeBody(b.name, b.shape, 0.0, link.joint, link.offset * b.origin));
        // The hand: every link the last joint moves rigidly (the flange, palm, fingers, TCP).
        const int joint = model.links[b.link].joint;
        d.holds.push_back(model.dof() > 0 && joint == model.dof() - 1);
        d.closed_only.push_back(b.preshape == robot::HandPreshape::Closed);
      }
      d.cell_excluded.assign(static_cast<std::size_t>(n_bodies) * n_cells, 0);
      const auto in_model = [&](int i) {
        return i >= 0 && i < static_cast<int>(model.bodies.size());
      };
      for (const auto& [body, cell] : model.cell_exclusions) {
        DUET_THROW_UNLESS(in_model(body) && cell >= 0 && cell < n_cells,
                          "collision world: arm " + model.name + ": cell exclusion out of range");
        if (index_of[body] >= 0) d.cell_excluded[index_of[body] * n_cells + cell] = 1;
      }
      for (const auto& [i, j] : model.self_pairs) {
        DUET_THROW_UNLESS(in_model(i) && in_model(j),
                          "collision world: arm " + model.name + ": self pair out of range");
        if (index_of[i] >= 0 && index_of[j] >= 0)
          d.self_pairs.emplace_back(index_of[i], index_of[j]);
      }
      for (const auto& o : scene.objects) {
        d.carried_bodies.push_back(makeBody(o.id, o.shape, 0.0, -1, o.pose));
        d.lifted_bodies.push_back(makeBody(o.id, o.shape, settings.attached_tolerance, -1, o.pose));
      }
      for (const robot::CollisionBody* bp : kept) {
        const auto& b = *bp;
        d.lever.push_back(bodyLever(model, b));
        d.body_joint.push_back(model.links[static_cast<std::size_t>(b.link)].joint);
      }
      for (int i = 0; i < n_bodies; ++i) {
        const int next = d.body_joint[static_cast<std::size_t>(i)] + 1;
        bool on = false;
        if (next < model.dof()) {
          const auto& jn = model.joints[static_cast<std::size_t>(next)];
          const Eigen::Vector3d p = jn.origin.translation(), z = jn.origin.linear() * jn.axis;
          const Body& body = d.bodies[static_cast<std::size_t>(i)];
          on = body.shape.type != ShapeType::Box &&  // the others are symmetric about that segment
               (body.link_a - p).cross(z).norm() < 1e-9 && (body.link_b - p).cross(z).norm() < 1e-9;
        }
        d.on_next_axis.push_back(on);
      }
      d.tcp_lever = tcpLever(model);
      for (int i = 0; i < n_bodies; ++i) {
        std::size_t g = 0;
        while (g < d.groups.size() && d.body_joint[d.groups[g].members.front()] != d.body_joint[i])
          ++g;
        if (g == d.groups.size()) d.groups.push_back({});
        d.groups[g].members.push_back(i);
        d.group_of.push_back(static_cast<int>(g));
      }
      for (auto& group : d.groups) {
        group.joint = d.body_joint[static_cast<std::size_t>(group.members.front())];
        Aabb ends;
        for (int i : group.members) {
          ends.extend({d.bodies[i].link_a, d.bodies[i].link_a});
          ends.extend({d.bodies[i].link_b, d.bodies[i].link_b});
        }
        group.center = 0.5 * (ends.lo + ends.hi);
        group.lever.assign(static_cast<std::size_t>(model.dof()), 0.0);
        for (int i : group.members) {
          const Body& body = d.bodies[i];
          group.radius = std::max(group.radius, std::max((body.link_a - group.center).norm(),
                                                         (body.link_b - group.center).norm()) +
                                                    body.bound.radius);
          for (std::size_t j = 0; j < group.lever.size(); ++j)
            group.lever[j] = std::max(group.lever[j], d.lever[i][j]);
        }
      }
      for (const auto& pair : d.self_pairs) {
        const int i = pair.first, j = pair.second;  // Clang 14 cannot capture bindings
        const int g = d.group_of[j];
        auto it = std::find_if(d.self_groups.begin(), d.self_groups.end(),
                               [&](const auto& sg) { return sg.i == i && sg.group == g; });
        if (it == d.self_groups.end()) it = d.self_groups.insert(d.self_groups.end(), {i, g, {}});
        it->js.push_back(j);
      }
      d.reach.assign(d.bodies.size() + 2, {});
      d.reach_at.assign(d.bodies.size() + 2, 0);
      d.carried_rel.assign(d.bodies.size(), 0.0);
      d.self_sweep.assign(d.self_pairs.size(), 0.0);
    }
  }
  if (settings.other_arm_at_home) {
    for (int a = 0; a < kNumArms; ++a) {
      const robot::ArmModel& other = robot.arms[1 - a];
      if (other.home.size() != other.dof()) continue;
      std::vector<Pose> poses(other.links.size(), Pose::Identity());
      robot::forwardKinematics(other, other.home.data(), poses.data());
      for (ArmData& d : m.preshapes[a])
        for (const auto& b : other.bodies) {
          if (b.preshape == robot::HandPreshape::Closed) continue;  // open, at rest
          d.parked.push_back(makeBody(b.name, b.shape, pad, -1, poses[b.link] * b.origin));
          d.parked_box.extend(d.parked.back().box);
        }
    }
  }
}

CollisionWorld::~CollisionWorld() = default;

std::uint64_t CollisionWorld::collisionChecks() const {
  std::uint64_t sum = 0;
  for (const auto& c : checks_) sum += c.n.load(std::memory_order_relaxed);
  return sum;
}

std::uint64_t CollisionWorld::collisionChecks(ArmId arm) const {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  return checks_[static_cast<std::size_t>(arm)].n.load(std::memory_order_relaxed);
}

const CollisionSettings& CollisionWorld::settings() const { return impl_->settings; }

CheckResult CollisionWorld::checkState(ArmId arm, const JointVector& q,
                                       const Attachment* attached) {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  count(arm);
  impl_->pose(robot_.arms[arm], arm, q, attached);
  CheckResult out;
  out.fixed_collision = impl_->fixedCollision(arm, nullptr);
  impl_->removableHits(arm, out.hits);
  return out;
}

CheckResult CollisionWorld::checkMotion(ArmId arm, const JointVector& a, const JointVector& b,
                                        double resolution, const Attachment* attached,
                                        bool stop_on_fixed) {
  DUET_THROW_UNLESS(resolution > 0.0 && std::isfinite(resolution),
                    "collision world: motion resolution must be positive");
  DUET_THROW_UNLESS(a.size() == b.size(), "collision world: motion ends differ in size");
  const double span = a.size() == 0 ? 0.0 : (b - a).cwiseAbs().maxCoeff();
  return sampleMotion(arm, a, b, span / resolution, attached, stop_on_fixed);
}

CheckResult CollisionWorld::certifyMotion(ArmId arm, const JointVector& a, const JointVector& b,
                                          const Attachment* attached, bool stop_on_fixed,
                                          const ObjectSet& ignore) {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  DUET_THROW_UNLESS(a.size() == b.size(), "collision world: motion ends differ in size");
  const robot::ArmModel& model = robot_.arms[arm];
  DUET_THROW_UNLESS(a.size() == model.dof(), "collision world: arm " + model.name + ": expected " +
                                                 std::to_string(model.dof()) +
                                                 " joint values, got " + std::to_string(a.size()));
  ArmData& d = impl_->select(arm, attached);
  double carried_extra = 0.0;
  if (attached && attached->object >= 0 &&
      attached->object < static_cast<int>(impl_->removable.size()))
    carried_extra = attached->tcp_T_object.translation().norm() +
                    detail::shapeExtent(d.carried_bodies[attached->object].shape);
  impl_->startSweeps(arm, a, b, attached != nullptr, carried_extra);
  d.last_limiter = {nullptr, nullptr};  // each motion on its own: answers independent of history
  CheckResult out;
  out.hits = ignore;  // reported objects are not looked at again
  JointVector& s = d.sample;
  // Each step is bounded by the levers of its own start configuration, valid for `horizon`
  // of the motion parameter; the horizon doubles while steps reach it.
  double horizon = 1.0;
  for (double t = 0.0;;) {
    s.noalias() = a + t * (b - a);
    if (t >= 1.0) s = b;  // exact end
    count(arm);
    impl_->pose(model, arm, s, attached);
    const double span = std::min(horizon, 1.0 - t);
    impl_->stepSweeps(model, arm, span);
    const double step = impl_->advance(arm, out, span);
    if ((out.fixed_collision && stop_on_fixed) || t >= 1.0) break;
    t = std::min(1.0, t + step);
    horizon = 2.0 * step;
  }
  out.hits &= ~ignore;
  return out;
}

CheckResult CollisionWorld::checkCarriedMotion(ArmId arm, const JointVector& a,
                                               const JointVector& b, double resolution,
                                               const Attachment& attached, bool stop_on_fixed) {
  DUET_THROW_UNLESS(resolution > 0.0 && std::isfinite(resolution),
                    "collision world: motion resolution must be positive");
  DUET_THROW_UNLESS(a.size() == b.size(), "collision world: motion ends differ in size");
  const double span = a.size() == 0 ? 0.0 : (b - a).cwiseAbs().maxCoeff();
  return sampleMotion(arm, a, b, span / resolution, &attached, stop_on_fixed, false);
}

CheckResult CollisionWorld::sampleMotion(ArmId arm, const JointVector& a, const JointVector& b,
                                         double steps, const Attachment* attached,
                                         bool stop_on_fixed, bool bodies) {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  const int segments = a.size() == 0 ? 0 : static_cast<int>(std::ceil(std::max(0.0, steps - 1e-9)));
  CheckResult out;
  JointVector& s = impl_->select(arm, attached).sample;
  for (int i = 0; i <= segments; ++i) {
    const double t = segments == 0 ? 0.0 : static_cast<double>(i) / segments;
    s.noalias() = a + t * (b - a);
    if (i == segments) s = b;  // exact end
    count(arm);
    impl_->pose(robot_.arms[arm], arm, s, attached);
    if (!out.fixed_collision) out.fixed_collision = impl_->fixedCollision(arm, nullptr, bodies);
    impl_->removableHits(arm, out.hits, bodies);
    if (out.fixed_collision && stop_on_fixed) break;
  }
  return out;
}

struct ArmSnapshot::Data {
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

ArmSnapshot CollisionWorld::snapshot(ArmId arm, const JointVector& q, const Attachment* attached) {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  impl_->pose(robot_.arms[arm], arm, q, attached);
  const ArmData& d = *impl_->arms[arm];
  ArmSnapshot out;
  out.data_ = std::make_unique<ArmSnapshot::Data>();
  ArmSnapshot::Data& s = *out.data_;
  s.arm = arm;
  s.closed = attached != nullptr;
  s.bodies.reserve(d.bodies.size());
  for (const Body& b : d.bodies) s.bodies.push_back(b.placement());
  s.groups.reserve(d.groups.size());
  for (const auto& g : d.groups) s.groups.push_back(g.box);
  s.box = d.box;
  s.carried = d.carried_id;
  if (d.carried) s.carried_at = d.carried->placement();
  return out;
}

bool CollisionWorld::armsCollide(const ArmSnapshot& first, const ArmSnapshot& second) {
  const ArmSnapshot* snaps[kNumArms] = {&first, &second};
  for (int a = 0; a < kNumArms; ++a)
    DUET_THROW_UNLESS(snaps[a]->data_ && snaps[a]->data_->arm == a,
                      "collision world: armsCollide needs a snapshot of R1, then one of R2");
  count(kNumArms);
  if (impl_->settings.broad_phase && !first.data_->box.overlaps(second.data_->box)) return false;
  for (int a = 0; a < kNumArms; ++a) {
    const ArmSnapshot::Data& s = *snaps[a]->data_;
    ArmData& d = impl_->preshapes[a][s.closed ? 1 : 0];
    impl_->arms[a] = &d;
    for (std::size_t i = 0; i < d.bodies.size(); ++i) d.bodies[i].restore(s.bodies[i]);
    for (std::size_t g = 0; g < d.groups.size(); ++g) d.groups[g].box = s.groups[g];
    d.box = s.box;
    d.carried_id = s.carried;
    d.carried = s.carried >= 0 ? &d.carried_bodies[static_cast<std::size_t>(s.carried)] : nullptr;
    d.lifted = nullptr;  // armsTouch does not look at the table
    if (d.carried) d.carried->restore(s.carried_at);
  }
  return impl_->armsTouch();
}

bool CollisionWorld::armsCollide(const JointVector& q1, const Attachment* attached1,
                                 const JointVector& q2, const Attachment* attached2) {
  count(kNumArms);
  impl_->pose(robot_.arms[0], 0, q1, attached1);
  impl_->pose(robot_.arms[1], 1, q2, attached2);
  return impl_->armsTouch();
}

std::string CollisionWorld::describeFixedCollision(ArmId arm, const JointVector& q,
                                                   const Attachment* attached) {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  impl_->pose(robot_.arms[arm], arm, q, attached);
  std::string what;
  impl_->fixedCollision(arm, &what);
  return what;
}

}  // namespace duet::collision
