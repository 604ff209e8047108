#include "duet/collision/collision_world.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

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

/// Per joint j, a bound on the distance from joint j's axis of any point of the bodies it
/// moves, of the TCP and of an object of extent `carried` held at the TCP: the sum of the chain
/// offsets after j plus the farthest body (or TCP + object) from the last joint's frame.
std::vector<double> leverArms(const robot::ArmModel& model, double carried) {
  const int dof = model.dof();
  std::vector<double> after(static_cast<std::size_t>(dof) + 1, 0.0);
  for (int j = dof - 1; j >= 0; --j)
    after[j] = after[j + 1] + (j + 1 < dof ? model.joints[j + 1].origin.translation().norm() : 0.0);
  // Farthest point of a body, measured from the frame of the joint moving it, plus the chain
  // from that joint to the last one (a conservative but simple bound).
  double tail = 0.0;
  for (const auto& b : model.bodies) {
    const auto& link = model.links[b.link];
    const double reach = link.offset.translation().norm() + b.origin.translation().norm() +
                         0.5 * b.shape.dims.norm() + b.shape.dims.x();
    tail = std::max(tail, reach);
  }
  if (model.tip >= 0) {
    const auto& tip = model.links[model.tip];
    tail = std::max(
        tail, tip.offset.translation().norm() + model.tip_to_tcp.translation().norm() + carried);
  }
  std::vector<double> lever(static_cast<std::size_t>(dof));
  for (int j = 0; j < dof; ++j) lever[j] = after[j] + tail;
  return lever;
}

}  // namespace

/// One collision primitive with its FCL geometry, bounding volumes and current world pose.
struct Body {
  std::string name;
  Shape shape;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  int link = -1;                   // index into the arm's links; -1: static (world)
  Pose origin = Pose::Identity();  // link <- shape (world <- shape when static)
  detail::BoundingCapsule bound;   // in the shape frame
  // Current world placement (static bodies: set once).
  Pose world = Pose::Identity();
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  Aabb box;

  void place(const Pose& world_T_shape) noexcept {
    world = world_T_shape;
    a = world * bound.a;
    b = world * bound.b;
    box = detail::shapeAabb(shape, world);
  }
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
  body.place(origin);
  return body;
}

struct ArmData {
  std::vector<Pose> link_poses;
  std::vector<Body> bodies;
  std::vector<char> holds;          // body rigid with the hand: never checked vs the carried object
  std::vector<char> cell_excluded;  // bodies x cells
  std::vector<std::pair<int, int>> self_pairs;
  JointVector sample;                // checkMotion scratch
  Body* carried = nullptr;           // the attached object's body while posed (in carried_bodies)
  std::vector<Body> carried_bodies;  // one per removable object, shrunk
  ObjectId carried_id = -1;
  Aabb box;                  // of every body (and the carried object)
  std::vector<Body> parked;  // the other arm's bodies at its home (other_arm_at_home)
  Aabb parked_box;
  std::vector<double> lever;  // per joint: bound on any body point's distance from its axis
};

struct CollisionWorld::Impl {
  CollisionSettings settings;
  std::array<ArmData, kNumArms> arms;
  std::vector<Body> cells;      // the robot's cell bodies (+ the table when the model has none)
  int table = -1;               // index into cells
  Body exact_table;             // unpadded, for carried objects
  std::vector<Body> fixed;      // the scene's fixed objects
  std::vector<Body> removable;  // the scene's removable objects
  fcl::CollisionRequestd request;

  bool collide(const Body& x, const Body& y) {
    if (settings.broad_phase) {
      if (!x.box.overlaps(y.box)) return false;
      const double rr = x.bound.radius + y.bound.radius;
      if (detail::segmentDistanceSquared(x.a, x.b, y.a, y.b) > rr * rr) return false;
      if (x.bound.exact && y.bound.exact) return true;
    }
    thread_local fcl::CollisionResultd result;  // one per arm thread
    result.clear();
    return fcl::collide(x.geometry.get(), x.world, y.geometry.get(), y.world, request, result) > 0;
  }

