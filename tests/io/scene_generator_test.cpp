#include "duet/io/scene_generator.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "duet/core/error.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/io/scene_io.hpp"

namespace duet::io {
namespace {

GeneratorSettings settingsFor(int n, std::uint64_t seed) {
  GeneratorSettings s;
  s.num_objects = n;
  s.seed = seed;
  return s;
}

/// Footprint corners of an upright object (independent of the generator's bounding circles).
std::vector<Eigen::Vector2d> corners(const scene::Object& o) {
  const Eigen::Vector2d c = o.pose.translation().head<2>();
  const Eigen::Matrix2d r = o.pose.linear().topLeftCorner<2, 2>();
  const double hx = 0.5 * o.shape.dims.x(), hy = 0.5 * o.shape.dims.y();
  return {c + r * Eigen::Vector2d(hx, hy), c + r * Eigen::Vector2d(-hx, hy),
          c + r * Eigen::Vector2d(-hx, -hy), c + r * Eigen::Vector2d(hx, -hy)};
}

/// Distance from point p to the footprint of a box (0 inside).
double pointToBox(const Eigen::Vector2d& p, const scene::Object& box) {
  const Eigen::Matrix2d r = box.pose.linear().topLeftCorner<2, 2>();
  const Eigen::Vector2d local = r.transpose() * (p - box.pose.translation().head<2>());
  const Eigen::Vector2d half(0.5 * box.shape.dims.x(), 0.5 * box.shape.dims.y());
  return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
}

double segmentToSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  auto pointSeg = [](const Eigen::Vector2d& p, const Eigen::Vector2d& s0,
                     const Eigen::Vector2d& s1) {
    const Eigen::Vector2d e = s1 - s0;
    const double t = std::clamp((p - s0).dot(e) / e.squaredNorm(), 0.0, 1.0);
    return (p - (s0 + t * e)).norm();
  };
  return std::min({pointSeg(a, c, d), pointSeg(b, c, d), pointSeg(c, a, b), pointSeg(d, a, b)});
}

/// Exact clearance between two upright footprints (cylinder discs and box rectangles); <= 0
/// when they overlap. Brute force over edges, independent of the generator.
double clearance(const scene::Object& a, const scene::Object& b) {
  const bool box_a = a.shape.type == ShapeType::Box, box_b = b.shape.type == ShapeType::Box;
  const Eigen::Vector2d ca = a.pose.translation().head<2>(), cb = b.pose.translation().head<2>();
  if (!box_a && !box_b) return (ca - cb).norm() - a.shape.dims.x() - b.shape.dims.x();
  if (!box_a || !box_b) {
    const scene::Object& cyl = box_a ? b : a;
    const scene::Object& box = box_a ? a : b;
    return pointToBox(cyl.pose.translation().head<2>(), box) - cyl.shape.dims.x();
  }
  const auto pa = corners(a), pb = corners(b);
  for (const auto& p : pa)
    if (pointToBox(p, b) == 0.0) return 0.0;
  for (const auto& p : pb)
    if (pointToBox(p, a) == 0.0) return 0.0;
  double best = 1e9;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      best = std::min(best, segmentToSegment(pa[i], pa[(i + 1) % 4], pb[j], pb[(j + 1) % 4]));
  return best;
}

/// x and y extent of an upright object's footprint.
std::array<double, 4> extent(const scene::Object& o) {
  const Eigen::Vector2d c = o.pose.translation().head<2>();
  if (o.shape.type == ShapeType::Cylinder) {
    const double r = o.shape.dims.x();
    return {c.x() - r, c.x() + r, c.y() - r, c.y() + r};
  }
  std::array<double, 4> e{1e9, -1e9, 1e9, -1e9};
  for (const auto& p : corners(o)) {
    e[0] = std::min(e[0], p.x());
    e[1] = std::max(e[1], p.x());
    e[2] = std::min(e[2], p.y());
    e[3] = std::max(e[3], p.y());
  }
  return e;
}

void expectValidScene(const scene::Scene& s, const GeneratorSettings& g) {
  ASSERT_EQ(static_cast<int>(s.objects.size()), g.num_objects);
  EXPECT_EQ(s.targets, (std::vector<ObjectId>{0, 1}));
  EXPECT_TRUE(s.fixed.empty());
  EXPECT_TRUE(s.assign.empty());
  EXPECT_EQ(s.robot, "dual_ur5");
  EXPECT_EQ(s.seed, g.seed);
  for (int i = 0; i < g.num_objects; ++i) {
    const scene::Object& o = s.objects[i];
    EXPECT_EQ(o.id, "O" + std::to_string(i + 1));
    if (i < 2) {
      EXPECT_EQ(o.shape.type, ShapeType::Cylinder) << "targets are cylinders";
    }
    // Upright, standing on the table.
    EXPECT_NEAR(o.pose.linear()(2, 2), 1.0, 1e-15) << o.id;
    const double height = o.shape.type == ShapeType::Box ? o.shape.dims.z() : o.shape.dims.y();
    EXPECT_DOUBLE_EQ(o.pose.translation().z(), 0.5 * height) << o.id;
    EXPECT_GE(height, g.height_min - 1e-4);
    EXPECT_LE(height, g.height_max + 1e-4);
    if (o.shape.type == ShapeType::Cylinder) {
      EXPECT_GE(o.shape.dims.x(), g.radius_min - 1e-4);
      EXPECT_LE(o.shape.dims.x(), g.radius_max + 1e-4);
    } else {
      EXPECT_LE(0.5 * std::hypot(o.shape.dims.x(), o.shape.dims.y()), g.radius_max + 1e-4);
    }
    const auto e = extent(o);
    EXPECT_GE(e[0], g.x_min - 1e-12) << o.id;
    EXPECT_LE(e[1], g.x_max + 1e-12) << o.id;
    EXPECT_GE(e[2], -g.y_max - 1e-12) << o.id;
    EXPECT_LE(e[3], g.y_max + 1e-12) << o.id;
    for (int j = 0; j < i; ++j)
      EXPECT_GE(clearance(o, s.objects[j]), g.min_gap - 1e-12)
          << o.id << " and " << s.objects[j].id << " (seed " << g.seed << ")";
  }
}

/// generateScene's error message for `g`; empty when it succeeds.
std::string messageOf(const GeneratorSettings& g) {
  try {
    generateScene(g);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(GenerateScene, SameSeedSameBytesOtherSeedOtherScene) {
  for (int n : {2, 10, 60}) {
    const std::string a = writeScene(generateScene(settingsFor(n, 5)));
    const std::string b = writeScene(generateScene(settingsFor(n, 5)));
    EXPECT_EQ(a, b);
    EXPECT_NE(a, writeScene(generateScene(settingsFor(n, 6))));
  }
}

TEST(GenerateScene, PinnedOutputForSeedOne) {
  // The whole stream is mt19937_64 with a hand-written mapping, so this text is the same on
  // every platform. The first lines, pinned:
  const std::string text = writeScene(generateScene(settingsFor(4, 1)));
  EXPECT_EQ(text.substr(0, text.find("objects:")),
            "name: generated_n4_s1\nrobot: dual_ur5\nseed: 1\n");
  EXPECT_NE(text.find("targets: [O1, O2]\n"), std::string::npos);
  // Values are rounded to 0.1 mm: every number has at most 4 decimals (5 for a z = h / 2).
  const scene::Scene s = parseScene(text, "g.yaml");
  for (const auto& o : s.objects) {
    const Eigen::Vector3d p = o.pose.translation();
    EXPECT_NEAR(p.x() * 1e4, std::round(p.x() * 1e4), 1e-6);
    EXPECT_NEAR(p.y() * 1e4, std::round(p.y() * 1e4), 1e-6);
  }
}

TEST(GenerateScene, NonOverlappingInRegionForManySeeds) {
  for (int n : {2, 3, 6, 10, 15, 20, 30, 40, 50, 60}) {
    const int seeds = n <= 20 ? 100 : 30;
    for (int seed = 1; seed <= seeds; ++seed) {
      const GeneratorSettings g = settingsFor(n, static_cast<std::uint64_t>(seed));
      const scene::Scene s = generateScene(g);
      expectValidScene(s, g);
      if (HasFailure()) return;
    }
  }
}

TEST(GenerateScene, WrittenSceneRoundTrips) {
  for (int seed = 1; seed <= 20; ++seed) {
    const scene::Scene s = generateScene(settingsFor(25, static_cast<std::uint64_t>(seed)));
    const std::string text = writeScene(s);
    const scene::Scene again = parseScene(text, "generated.yaml");
    ASSERT_EQ(again.objects.size(), s.objects.size());
    for (std::size_t i = 0; i < s.objects.size(); ++i) {
      EXPECT_TRUE(again.objects[i].pose.isApprox(s.objects[i].pose, 1e-12));
      EXPECT_EQ(again.objects[i].shape.dims, s.objects[i].shape.dims);
    }
    EXPECT_EQ(writeScene(again), text);
  }
}

TEST(GenerateScene, PassesTheGeometricCheck) {
  // A cell whose table covers the region and that has nothing else: every generated scene
  // must pass checkSceneGeometry (FCL's answer, independent of the generator's circles).
  robot::RobotModel cell;
  cell.table = {0.3, 0.9, -0.5, 0.5, 0.05};
  robot::CollisionBody table{"table/0", Shape::box(0.6, 1.0, 0.05), -1, Pose::Identity()};
  table.origin.translation() = Eigen::Vector3d(0.6, 0.0, -0.025);
  cell.cell_bodies = {table};
  for (auto& arm : cell.arms) {
    arm.home = JointVector(0);
    arm.links.clear();
  }
  for (int seed = 1; seed <= 20; ++seed) {
    scene::Scene s = generateScene(settingsFor(40, static_cast<std::uint64_t>(seed)));
    s.source = "generated.yaml";
    EXPECT_NO_THROW(checkSceneGeometry(s, cell)) << seed;
  }
}

TEST(GenerateScene, PassesTheGeometricCheckOfDualUr5) {
  const robot::RobotModel robot = loadRobot("dual_ur5");
  for (int n : {2, 10, 30, 60})
    for (int seed = 1; seed <= 10; ++seed) {
      scene::Scene s = generateScene(settingsFor(n, static_cast<std::uint64_t>(seed)));
      s.source = "generated.yaml";
      EXPECT_NO_THROW(checkSceneGeometry(s, robot)) << n << " objects, seed " << seed;
    }
}

TEST(GenerateScene, BoxFractionAndClutterNearTargets) {
  int boxes = 0, others = 0, blocked = 0, scenes = 0;
  for (int seed = 1; seed <= 200; ++seed) {
    const scene::Scene s = generateScene(settingsFor(12, static_cast<std::uint64_t>(seed)));
    for (std::size_t i = 2; i < s.objects.size(); ++i, ++others)
      boxes += s.objects[i].shape.type == ShapeType::Box;
    // A target counts as blocked when an object stands within 0.12 m of it on the robot's side
    // (smaller x), where the arms come from.
    for (ObjectId t : s.targets) {
      const Eigen::Vector3d pt = s.objects[t].pose.translation();
      bool near = false;
      for (std::size_t i = 0; i < s.objects.size(); ++i) {
        if (static_cast<ObjectId>(i) == t) continue;
        const Eigen::Vector3d p = s.objects[i].pose.translation();
        near = near || (p.x() < pt.x() && (p - pt).head<2>().norm() < 0.12);
      }
      blocked += near;
      ++scenes;
    }
  }
  EXPECT_NEAR(static_cast<double>(boxes) / others, 0.2, 0.04);
  EXPECT_GT(static_cast<double>(blocked) / scenes, 0.7);  // measured 0.83
  // Without the bias, far fewer targets have a close neighbour on the robot's side.
  int blocked_uniform = 0;
  for (int seed = 1; seed <= 200; ++seed) {
    GeneratorSettings g = settingsFor(12, static_cast<std::uint64_t>(seed));
    g.near_target_fraction = 0.0;
    const scene::Scene s = generateScene(g);
    for (ObjectId t : s.targets) {
      const Eigen::Vector3d pt = s.objects[t].pose.translation();
      bool near = false;
      for (std::size_t i = 0; i < s.objects.size(); ++i) {
        const Eigen::Vector3d p = s.objects[i].pose.translation();
        near = near || (static_cast<ObjectId>(i) != t && p.x() < pt.x() &&
                        (p - pt).head<2>().norm() < 0.12);
      }
      blocked_uniform += near;
    }
  }
  EXPECT_LT(2 * blocked_uniform, blocked);  // measured 0.29 vs 0.83
}

TEST(GenerateScene, OvercrowdedRegionFailsClearlyAndQuickly) {
  GeneratorSettings g = settingsFor(128, 1);
  try {
    generateScene(g);
    FAIL() << "128 objects placed";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("generateScene: could not place O", 0), 0u) << m;
    EXPECT_NE(m.find("too crowded"), std::string::npos) << m;
  }
}

TEST(GenerateScene, InvalidSettingsAreRefused) {
  GeneratorSettings g;
  g.num_objects = 1;
  EXPECT_EQ(messageOf(g),
            "generateScene: num_objects: expected 2..512 (two targets included), got 1");
  g = {};
  g.num_objects = 513;
  EXPECT_NE(messageOf(g), "");
  g = {};
  g.radius_min = 0.05;
  EXPECT_EQ(messageOf(g),
            "generateScene: radius_min/radius_max: expected 0 < radius_min <= radius_max, got "
            "0.05/0.04");
  g = {};
  g.min_gap = std::nan("");
  EXPECT_EQ(messageOf(g), "generateScene: min_gap: expected a finite number, got nan");
  g = {};
  g.x_max = 0.36;
  EXPECT_NE(messageOf(g).find("x_min/x_max/y_max"), std::string::npos);
  g = {};
  g.box_fraction = 1.5;
  EXPECT_NE(messageOf(g).find("box_fraction"), std::string::npos);
}

/// FNV-1a 64 of a text: a platform-independent fingerprint to pin generated output with.
std::uint64_t fingerprint(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

GeneratorSettings sparseFor(int n, std::uint64_t seed) {
  GeneratorSettings s = settingsFor(n, seed);
  s.layout = Layout::Sparse;
  return s;
}

/// Footprint gap between two objects (exact, see clearance()).
double gapBetween(const scene::Scene& s, std::size_t a, std::size_t b) {
  return clearance(s.objects[a], s.objects[b]);
}

TEST(GenerateScene, DenseOutputUnchangedByTheSparseLayout) {
  // Fingerprints of the output from before Layout existed (same bytes as then).
  EXPECT_EQ(fingerprint(writeScene(generateScene(settingsFor(10, 3)))), 0x5864499f3d0fde50ULL);
  EXPECT_EQ(fingerprint(writeScene(generateScene(settingsFor(60, 2)))), 0x262f564ccd6896e3ULL);
  // The sparse-only settings do not touch a dense scene.
  GeneratorSettings g = settingsFor(60, 2);
  g.table_y_max = 0.5;
  g.max_blockers_per_target = 1;
  g.target_clearance = 0.3;
  EXPECT_EQ(writeScene(generateScene(g)), writeScene(generateScene(settingsFor(60, 2))));
}

TEST(GenerateSceneSparse, SameSeedSameBytesOtherSeedOtherScene) {
  for (int n : {2, 5, 20, 60}) {
    const std::string a = writeScene(generateScene(sparseFor(n, 5)));
    EXPECT_EQ(a, writeScene(generateScene(sparseFor(n, 5))));
    EXPECT_NE(a, writeScene(generateScene(sparseFor(n, 6))));
    EXPECT_NE(a, writeScene(generateScene(settingsFor(n, 5)))) << "sparse equals dense";
  }
  // Pinned (mt19937_64 with a hand-written mapping: the same on every platform).
  EXPECT_EQ(fingerprint(writeScene(generateScene(sparseFor(60, 2)))), 0x99478f139d86586fULL);
  EXPECT_EQ(fingerprint(writeScene(generateScene(sparseFor(20, 7)))), 0x389728666e12ce21ULL);
}

TEST(GenerateSceneSparse, OnTheTableApartAndBoundedBlockers) {
  int blocked = 0, targets = 0;
  for (int n : {2, 3, 5, 10, 20, 40, 60}) {
    for (int seed = 1; seed <= 20; ++seed) {
      const GeneratorSettings g = sparseFor(n, static_cast<std::uint64_t>(seed));
      const scene::Scene s = generateScene(g);
      // Count, sizes, shapes, min_gap (exact footprints), all inside the table region.
      GeneratorSettings table = g;
      table.x_min = g.table_x_min;
      table.x_max = g.table_x_max;
      table.y_max = g.table_y_max;
      expectValidScene(s, table);
      if (HasFailure()) return;
      // Targets: in the region, one on each side of y = 0, far enough apart.
      const Eigen::Vector2d t0 = s.objects[0].pose.translation().head<2>();
      const Eigen::Vector2d t1 = s.objects[1].pose.translation().head<2>();
      for (int t = 0; t < 2; ++t) {
        const auto e = extent(s.objects[t]);
        EXPECT_GE(e[0], g.x_min - 1e-12);
        EXPECT_LE(e[1], g.x_max + 1e-12);
        EXPECT_GE(e[2], -g.y_max - 1e-12);
        EXPECT_LE(e[3], g.y_max + 1e-12);
      }
      EXPECT_LE(t0.y() * t1.y(), 0.0) << "targets on one side, seed " << seed;
      EXPECT_GE((t0 - t1).norm(), g.target_separation - 1e-12);
      EXPECT_GE(gapBetween(s, 0, 1), g.target_clearance - 1e-12);
      // Near each target (closer than target_clearance) only its own few blockers, inside
      // the region, and not closer than blocker_gap.
      for (std::size_t t = 0; t < 2; ++t) {
        int near = 0;
        bool in_front = false;
        const Eigen::Vector2d pt = s.objects[t].pose.translation().head<2>();
        for (std::size_t i = 2; i < s.objects.size(); ++i) {
          const double gap = gapBetween(s, t, i);
          if (gap >= g.target_clearance - 1e-12) continue;
          ++near;
          EXPECT_GE(gap, g.blocker_gap - 1e-12) << s.objects[i].id << " seed " << seed;
          const auto e = extent(s.objects[i]);
          EXPECT_TRUE(e[0] >= g.x_min - 1e-12 && e[1] <= g.x_max + 1e-12 &&
                      e[2] >= -g.y_max - 1e-12 && e[3] <= g.y_max + 1e-12)
              << "blocker " << s.objects[i].id << " outside the region, seed " << seed;
          const Eigen::Vector2d p = s.objects[i].pose.translation().head<2>();
          in_front = in_front || (p - pt).dot(-pt) > 0;  // towards the robot (the origin)
        }
        EXPECT_LE(near, g.max_blockers_per_target) << "target " << t << " seed " << seed;
        blocked += in_front;
        ++targets;
      }
      if (HasFailure()) return;
    }
  }
  // Most targets of the larger scenes get a blocker between them and the robot.
  EXPECT_GT(static_cast<double>(blocked) / targets, 0.6);
}

TEST(GenerateSceneSparse, UsesTheTableBeyondTheRegion) {
  int outside = 0, total = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    const GeneratorSettings g = sparseFor(60, static_cast<std::uint64_t>(seed));
    const scene::Scene s = generateScene(g);
    ASSERT_EQ(s.objects.size(), 60u);
    for (const auto& o : s.objects) {
      const Eigen::Vector3d p = o.pose.translation();
      outside += p.x() < g.x_min || p.x() > g.x_max || std::abs(p.y()) > g.y_max;
      ++total;
    }
  }
  // The region is about a third of the table region.
  EXPECT_GT(static_cast<double>(outside) / total, 0.4);
}

TEST(GenerateSceneSparse, PassesTheGeometricCheckOfDualUr5) {
  // On dual_ur5's table, clear of its mount, bases and arms at home (FCL, independent).
  const robot::RobotModel robot = loadRobot("dual_ur5");
  for (int n : {2, 20, 60})
    for (int seed = 1; seed <= 10; ++seed) {
      scene::Scene s = generateScene(sparseFor(n, static_cast<std::uint64_t>(seed)));
      s.source = "generated.yaml";
      EXPECT_NO_THROW(checkSceneGeometry(s, robot)) << n << " objects, seed " << seed;
    }
}

TEST(GenerateSceneSparse, FiveHundredObjectsFitTheTable) {
  // Beyond what the table holds at radius_min, every object gets one smaller radius.
  const robot::RobotModel robot = loadRobot("dual_ur5");
  for (int seed = 1; seed <= 2; ++seed) {
    const GeneratorSettings g = sparseFor(500, static_cast<std::uint64_t>(seed));
    scene::Scene s = generateScene(g);
    ASSERT_EQ(s.objects.size(), 500u);
    const double r = extent(s.objects[0])[1] - s.objects[0].pose.translation().x();
    EXPECT_GE(r, 0.005 - 1e-9);
    EXPECT_LT(r, g.radius_min);
    for (std::size_t i = 0; i < s.objects.size(); ++i)
      for (std::size_t j = i + 1; j < s.objects.size(); ++j)
        ASSERT_GE(gapBetween(s, i, j), g.min_gap - 1e-9) << i << " " << j << " seed " << seed;
    s.source = "generated.yaml";
    EXPECT_NO_THROW(checkSceneGeometry(s, robot)) << "seed " << seed;
  }
}

TEST(GenerateSceneSparse, InvalidSettingsAreRefused) {
  GeneratorSettings g = sparseFor(10, 1);
  EXPECT_EQ(messageOf(g), "");
  g.target_clearance = 0.01;
  EXPECT_EQ(messageOf(g),
            "generateScene: target_clearance: expected at least min_gap (0.015), got 0.01");
  g = sparseFor(10, 1);
  g.table_y_max = 0.02;
  EXPECT_EQ(messageOf(g),
            "generateScene: table_x_min/table_x_max/table_y_max: expected a table region that "
            "holds an object of radius_max, got x [0.25, 1.05], |y| <= 0.02");
  g = sparseFor(10, 1);
  g.max_blockers_per_target = -1;
  EXPECT_EQ(messageOf(g), "generateScene: max_blockers_per_target: expected 0..512, got -1");
  g = sparseFor(10, 1);
  g.target_separation = 2.0;
  EXPECT_EQ(messageOf(g).rfind("generateScene: target_separation/target_clearance: expected two "
                               "targets that fit in x [0.5, 0.85], |y| <= 0.45",
                               0),
            0u)
      << messageOf(g);
  g = sparseFor(10, 1);
  g.x_max = 0.55;
  EXPECT_NE(messageOf(g).find("x_min/x_max: expected a region deep enough for a target behind "
                              "its blockers"),
            std::string::npos)
      << messageOf(g);
  g = sparseFor(10, 1);
  g.blocker_clearance = 0.0;
  EXPECT_EQ(messageOf(g),
            "generateScene: blocker_clearance: expected at least min_gap (0.015), got 0");
  g = sparseFor(10, 1);
  g.blocker_gap = std::nan("");
  EXPECT_EQ(messageOf(g), "generateScene: blocker_gap: expected a finite number, got nan");
  g = sparseFor(10, 1);
  g.blocker_spacing = 4.0;
  EXPECT_EQ(messageOf(g), "generateScene: blocker_spacing: expected 0..pi, got 4");
  g = sparseFor(10, 1);
  g.y_max = 0.05;
  EXPECT_EQ(messageOf(g).rfind("generateScene: y_max: expected at least 2 radius_max", 0), 0u)
      << messageOf(g);
  // An overcrowded table fails like the dense layout, naming the table region: 512 objects of
  // the smallest radius (5 mm) and their gaps need more than its area.
  g = sparseFor(512, 1);
  g.table_x_max = 0.5;
  g.table_y_max = 0.3;
  const std::string m = messageOf(g);
  EXPECT_EQ(m.rfind("generateScene: could not place O", 0), 0u) << m;
  EXPECT_NE(m.find("x [0.25, 0.5], |y| <= 0.3"), std::string::npos) << m;
}

TEST(GenerateScene, LayoutNames) {
  EXPECT_EQ(parseLayout("dense"), Layout::Dense);
  EXPECT_EQ(parseLayout("sparse"), Layout::Sparse);
  EXPECT_EQ(layoutName(Layout::Dense), "dense");
  EXPECT_EQ(layoutName(Layout::Sparse), "sparse");
  try {
    parseLayout("Sparse");
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "layout: expected dense or sparse, got 'Sparse'");
  }
}

}  // namespace
}  // namespace duet::io
