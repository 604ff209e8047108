// Collision checks per second: one dual_ur5 arm (with its hand) against 20 upright cylinders on
// the table, with the broad phase (AABB + bounding-capsule rejection, exact capsule tests) and
// without it (every pair through FCL's narrow phase, libccd). Run from a Release build:
//   build/bench/collision_bench   (or build-<you>/bench/collision_bench)

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "duet/collision/collision_world.hpp"
#include "duet/grasp/grasps.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/robot/kinematics.hpp"

namespace {

using namespace duet;

const robot::RobotModel& dualUr5() {
  static const robot::RobotModel robot = io::loadRobot("dual_ur5");
  return robot;
}

/// 20 cylinders (r 0.02-0.04, h 0.10-0.20) on the table in front of R1, not overlapping.
const scene::Scene& clutter() {
  static const scene::Scene scene = [] {
    scene::Scene s;
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> ux(0.35, 0.85), uy(-0.1, 0.45), ur(0.02, 0.04),
        uh(0.10, 0.20);
    while (s.objects.size() < 20) {
      const double x = ux(rng), y = uy(rng), r = ur(rng), h = uh(rng);
      bool free = true;
      for (const auto& o : s.objects)
        free = free && (o.pose.translation().head<2>() - Eigen::Vector2d(x, y)).norm() >
                           o.shape.dims.x() + r + 0.01;
      if (!free) continue;
      scene::Object o;
      o.id = "O";
      o.id += std::to_string(s.objects.size() + 1);
      o.shape = Shape::cylinder(r, h);
      o.pose = Pose::Identity();
      o.pose.translation() = Eigen::Vector3d(x, y, 0.5 * h);
      s.objects.push_back(o);
    }
    return s;
  }();
  return scene;
}

/// Configurations a planner tests: along straight joint motions from R1's home to grasp
/// configurations of the 20 objects (so the hand is among them), 64 samples each.
const std::vector<JointVector>& plannerConfigurations() {
  static const std::vector<JointVector> qs = [] {
    collision::CollisionWorld world(dualUr5(), clutter());
    std::vector<JointVector> out;
    const JointVector& home = dualUr5().arms[0].home;
    for (int o = 0; o < 20; ++o) {
      const auto cands = grasp::graspCandidates(world, 0, o);
      for (std::size_t k = 0; k < cands.size(); k += 7)
        for (int i = 0; i < 64; ++i) out.push_back(home + (cands[k].grasp - home) * (i / 63.0));
    }
    return out;
  }();
  return qs;
}

/// Uniformly random configurations in [-pi, pi]^6 (seeded).
const std::vector<JointVector>& randomConfigurations() {
  static const std::vector<JointVector> qs = [] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-M_PI, M_PI);
    std::vector<JointVector> out(4096, JointVector(6));
    for (auto& q : out)
      for (int j = 0; j < 6; ++j) q[j] = u(rng);
    return out;
  }();
  return qs;
}

void checkStates(benchmark::State& state, const std::vector<JointVector>& qs) {
  collision::CollisionSettings settings;
  settings.broad_phase = state.range(0) != 0;
  collision::CollisionWorld world(dualUr5(), clutter(), settings);
  std::size_t i = 0, hits = 0, fixed = 0;
  for (auto _ : state) {
    const collision::CheckResult r = world.checkState({0, qs[i]});
    hits += r.hits.count();
    fixed += r.fixed_collision;
    benchmark::DoNotOptimize(r);
    if (++i == qs.size()) i = 0;
  }
  state.counters["checks/s"] =
      benchmark::Counter(static_cast<double>(world.collisionChecks()), benchmark::Counter::kIsRate);
  state.counters["hits/check"] =
      static_cast<double>(hits) / static_cast<double>(state.iterations());
  state.counters["fixed/check"] =
      static_cast<double>(fixed) / static_cast<double>(state.iterations());
}

void BM_CheckStatePlannerLike(benchmark::State& state) {
  checkStates(state, plannerConfigurations());
}
void BM_CheckStateRandom(benchmark::State& state) { checkStates(state, randomConfigurations()); }

void BM_CheckStateCarrying(benchmark::State& state) {
  collision::CollisionSettings settings;
  settings.broad_phase = state.range(0) != 0;
  collision::CollisionWorld world(dualUr5(), clutter(), settings);
  const auto& qs = plannerConfigurations();
  const collision::Attachment att{0, Pose::Identity()};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.checkState({0, qs[i], &att}));
    if (++i == qs.size()) i = 0;
  }
  state.counters["checks/s"] =
      benchmark::Counter(static_cast<double>(world.collisionChecks()), benchmark::Counter::kIsRate);
}

void BM_ArmsCollide(benchmark::State& state) {
  collision::CollisionSettings settings;
  settings.broad_phase = state.range(0) != 0;
  collision::CollisionWorld world(dualUr5(), clutter(), settings);
  const auto& qs = randomConfigurations();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.armsCollide({qs[i], nullptr, qs[(i + 1) % qs.size()], nullptr}));
    if (++i == qs.size()) i = 0;
  }
}

void BM_ForwardKinematics(benchmark::State& state) {
  const robot::ArmModel& arm = dualUr5().arms[0];
  std::vector<Pose> poses(arm.links.size());
  const auto& qs = randomConfigurations();
  std::size_t i = 0;
  for (auto _ : state) {
    robot::forwardKinematics(arm, qs[i].data(), poses.data());
    benchmark::DoNotOptimize(poses.data());
    if (++i == qs.size()) i = 0;
  }
}

}  // namespace

BENCHMARK(BM_CheckStatePlannerLike)->ArgName("broad_phase")->Arg(1)->Arg(0);
BENCHMARK(BM_CheckStateRandom)->ArgName("broad_phase")->Arg(1)->Arg(0);
BENCHMARK(BM_CheckStateCarrying)->ArgName("broad_phase")->Arg(1)->Arg(0);
BENCHMARK(BM_ArmsCollide)->ArgName("broad_phase")->Arg(1)->Arg(0);
BENCHMARK(BM_ForwardKinematics);
