#include "duet/collision/self_collision_sampling.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <cmath>
#include <random>
#include <set>

#include "body.hpp"
#include "duet/core/error.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::collision {

namespace {

void checkSettings(const SelfCollisionSamplingSettings& s) {
  DUET_THROW_UNLESS(s.samples >= 1, "self-collision sampling: samples must be at least 1");
  DUET_THROW_UNLESS(s.always_fraction > 0.0 && s.always_fraction <= 1.0,
                    "self-collision sampling: always_fraction must be in (0, 1]");
}

/// A uniform double in [0, 1) from the generator's next 53 bits (the same on every platform).
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

SelfCollisionSampling sampleSelfCollisions(const robot::ArmModel& arm,
                                           const SelfCollisionSamplingSettings& settings) {
  checkSettings(settings);
  SelfCollisionSampling out;
  out.samples = settings.samples;
  out.hits.assign(arm.self_pairs.size(), 0);

  std::set<int> used;
  for (const auto& [a, b] : arm.self_pairs) used.insert({a, b});
  std::vector<detail::BodyGeometry> geometry(arm.bodies.size());
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects(arm.bodies.size());
  for (int b : used) {
    const auto& body = arm.bodies[static_cast<std::size_t>(b)];
    geometry[static_cast<std::size_t>(b)] =
        detail::makeBodyGeometry(body.name, body.shape, 0.0, -1, Pose::Identity());
    objects[static_cast<std::size_t>(b)] =
        std::make_unique<fcl::CollisionObjectd>(geometry[static_cast<std::size_t>(b)].geometry);
  }

  std::mt19937_64 rng(settings.seed);
  std::vector<double> q(static_cast<std::size_t>(arm.dof()));
  std::vector<Pose> links(arm.links.size());
  const fcl::CollisionRequestd request;
  for (int s = 0; s < settings.samples; ++s) {
    for (int j = 0; j < arm.dof(); ++j) {
      const auto& limits = arm.joints[static_cast<std::size_t>(j)].limits;
      q[static_cast<std::size_t>(j)] = limits.lower + (limits.upper - limits.lower) * unit(rng);
    }
    robot::forwardKinematics(arm, q.data(), links.data());
    for (int b : used) {
      const auto& body = arm.bodies[static_cast<std::size_t>(b)];
      auto& object = *objects[static_cast<std::size_t>(b)];
      const Pose world = links[static_cast<std::size_t>(body.link)] * body.origin;
      object.setTransform(world.linear(), world.translation());
      object.computeAABB();
    }
    for (std::size_t p = 0; p < arm.self_pairs.size(); ++p) {
      const auto& x = *objects[static_cast<std::size_t>(arm.self_pairs[p].first)];
      const auto& y = *objects[static_cast<std::size_t>(arm.self_pairs[p].second)];
      if (!x.getAABB().overlap(y.getAABB())) continue;
      fcl::CollisionResultd result;
      if (fcl::collide(&x, &y, request, result) > 0) ++out.hits[p];
    }
  }
  classifySampledPairs(arm, settings, out);
  return out;
}

void classifySampledPairs(const robot::ArmModel& arm, const SelfCollisionSamplingSettings& settings,
                          SelfCollisionSampling& result) {
  checkSettings(settings);
  DUET_THROW_UNLESS(result.hits.size() == arm.self_pairs.size(),
                    "self-collision sampling: one hit count per self pair expected");
  result.always.clear();
  result.never.clear();
  const double always = std::ceil(settings.always_fraction * result.samples - 1e-9);
  for (std::size_t p = 0; p < arm.self_pairs.size(); ++p) {
    if (result.hits[p] >= always) result.always.push_back(arm.self_pairs[p]);
    if (result.hits[p] == 0) result.never.push_back(arm.self_pairs[p]);
  }
}

std::vector<std::pair<int, int>> pairsToCheck(const robot::ArmModel& arm,
                                              const SelfCollisionSamplingSettings& settings,
                                              const SelfCollisionSampling& result) {
  std::set<std::pair<int, int>> skip(result.always.begin(), result.always.end());
  if (settings.skip_never) skip.insert(result.never.begin(), result.never.end());
  std::vector<std::pair<int, int>> out;
  for (const auto& pair : arm.self_pairs)
    if (!skip.count(pair)) out.push_back(pair);
  return out;
}

}  // namespace duet::collision
