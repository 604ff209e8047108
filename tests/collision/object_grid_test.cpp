// The broad phase over removable objects (src/collision/object_grid.hpp): a grid query holds
// every object a brute-force test over the boxes finds, and the checks answer with the grid
// exactly as without it, on random scenes of many objects.

#include "../../src/collision/object_grid.hpp"

#include <gtest/gtest.h>

#include <random>

#include "collision/fixtures.hpp"
#include "duet/collision/collision_world.hpp"
#include "duet/io/robot_io.hpp"

namespace duet::collision {
namespace {

using detail::Aabb;
using detail::ObjectGrid;

Aabb randomBox(std::mt19937_64& rng, double size) {
  std::uniform_real_distribution<double> ux(-0.2, 1.2), uy(-0.9, 0.9), uz(-0.1, 0.6), us(0, 1);
  Aabb b;
  b.lo = Eigen::Vector3d(ux(rng), uy(rng), uz(rng));
  b.hi = b.lo + size * Eigen::Vector3d(us(rng), us(rng), us(rng));
  return b;
}

bool within(const Aabb& a, const Aabb& b, double grow) {
  for (int i = 0; i < 3; ++i)
    if (a.lo[i] - grow > b.hi[i] || b.lo[i] - grow > a.hi[i]) return false;
  return true;
}

TEST(ObjectGrid, HoldsEveryObjectWithinTheDistance) {
  std::mt19937_64 rng(3);
  for (int n : {24, 100, 512}) {
    std::vector<Aabb> boxes;
    for (int i = 0; i < n; ++i) boxes.push_back(randomBox(rng, 0.08));
    const ObjectGrid grid(boxes);
    ASSERT_TRUE(grid.used());
    std::size_t found = 0, collected = 0;
    for (int k = 0; k < 2000; ++k) {
      const Aabb query = randomBox(rng, k % 2 ? 0.05 : 0.6);
      const double grow = k % 3 ? 0.0 : 0.02 * (k % 7);
      ObjectSet near;
      grid.collect(query, grow, near);
      for (int i = 0; i < n; ++i)
        if (within(boxes[i], query, grow)) {
          ASSERT_TRUE(near.test(i)) << n << " objects, query " << k << ", object " << i;
          ++found;
        }
      collected += near.count();
    }
    EXPECT_GT(found, 0u);
    EXPECT_LT(collected, 2000u * n / 4) << "the grid hardly prunes";  // a broad phase
  }
  EXPECT_FALSE(ObjectGrid(std::vector<Aabb>(ObjectGrid::kMinObjects - 1)).used());
}

TEST(ObjectGrid, ChecksAnswerAsWithoutIt) {
  const robot::RobotModel robot = io::loadRobot("dual_ur5");
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> ux(0.2, 1.05), uy(-0.75, 0.75), ur(0.01, 0.03), u(-1, 1);
  scene::Scene scene;
  for (int i = 0; i < 300; ++i) {
    const double x = ux(rng), y = uy(rng), r = ur(rng);
    scene.objects.push_back(testing::cylinder("O" + std::to_string(i), x, y, 0.06, r, 0.12));
  }
  CollisionSettings brute;
  brute.object_grid = false;
  CollisionWorld grid(robot, scene), plain(robot, scene, brute);
  const Attachment att{4, testing::translation(0.0, 0.0, 0.01)};
  int hits = 0, differ = 0;
  for (int i = 0; i < 400; ++i) {
    const ArmId arm = i % 3 == 0 ? 1 : 0;
    const Attachment* held = i % 4 == 0 ? &att : nullptr;
    JointVector a = robot.arms[static_cast<std::size_t>(arm)].home, b = a;
    for (int j = 0; j < 6; ++j) {
      a[j] += 1.2 * u(rng);
      b[j] = a[j] + 0.8 * u(rng);
    }
    const auto same = [&](const CheckResult& x, const CheckResult& y, const char* what) {
      EXPECT_EQ(x.fixed_collision, y.fixed_collision) << what << " query " << i;
      EXPECT_EQ(x.hits, y.hits) << what << " query " << i;
      differ += x.hits != y.hits;
      hits += static_cast<int>(x.hits.count());
    };
    same(grid.checkState({arm, a, held}), plain.checkState({arm, a, held}), "checkState");
    same(grid.checkMotion({arm, a, b, held, false}, 0.05),
         plain.checkMotion({arm, a, b, held, false}, 0.05), "checkMotion");
    same(grid.checkCarriedMotion({arm, a, b, &att, false}, 0.05),
         plain.checkCarriedMotion({arm, a, b, &att, false}, 0.05), "checkCarriedMotion");
    same(grid.certifyMotion({arm, a, b, held, false}),
         plain.certifyMotion({arm, a, b, held, false}), "certifyMotion");
    if (differ) return;
  }
  EXPECT_GT(hits, 200);  // the queries meet many objects
  EXPECT_EQ(grid.collisionChecks(), plain.collisionChecks());
}

}  // namespace
}  // namespace duet::collision
