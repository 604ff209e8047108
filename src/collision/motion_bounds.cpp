#include "motion_bounds.hpp"

#include <algorithm>
#include <cmath>

namespace duet::collision::detail {

void startSweeps(ArmState& d, const JointVector& a, const JointVector& b, bool carrying,
                 double carried_extra) {
  const ArmBodies& k = *d.model;
  const auto dof = static_cast<std::size_t>(a.size());
  d.travel.resize(dof);
  for (std::size_t j = 0; j < dof; ++j)
    d.travel[j] = std::abs(b[static_cast<Eigen::Index>(j)] - a[static_cast<Eigen::Index>(j)]);
  d.carrying = carrying;
  d.carried_lever.resize(dof);
  for (std::size_t j = 0; j < dof; ++j)
    d.carried_lever[j] = carrying ? k.tcp_lever[j] + carried_extra : 0.0;
  const auto growth = [&](const std::vector<double>& lever, double* g) {
    double acc = 0.0;
    for (std::size_t j = dof; j-- > 0;) {
      g[j] = acc;
      acc += lever[j] * d.travel[j];
    }
  };
  d.growth.resize(k.groups.size() * dof);
  for (std::size_t g = 0; g < k.groups.size(); ++g)
    growth(k.groups[g].lever, d.growth.data() + g * dof);
  d.carried_growth.resize(dof);
  growth(d.carried_lever, d.carried_growth.data());
}

void stepSweeps(ArmState& d, const robot::ArmModel& model, double span) {
  const ArmBodies& k = *d.model;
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
  d.suffix.resize(k.groups.size() * stride);
  d.carried_suffix.resize(stride);
  d.group_sweep.resize(k.groups.size());
  for (std::size_t g = 0; g < k.groups.size(); ++g) {
    const auto& group = k.groups[g];
    const Eigen::Vector3d c =
        (group.joint < 0 ? k.base_pose : d.joint_frames[static_cast<std::size_t>(group.joint)]) *
        group.center;
    d.group_sweep[g] = levers(c, c, group.radius, group.joint, group.lever.data(),
                              d.growth.data() + g * dof, d.suffix.data() + g * stride);
  }
  d.carried_sweep =
      d.carrying && d.carried
          ? levers(d.carried->a, d.carried->b, d.carried->bound().radius, k.tip_joint,
                   d.carried_lever.data(), d.carried_growth.data(), d.carried_suffix.data())
          : 0.0;
  if (!(d.carrying && d.carried)) std::fill(d.carried_suffix.begin(), d.carried_suffix.end(), 0.0);
  // Two bodies of the arm move relative to each other only through the joints after the
  // last joint they share, so their relative displacement sums only those joints' levers.
  for (std::size_t n = 0; n < k.self_pairs.size(); ++n) {
    const auto [p, q] = k.self_pairs[n];
    const auto after = static_cast<std::size_t>(std::min(k.body_joint[p], k.body_joint[q]) + 1);
    d.self_sweep[n] = d.suffix[static_cast<std::size_t>(k.group_of[p]) * stride + after] +
                      d.suffix[static_cast<std::size_t>(k.group_of[q]) * stride + after];
  }
  for (std::size_t i = 0; i < d.bodies.size(); ++i)
    d.carried_rel[i] = d.carried_suffix[static_cast<std::size_t>(k.body_joint[i] + 1)];
  d.max_sweep = d.carrying ? d.carried_sweep : 0.0;
  for (double w : d.group_sweep) d.max_sweep = std::max(d.max_sweep, w);
}

double directionalStep(ArmState& d, const Body& x, const Body& y, const Approach& m, double span) {
  // Candidate directions first: the extreme points are needed only for those that separate.
  std::array<Eigen::Vector3d, 2> dirs;
  int n_dirs = 0;
  Eigen::Vector3d cx, cy;
  const double dist2 = segmentClosestPoints(x.a, x.b, y.a, y.b, cx, cy);
  if (dist2 > 1e-24) dirs[n_dirs++] = (cx - cy) / std::sqrt(dist2);
  if (y.shape().type == ShapeType::Box || y.shape().type == ShapeType::Cylinder) {
    Eigen::Vector3d n;
    if (faceSeparation(y.shape(), y.world(), x.a, x.b, x.bound().radius, &n) > -1e299)
      dirs[n_dirs++] = n;
  }
  if (n_dirs == 0) return 0.0;
  // x's extreme points: its capsule's segment ends (with the radius), or a box's corners when
  // its capsule does not clear y along any candidate.
  std::array<Eigen::Vector3d, 8> pts;
  std::array<double, 2> sy;
  int n_pts = 2;
  double radius = x.bound().radius;
  pts[0] = x.a;
  pts[1] = x.b;
  bool capsule_clears = false;
  for (int c = 0; c < n_dirs; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    sy[cc] = support(y.shape(), y.world(), dirs[cc]);
    const auto& n = dirs[cc];
    capsule_clears |= std::min(n.dot(x.a), n.dot(x.b)) - radius > sy[cc];
  }
  if (!capsule_clears) {
    if (x.shape().type != ShapeType::Box) return 0.0;
    const Pose& w = x.world();
    const Eigen::Vector3d h = 0.5 * x.shape().dims;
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

}  // namespace duet::collision::detail