  void pose(const robot::ArmModel& model, ArmId arm, const JointVector& q,
            const Attachment* attached) {
    ArmData& d = arms[arm];
    DUET_THROW_UNLESS(q.size() == model.dof(), "collision world: arm " + model.name +
                                                   ": expected " + std::to_string(model.dof()) +
                                                   " joint values, got " +
                                                   std::to_string(q.size()));
    robot::forwardKinematics(model, q.data(), d.link_poses.data());
    d.box = Aabb{};
    for (Body& body : d.bodies) {
      body.place(d.link_poses[body.link] * body.origin);
      d.box.extend(body.box);
    }
    d.carried = nullptr;
    d.carried_id = -1;
    if (attached) {
      DUET_THROW_UNLESS(
          attached->object >= 0 && attached->object < static_cast<int>(removable.size()),
          "collision world: attached object " + std::to_string(attached->object) +
              " is not a removable object of the scene");
      d.carried = &d.carried_bodies[attached->object];
      d.carried_id = attached->object;
      const Pose world_T_tcp = d.link_poses[model.tip] * model.tip_to_tcp;
      d.carried->place(world_T_tcp * attached->tcp_T_object);
      d.box.extend(d.carried->box);
    }
  }

  /// First fixed collision of the posed arm; `what` gets its description when given.
  bool fixedCollision(ArmId arm, std::string* what) {
    ArmData& d = arms[arm];
    const int n_cells = static_cast<int>(cells.size());
    const auto describe = [&](const std::string& text) {
      if (what) *what = text;
      return true;
    };
    const auto cellName = [&](int c) {
      return c == table ? std::string("table") : "cell body '" + cells[c].name + "'";
    };
    for (int i = 0; i < static_cast<int>(d.bodies.size()); ++i) {
      const Body& body = d.bodies[i];
      for (int c = 0; c < n_cells; ++c)
        if (!d.cell_excluded[i * n_cells + c] && collide(body, cells[c]))
          return describe("'" + body.name + "' vs " + cellName(c));
      for (const Body& f : fixed)
        if (collide(body, f))
          return describe("'" + body.name + "' vs fixed object '" + f.name + "'");
    }
    if (!d.parked.empty() && (!settings.broad_phase || d.box.overlaps(d.parked_box))) {
      const auto parkedHit = [&](const Body& x) -> const Body* {
        for (const Body& p : d.parked)
          if (collide(x, p)) return &p;
        return nullptr;
      };
      for (const Body& body : d.bodies)
        if (const Body* p = parkedHit(body))
          return describe("'" + body.name + "' vs the other arm at home ('" + p->name + "')");
      if (d.carried)
        if (const Body* p = parkedHit(*d.carried))
          return describe("carried object vs the other arm at home ('" + p->name + "')");
    }
    for (const auto& [i, j] : d.self_pairs)
      if (collide(d.bodies[i], d.bodies[j]))
        return describe("self '" + d.bodies[i].name + "' vs '" + d.bodies[j].name + "'");
    if (d.carried) {
      const Body& c = *d.carried;
      for (int k = 0; k < n_cells; ++k)
        if (collide(c, k == table ? exact_table : cells[k]))
          return describe("carried object vs " + cellName(k));
      for (const Body& f : fixed)
        if (collide(c, f)) return describe("carried object vs fixed object '" + f.name + "'");
      for (int i = 0; i < static_cast<int>(d.bodies.size()); ++i)
        if (!d.holds[i] && collide(c, d.bodies[i]))
          return describe("carried object vs '" + d.bodies[i].name + "'");
    }
    return false;
  }

  void removableHits(ArmId arm, ObjectSet& hits) {
    ArmData& d = arms[arm];
    for (int o = 0; o < static_cast<int>(removable.size()); ++o) {
      if (o == d.carried_id || hits.test(o)) continue;
      const Body& obj = removable[o];
      if (settings.broad_phase && !d.box.overlaps(obj.box)) continue;
      bool hit = d.carried && collide(*d.carried, obj);
      for (std::size_t i = 0; !hit && i < d.bodies.size(); ++i) hit = collide(d.bodies[i], obj);
      if (hit) hits.set(o);
    }
  }

