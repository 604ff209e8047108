// One collision pair, mesh link against primitive link: the official UR5's forearm (the convex
// hull of its collision mesh, 220 vertices) and dual_ur5's forearm capsule, each against an
// upright cylinder (r 0.03, h 0.15) placed at random around it, its axis within 30 mm of the
// link's bounding capsule's surface plus its radius (near contact, where the narrow phase runs).
// touch: the discrete test (box, capsule, separating axis, then FCL); clearance: the certifier's
// lower bound on the distance. Run from a Release build: build/bench/shape_pair_bench

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "../src/collision/clearance.hpp"
#include "../src/collision/kernels/dispatch.hpp"
#include "duet/io/mesh_io.hpp"
#include "duet/io/paths.hpp"

namespace {

using namespace duet;
using namespace duet::collision::detail;

struct Pair {
  BodyGeometry link, cylinder;
  std::vector<Pose> poses;  // the cylinder's, around the link
};

const Pair& pair(bool mesh) {
  static const auto make = [](bool m) {
    Pair p;
    const Shape link = m ? Shape::convex(io::loadConvexHull(io::resolveDataPath(
                               "robots/ur_description/meshes/ur5/collision/forearm.stl")))
                         : Shape::capsule(0.04, 0.39225);
    p.link = makeBodyGeometry("forearm", link, 0.0, -1, Pose::Identity());
    p.cylinder = makeBodyGeometry("O1", Shape::cylinder(0.03, 0.15), 0.0, -1, Pose::Identity());
    const BoundingCapsule& b = p.link.bound;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0), gap(-0.03, 0.03);
    while (p.poses.size() < 1024) {
      const Eigen::Vector3d dir = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, 0.0).normalized();
      Pose pose = Pose::Identity();
      pose.translation() = b.a + u(rng) * (b.b - b.a) + (b.radius + 0.03 + gap(rng)) * dir;
      p.poses.push_back(pose);
    }
    return p;
  };
  static const Pair capsule = make(false), hull = make(true);
  return mesh ? hull : capsule;
}

template <bool Clearance>
void run(benchmark::State& state) {
  const Pair& p = pair(state.range(0) == 1);
  fcl::CollisionRequestd request;
  fcl::DistanceRequestd distance_request;
  request.gjk_solver_type = distance_request.gjk_solver_type = fcl::GST_LIBCCD;
  distance_request.enable_nearest_points = true;
  fcl::CollisionResultd result;
  fcl::DistanceResultd distance;
  fcl_pair::Queries q{request, result, distance_request, distance};
  const Body link(p.link);
  Body cylinder(p.cylinder);
  std::size_t i = 0, contacts = 0;
  for (auto _ : state) {
    cylinder.place(p.poses[i++ & 1023]);
    if constexpr (Clearance)
      benchmark::DoNotOptimize(clearance(link, cylinder, 0.05, 0.001, q));
    else
      contacts += touch(link, cylinder, true, q);
  }
  state.counters["contacts"] = static_cast<double>(contacts);
  state.SetLabel(state.range(0) == 1 ? "UR5 forearm hull (220 vertices)" : "forearm capsule");
}

void BM_PairTouch(benchmark::State& state) { run<false>(state); }
void BM_PairClearance(benchmark::State& state) { run<true>(state); }

}  // namespace

BENCHMARK(BM_PairTouch)->ArgName("mesh")->Arg(0)->Arg(1);
BENCHMARK(BM_PairClearance)->ArgName("mesh")->Arg(0)->Arg(1);
