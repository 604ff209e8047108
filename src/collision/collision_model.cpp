// Building the collision model: bodies, rigid groups, levers, preshape body sets and the
// allowed-collision table, once per robot and scene.

#include "duet/collision/collision_model.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "duet/core/error.hpp"
#include "duet/robot/kinematics.hpp"
#include "model_data.hpp"

namespace duet::collision {

using detail::Aabb;
using detail::ArmBodies;
using detail::Body;
using detail::makeBodyGeometry;

namespace {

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

void checkArmModel(const robot::ArmModel& model) {
  for (const auto& j : model.joints)  // the step bounds take distances from unit axes
    DUET_THROW_UNLESS(std::abs(j.axis.norm() - 1.0) < 1e-9,
                      "collision world: arm " + model.name + ": joint '" + j.name +
                          "' has an axis of length " + std::to_string(j.axis.norm()) +
                          ", expected a unit vector");
  for (const auto& b : model.bodies)
    DUET_THROW_UNLESS(b.link >= 0 && b.link < static_cast<int>(model.links.size()),
                      "collision world: body '" + b.name + "' of arm " + model.name +
                          " names no link of the arm");
}

/// The allowed-collision table of the arm in preshape `absent`'s complement (`kept`: the
/// model's bodies in it, `index_of`: model body index -> kept index): a self pair is checked
/// only when the robot lists it, a cell pair unless the robot excludes it, the carried object
/// against every body but the hand's.
detail::AllowedCollisions allowedTable(const robot::ArmModel& model, int n_cells,
                                       const std::vector<int>& index_of,
                                       const std::vector<char>& holds) {
  const int n = static_cast<int>(holds.size());
  detail::AllowedCollisions t(n, n_cells);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) t.set(i, j, true);
  const auto in_model = [&](int i) { return i >= 0 && i < static_cast<int>(model.bodies.size()); };
  for (const auto& [body, cell] : model.cell_exclusions) {
    DUET_THROW_UNLESS(in_model(body) && cell >= 0 && cell < n_cells,
                      "collision world: arm " + model.name + ": cell exclusion out of range");
    if (index_of[body] >= 0) t.set(index_of[body], t.cellEntry(cell), true);
  }
  for (const auto& [i, j] : model.self_pairs) {
    DUET_THROW_UNLESS(in_model(i) && in_model(j),
                      "collision world: arm " + model.name + ": self pair out of range");
    if (index_of[i] >= 0 && index_of[j] >= 0) {
      t.set(index_of[i], index_of[j], false);
      t.set(index_of[j], index_of[i], false);
    }
  }
  for (int i = 0; i < n; ++i) t.set(i, t.carriedEntry(), holds[static_cast<std::size_t>(i)] != 0);
  return t;
}

/// Arm `model` in one hand preshape: the model's bodies but those of `absent`.
ArmBodies armBodies(const robot::ArmModel& model, robot::HandPreshape absent, int n_cells) {
  ArmBodies d;
  std::vector<const robot::CollisionBody*> kept;
  std::vector<int> index_of(model.bodies.size(), -1);
  for (std::size_t i = 0; i < model.bodies.size(); ++i)
    if (model.bodies[i].preshape != absent) {
      index_of[i] = static_cast<int>(kept.size());
      kept.push_back(&model.bodies[i]);
    }
  d.dof = model.dof();
  d.base_pose = model.base_pose;
  if (model.tip >= 0) {
    const auto& tip = model.links[static_cast<std::size_t>(model.tip)];
    d.tip_joint = tip.joint;
    d.joint_T_tcp = tip.offset * model.tip_to_tcp;
  }
  const int n_bodies = static_cast<int>(kept.size());
  for (const robot::CollisionBody* bp : kept) {
    const auto& b = *bp;
    // Placed on its link's joint frame directly: no link poses per check.
    const auto& link = model.links[static_cast<std::size_t>(b.link)];
    d.bodies.push_back(makeBodyGeometry(b.name, b.shape, 0.0, link.joint, link.offset * b.origin));
    // The hand: every link the last joint moves rigidly (the flange, palm, fingers, TCP).
    d.holds.push_back(model.dof() > 0 && link.joint == model.dof() - 1);
    d.closed_only.push_back(b.preshape == robot::HandPreshape::Closed);
    d.lever.push_back(bodyLever(model, b));
    d.body_joint.push_back(link.joint);
  }
  d.allowed = allowedTable(model, n_cells, index_of, d.holds);
  d.cell_excluded.assign(static_cast<std::size_t>(n_bodies) * n_cells, 0);
  for (int i = 0; i < n_bodies; ++i)
    for (int c = 0; c < n_cells; ++c)
      d.cell_excluded[static_cast<std::size_t>(i * n_cells + c)] =
          d.allowed.allowed(i, d.allowed.cellEntry(c));
  // The self pairs to check, in the robot's order.
  for (const auto& [i, j] : model.self_pairs)
    if (index_of[i] >= 0 && index_of[j] >= 0 && !d.allowed.allowed(index_of[i], index_of[j]))
      d.self_pairs.emplace_back(index_of[i], index_of[j]);
  for (int i = 0; i < n_bodies; ++i) {
    const int next = d.body_joint[static_cast<std::size_t>(i)] + 1;
    bool on = false;
    if (next < model.dof()) {
      const auto& jn = model.joints[static_cast<std::size_t>(next)];
      const Eigen::Vector3d p = jn.origin.translation(), z = jn.origin.linear() * jn.axis;
      const auto& body = d.bodies[static_cast<std::size_t>(i)];
      on = body.shape.type != ShapeType::Box &&   // the primitives but boxes are symmetric
           body.shape.type != ShapeType::Hull &&  // about that segment
           (body.link_a - p).cross(z).norm() < 1e-9 && (body.link_b - p).cross(z).norm() < 1e-9;
    }
    d.on_next_axis.push_back(on);
  }
  d.tcp_lever = tcpLever(model);
  for (int i = 0; i < n_bodies; ++i) {
    std::size_t g = 0;
    while (g < d.groups.size() && d.body_joint[d.groups[g].members.front()] != d.body_joint[i]) ++g;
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
      const auto& body = d.bodies[i];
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
  return d;
}

}  // namespace

namespace detail {

AllowedCollisions::AllowedCollisions(int bodies, int cells)
    : n_(bodies), cells_(cells), table_(static_cast<std::size_t>(bodies) * width(), 0) {}

void AllowedCollisions::set(int body, int entry, bool allowed) {
  table_[static_cast<std::size_t>(body) * width() + static_cast<std::size_t>(entry)] = allowed;
}

}  // namespace detail

CollisionModel::CollisionModel(const robot::RobotModel& robot, const scene::Scene& scene,
                               const CollisionSettings& settings)
    : robot_(robot), scene_(scene) {
  auto data = std::make_unique<Data>();
  Data& m = *data;
  m.robot = &robot;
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
  const double pad = -settings.padding;  // makeBodyGeometry shrinks; a negative shrink inflates
  const auto placed = [&](std::string name, const Shape& shape, double shrink, const Pose& pose) {
    return Body(m.statics.emplace_back(makeBodyGeometry(std::move(name), shape, shrink, -1, pose)));
  };
  for (const auto& c : robot.cell_bodies) {
    if (m.table < 0 && containsTable(c.name)) {
      m.table = static_cast<int>(m.cells.size());
      m.exact_table = placed(c.name, c.shape, 0.0, c.origin);
    }
    m.cells.push_back(placed(c.name, c.shape, pad, c.origin));
  }
  if (m.table < 0) {
    const robot::Table& t = robot.table;
    Pose pose = Pose::Identity();
    pose.translation() =
        Eigen::Vector3d(0.5 * (t.x_min + t.x_max), 0.5 * (t.y_min + t.y_max), -0.5 * t.thickness);
    m.table = static_cast<int>(m.cells.size());
    const Shape box = Shape::box(t.x_max - t.x_min, t.y_max - t.y_min, t.thickness);
    m.exact_table = placed("table", box, 0.0, pose);
    m.cells.push_back(placed("table", box, pad, pose));
  }
  for (const auto& f : scene.fixed) m.fixed.push_back(placed(f.id, f.shape, pad, f.pose));
  for (const auto& o : scene.objects) m.removable.push_back(placed(o.id, o.shape, pad, o.pose));
  if (settings.object_grid) {
    std::vector<Aabb> boxes;
    for (const Body& o : m.removable) boxes.push_back(o.box);
    m.object_grid = detail::ObjectGrid(boxes);
  }

  const int n_cells = static_cast<int>(m.cells.size());
  for (int a = 0; a < kNumArms; ++a) {
    const robot::ArmModel& model = robot.arms[a];
    checkArmModel(model);
    m.arms[a][0] = armBodies(model, robot::HandPreshape::Closed, n_cells);
    m.arms[a][1] = armBodies(model, robot::HandPreshape::Open, n_cells);
  }
  for (const auto& o : scene.objects) {
    m.carried.push_back(makeBodyGeometry(o.id, o.shape, 0.0, -1, o.pose));
    m.lifted.push_back(makeBodyGeometry(o.id, o.shape, settings.attached_tolerance, -1, o.pose));
  }
  if (settings.other_arm_at_home) {
    for (int a = 0; a < kNumArms; ++a) {
      const robot::ArmModel& other = robot.arms[1 - a];
      if (other.home.size() != other.dof()) continue;
      std::vector<Pose> poses(other.links.size(), Pose::Identity());
      robot::forwardKinematics(other, other.home.data(), poses.data());
      for (const auto& b : other.bodies) {
        if (b.preshape == robot::HandPreshape::Closed) continue;  // open, at rest
        m.parked[a].push_back(placed(b.name, b.shape, pad, poses[b.link] * b.origin));
      }
    }
  }
  for (int a = 0; a < kNumArms; ++a)
    for (ArmBodies& d : m.arms[a]) {
      d.parked = &m.parked[a];
      for (const Body& p : m.parked[a]) d.parked_box.extend(p.box);
    }
  data_ = std::move(data);
}

CollisionModel::~CollisionModel() = default;

const CollisionSettings& CollisionModel::settings() const { return data_->settings; }

bool CollisionModel::allowed(ArmId arm, bool closed, const std::string& a,
                             const std::string& b) const {
  DUET_THROW_UNLESS(arm >= 0 && arm < kNumArms, "collision world: no arm " + std::to_string(arm));
  const ArmBodies& d = data_->arms[static_cast<std::size_t>(arm)][closed ? 1 : 0];
  const auto bodyIndex = [&](const std::string& name) {
    for (std::size_t i = 0; i < d.bodies.size(); ++i)
      if (d.bodies[i].name == name) return static_cast<int>(i);
    return -1;
  };
  const int i = bodyIndex(a);
  DUET_THROW_UNLESS(i >= 0, "collision world: arm " + robot_.arms[arm].name + " (" +
                                (closed ? "closed" : "open") + " hand) has no body '" + a + "'");
  if (b == "carried") return d.allowed.allowed(i, d.allowed.carriedEntry());
  if (const int j = bodyIndex(b); j >= 0) return d.allowed.allowed(i, j);
  for (std::size_t c = 0; c < data_->cells.size(); ++c)
    if (data_->cells[c].name() == b)
      return d.allowed.allowed(i, d.allowed.cellEntry(static_cast<int>(c)));
  throw Error("collision world: '" + b + "' is neither a body of arm " + robot_.arms[arm].name +
              ", a cell body nor \"carried\"");
}

}  // namespace duet::collision