  bool armsTouch() {
    ArmData& p = arms[0];
    ArmData& r = arms[1];
    if (settings.broad_phase && !p.box.overlaps(r.box)) return false;
    const auto bodyVsArm = [&](const Body& x, ArmData& other) {
      if (settings.broad_phase && !x.box.overlaps(other.box)) return false;
      for (const Body& y : other.bodies)
        if (collide(x, y)) return true;
      return other.carried && collide(x, *other.carried);
    };
    for (const Body& x : p.bodies)
      if (bodyVsArm(x, r)) return true;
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

  DUET_THROW_UNLESS(settings.padding >= 0.0 && settings.max_displacement > 0.0,
                    "collision world: padding must be non-negative, max_displacement positive");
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
    ArmData& d = m.arms[a];
    d.link_poses.assign(model.links.size(), Pose::Identity());
    d.sample = JointVector::Zero(model.dof());
    const int n_bodies = static_cast<int>(model.bodies.size());
    for (const auto& b : model.bodies) {
      DUET_THROW_UNLESS(b.link >= 0 && b.link < static_cast<int>(model.links.size()),
                        "collision world: body '" + b.name + "' of arm " + model.name +
                            " names no link of the arm");
      d.bodies.push_back(makeBody(b.name, b.shape, 0.0, b.link, b.origin));
      // The hand: every link the last joint moves rigidly (the flange, palm, fingers, TCP).
      const int joint = model.links[b.link].joint;
      d.holds.push_back(model.dof() > 0 && joint == model.dof() - 1);
    }
    d.cell_excluded.assign(static_cast<std::size_t>(n_bodies) * n_cells, 0);
    for (const auto& [body, cell] : model.cell_exclusions) {
      DUET_THROW_UNLESS(body >= 0 && body < n_bodies && cell >= 0 && cell < n_cells,
                        "collision world: arm " + model.name + ": cell exclusion out of range");
      d.cell_excluded[body * n_cells + cell] = 1;
    }
    for (const auto& [i, j] : model.self_pairs) {
      DUET_THROW_UNLESS(i >= 0 && i < n_bodies && j >= 0 && j < n_bodies,
                        "collision world: arm " + model.name + ": self pair out of range");
      d.self_pairs.emplace_back(i, j);
    }
    double carried_extent = 0.0;
    for (const auto& o : scene.objects) {
      d.carried_bodies.push_back(makeBody(o.id, o.shape, settings.attached_tolerance, -1, o.pose));
      carried_extent = std::max(carried_extent, 0.5 * o.shape.dims.norm() + o.shape.dims.x());
    }
    d.lever = leverArms(model, carried_extent);
  }
  if (settings.other_arm_at_home) {
    for (int a = 0; a < kNumArms; ++a) {
      const robot::ArmModel& other = robot.arms[1 - a];
      if (other.home.size() != other.dof()) continue;
      std::vector<Pose> poses(other.links.size(), Pose::Identity());
      robot::forwardKinematics(other, other.home.data(), poses.data());
      ArmData& d = m.arms[a];
      for (const auto& b : other.bodies) {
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
                                          const Attachment* attached, bool stop_on_fixed) {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  DUET_THROW_UNLESS(a.size() == b.size(), "collision world: motion ends differ in size");
  const auto& lever = impl_->arms[arm].lever;
  double sweep = 0.0;  // bound on any body point's displacement along the motion
  for (Eigen::Index j = 0; j < a.size() && j < static_cast<Eigen::Index>(lever.size()); ++j)
    sweep += std::abs(b[j] - a[j]) * lever[static_cast<std::size_t>(j)];
  return sampleMotion(arm, a, b, sweep / impl_->settings.max_displacement, attached, stop_on_fixed);
}

CheckResult CollisionWorld::sampleMotion(ArmId arm, const JointVector& a, const JointVector& b,
                                         double steps, const Attachment* attached,
                                         bool stop_on_fixed) {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  const int segments = a.size() == 0 ? 0 : static_cast<int>(std::ceil(std::max(0.0, steps - 1e-9)));
  CheckResult out;
  JointVector& s = impl_->arms[arm].sample;
  for (int i = 0; i <= segments; ++i) {
    const double t = segments == 0 ? 0.0 : static_cast<double>(i) / segments;
    s.noalias() = a + t * (b - a);
    if (i == segments) s = b;  // exact end
    count(arm);
    impl_->pose(robot_.arms[arm], arm, s, attached);
    if (!out.fixed_collision) out.fixed_collision = impl_->fixedCollision(arm, nullptr);
    impl_->removableHits(arm, out.hits);
    if (out.fixed_collision && stop_on_fixed) break;
  }
  return out;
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
