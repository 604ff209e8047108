#include "duet/io/scene_generator.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <random>
#include <sstream>
#include <vector>

#include "duet/core/error.hpp"

namespace duet::io {
namespace {

/// Uniform draws from raw 64-bit mt19937_64 output, mapped by hand so that the stream is the
/// same with every standard library (std::uniform_real_distribution is not).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  /// In [0, 1), 53 random bits.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  bool chance(double p) { return unit() < p; }

 private:
  std::mt19937_64 engine_;
};

double round4(double x) { return std::round(x * 1e4) / 1e4; }

/// An object's footprint on the table: a circle that contains it.
struct Footprint {
  double x = 0, y = 0, radius = 0;
};

/// A rectangle that footprints lie in: x in [x_min, x_max], y in [y_min, y_max].
struct Region {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};

/// x in [x_min, x_max], |y| <= y_max.
Region symmetric(double x_min, double x_max, double y_max) { return {x_min, x_max, -y_max, y_max}; }

constexpr int kNoTarget = -1;
constexpr int kEitherTarget = -2;

/// Where one object may go.
struct Spot {
  Region region;
  /// Placed near this target (index) for the first quarter of the tries; kEitherTarget: near a
  /// random one, drawn per try; kNoTarget: anywhere in the region.
  int near = kNoTarget;
  double near_gap = 0;  ///< footprint gap to that target: near_gap + near_target_distance
  /// Sparse: the blocker's slot (0, 1, 2, ...: straight towards the robot, then alternately
  /// left and right by blocker_spacing); -1: Dense's angles.
  int slot = -1;
  int own_target = kNoTarget;  ///< exempt from target_gap (the target it blocks)
  double target_gap = 0;       ///< footprint gap to the other placed targets, at least
  double blocker_gap = 0;      ///< footprint gap to placed blockers (Sparse), at least
};

/// The shape drawn for one object, before it is placed.
struct Draw {
  bool box = false;
  double radius = 0;      // cylinder radius, or half-diagonal of the box footprint
  double sx = 0, sy = 0;  // box footprint sides
  double height = 0;
  double yaw = 0;
};

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

[[noreturn]] void bad(const std::string& key, const std::string& expected, const std::string& got) {
  throw Error("generateScene: " + key + ": expected " + expected + ", got " + got);
}

std::string regionText(const Region& r) {
  return "x [" + num(r.x_min) + ", " + num(r.x_max) + "], " +
         (r.y_min == -r.y_max ? "|y| <= " + num(r.y_max)
                              : "y [" + num(r.y_min) + ", " + num(r.y_max) + "]");
}

/// Sparse: how much further from the robot (+x) than x_min a target's footprint starts, so that
/// the blockers in front of it stay in the region.
double fenceDepth(const GeneratorSettings& s, double radius) {
  return s.max_blockers_per_target > 0 ? s.blocker_gap + 2 * radius : 0.0;
}

void requireFinite(std::initializer_list<std::pair<const char*, double>> values) {
  for (auto [key, v] : values)
    if (!std::isfinite(v)) bad(key, "a finite number", num(v));
}

void checkSparseSettings(const GeneratorSettings& s) {
  requireFinite({{"table_x_min", s.table_x_min},
                 {"table_x_max", s.table_x_max},
                 {"table_y_max", s.table_y_max},
                 {"blocker_gap", s.blocker_gap},
                 {"blocker_spacing", s.blocker_spacing},
                 {"target_separation", s.target_separation},
                 {"target_clearance", s.target_clearance},
                 {"blocker_clearance", s.blocker_clearance}});
  const Region table = symmetric(s.table_x_min, s.table_x_max, s.table_y_max);
  if (!(s.table_x_max - s.table_x_min >= 2 * s.radius_max && s.table_y_max >= s.radius_max))
    bad("table_x_min/table_x_max/table_y_max", "a table region that holds an object of radius_max",
        regionText(table));
  if (s.max_blockers_per_target < 0 || s.max_blockers_per_target > static_cast<int>(kMaxObjects))
    bad("max_blockers_per_target", "0.." + std::to_string(kMaxObjects),
        std::to_string(s.max_blockers_per_target));
  if (!(s.target_clearance >= s.min_gap))
    bad("target_clearance", "at least min_gap (" + num(s.min_gap) + ")", num(s.target_clearance));
  if (!(s.blocker_clearance >= s.min_gap))
    bad("blocker_clearance", "at least min_gap (" + num(s.min_gap) + ")", num(s.blocker_clearance));
  if (!(s.blocker_gap >= s.min_gap))
    bad("blocker_gap", "at least min_gap (" + num(s.min_gap) + ")", num(s.blocker_gap));
  if (!(s.y_max >= 2 * s.radius_max))
    bad("y_max",
        "at least 2 radius_max (" + num(2 * s.radius_max) + ": a target on each side of y = 0)",
        num(s.y_max));
  if (!(s.blocker_spacing >= 0 && s.blocker_spacing <= M_PI))
    bad("blocker_spacing", "0..pi", num(s.blocker_spacing));
  if (!(s.target_separation >= 0))
    bad("target_separation", "a non-negative number", num(s.target_separation));
  // The farthest apart two smallest targets can stand (behind their fences): the diagonal of
  // their centres' region.
  const double depth = fenceDepth(s, s.radius_max);
  if (!(s.x_max - s.x_min - depth >= 2 * s.radius_max))
    bad("x_min/x_max",
        "a region deep enough for a target behind its blockers (at least " +
            num(depth + 2 * s.radius_max) + ")",
        num(s.x_max - s.x_min));
  const double r = s.radius_min;
  const double span = std::hypot(s.x_max - s.x_min - depth - 2 * r, 2 * (s.y_max - r));
  const double need = std::max(s.target_separation, 2 * r + s.target_clearance);
  if (span < need)
    bad("target_separation/target_clearance",
        "two targets that fit in " + regionText(symmetric(s.x_min + depth, s.x_max, s.y_max)) +
            " (centres at most " + num(span) + " apart)",
        "centres at least " + num(need) + " apart");
}

void checkSettings(const GeneratorSettings& s) {
  requireFinite({{"box_fraction", s.box_fraction},
                 {"x_min", s.x_min},
                 {"x_max", s.x_max},
                 {"y_max", s.y_max},
                 {"radius_min", s.radius_min},
                 {"radius_max", s.radius_max},
                 {"height_min", s.height_min},
                 {"height_max", s.height_max},
                 {"min_gap", s.min_gap},
                 {"near_target_fraction", s.near_target_fraction},
                 {"near_target_distance", s.near_target_distance}});
  if (s.num_objects < 2 || s.num_objects > static_cast<int>(kMaxObjects))
    bad("num_objects", "2.." + std::to_string(kMaxObjects) + " (two targets included)",
        std::to_string(s.num_objects));
  if (!(s.radius_min > 0 && s.radius_min <= s.radius_max))
    bad("radius_min/radius_max", "0 < radius_min <= radius_max",
        num(s.radius_min) + "/" + num(s.radius_max));
  if (!(s.height_min > 0 && s.height_min <= s.height_max))
    bad("height_min/height_max", "0 < height_min <= height_max",
        num(s.height_min) + "/" + num(s.height_max));
  if (!(s.x_max - s.x_min >= 2 * s.radius_max && s.y_max >= s.radius_max))
    bad("x_min/x_max/y_max", "a region that holds an object of radius_max",
        regionText(symmetric(s.x_min, s.x_max, s.y_max)));
  if (!(s.box_fraction >= 0 && s.box_fraction <= 1))
    bad("box_fraction", "0..1", num(s.box_fraction));
  if (!(s.near_target_fraction >= 0 && s.near_target_fraction <= 1))
    bad("near_target_fraction", "0..1", num(s.near_target_fraction));
  if (!(s.min_gap >= 0)) bad("min_gap", "a non-negative number", num(s.min_gap));
  if (!(s.near_target_distance >= 0))
    bad("near_target_distance", "a non-negative number", num(s.near_target_distance));
  if (s.attempts_per_object < 1 || s.attempts_per_object > 1000000)
    bad("attempts_per_object", "1..1000000", std::to_string(s.attempts_per_object));
  if (s.layout != Layout::Dense && s.layout != Layout::Sparse)
    bad("layout", "Dense or Sparse", std::to_string(static_cast<int>(s.layout)));
  if (s.layout == Layout::Sparse) checkSparseSettings(s);
}

class Generator {
 public:
  explicit Generator(const GeneratorSettings& s)
      : s_(s),
        rng_(s.seed),
        region_(symmetric(s.x_min, s.x_max, s.y_max)),
        table_(symmetric(s.table_x_min, s.table_x_max, s.table_y_max)) {}

  scene::Scene run() {
    radius_min_ = smallestRadius();
    radius_cap_ = radiusCap();
    scene::Scene scene;
    scene.name = s_.name.empty() ? "generated_n" + std::to_string(s_.num_objects) + "_s" +
                                       std::to_string(s_.seed)
                                 : s_.name;
    scene.robot = s_.robot;
    scene.seed = s_.seed;
    for (int k = 0; k < s_.num_objects; ++k) {
      const bool target = k < 2;
      Draw d = draw(!target && rng_.chance(s_.box_fraction));
      const bool near = !target && rng_.chance(s_.near_target_fraction);
      const Spot spot =
          s_.layout == Layout::Dense
              ? Spot{region_,   near ? kEitherTarget : kNoTarget, s_.min_gap, -1, kNoTarget,
                     s_.min_gap}
              : sparseSpot(k, near, d);
      const Footprint f = place(d, spot, k);
      blocker_.push_back(spot.own_target != kNoTarget);
      scene.objects.push_back(object(k, d, f));
      placed_.push_back(f);
    }
    scene.targets = {0, 1};
    return scene;
  }

 private:
  /// Sparse: a target in the region (the second one target_separation from the first), a
  /// blocker near a target that has room for one more, or a scattered object on the table.
  Spot sparseSpot(int k, bool near, const Draw& d) {
    if (k < 2) {
      // One target on each side of y = 0, each arm's side of the table.
      if (k == 0) first_target_left_ = rng_.chance(0.5);
      // Room in front (-x) for the blockers' fence: a gap and a blocker's diameter.
      Region half = region_;
      if (s_.max_blockers_per_target > 0) half.x_min += fenceDepth(s_, radius_cap_);
      (first_target_left_ == (k == 0) ? half.y_min : half.y_max) = 0.0;
      if (k == 0) return Spot{half, kNoTarget, 0, -1, kNoTarget, s_.min_gap};
      return Spot{
          half,
          kNoTarget,
          0,
          -1,
          kNoTarget,
          std::max(s_.target_clearance, s_.target_separation - placed_[0].radius - d.radius)};
    }
    int own = kNoTarget;
    if (near) {
      const int t = rng_.chance(0.5) ? 0 : 1;
      if (blockers_[t] < s_.max_blockers_per_target)
        own = t;
      else if (blockers_[1 - t] < s_.max_blockers_per_target)
        own = 1 - t;
    }
    if (own == kNoTarget)
      return Spot{table_, kNoTarget, 0, -1, kNoTarget, s_.target_clearance, s_.blocker_clearance};
    return Spot{region_, own, s_.blocker_gap, blockers_[own]++, own, s_.target_clearance};
  }

  Draw draw(bool box) {
    Draw d;
    d.box = box;
    d.height = round4(rng_.uniform(s_.height_min, s_.height_max));
    if (!box) {
      d.radius = round4(rng_.uniform(radius_min_, radius_cap_));
      return d;
    }
    const double rho = rng_.uniform(radius_min_, radius_cap_);
    const double angle = rng_.uniform(M_PI / 6, M_PI / 3);  // side ratio 1 .. sqrt(3)
    d.sx = round4(2 * rho * std::cos(angle));
    d.sy = round4(2 * rho * std::sin(angle));
    d.radius = 0.5 * std::hypot(d.sx, d.sy);
    d.yaw = round4(rng_.uniform(-0.5 * M_PI, 0.5 * M_PI));  // a box is symmetric under a half turn
    return d;
  }

  /// Mean footprint radius at which the footprints (grown by half the gap) cover kDensity of
  /// the region (Sparse: the table region; grown likewise) on average: random placement gets
  /// slow, then stuck, well before the densest packing (random sequential adsorption of discs
  /// jams near 0.55).
  double meanRadius() const {
    constexpr double kDensity = 0.33;
    const Region& r = s_.layout == Layout::Dense ? region_ : table_;
    const double area = (r.x_max - r.x_min + s_.min_gap) * (r.y_max - r.y_min + s_.min_gap);
    return std::sqrt(kDensity * area / (s_.num_objects * M_PI)) - 0.5 * s_.min_gap;
  }

  /// Smallest radius drawn: radius_min, except in a Sparse table too small for num_objects
  /// objects of radius_min (more than 122 on dual_ur5's table), where every object gets the
  /// mean radius, at least kSmallestSparseRadius.
  double smallestRadius() const {
    constexpr double kSmallestSparseRadius = 0.005;
    if (s_.layout != Layout::Sparse) return s_.radius_min;
    return std::clamp(meanRadius(), std::min(kSmallestSparseRadius, s_.radius_min), s_.radius_min);
  }

  /// Largest radius drawn, so that the mean radius is meanRadius(): dense scenes get smaller
  /// objects. Never below the smallest radius.
  double radiusCap() const {
    return std::clamp(2 * meanRadius() - radius_min_, radius_min_, s_.radius_max);
  }

  /// The smallest version of `d`: the smallest radius, same proportions.
  Draw smallest(const Draw& d) const {
    Draw out = d;
    if (!d.box) {
      out.radius = round4(radius_min_);
      return out;
    }
    const double scale = radius_min_ / d.radius;
    out.sx = std::floor(d.sx * scale * 1e4) / 1e4;
    out.sy = std::floor(d.sy * scale * 1e4) / 1e4;
    out.radius = 0.5 * std::hypot(out.sx, out.sy);
    return out;
  }

  bool free(const Footprint& f, const Spot& spot) const {
    const Region& r = spot.region;
    if (f.x - f.radius < r.x_min || f.x + f.radius > r.x_max || f.y - f.radius < r.y_min ||
        f.y + f.radius > r.y_max)
      return false;
    for (std::size_t i = 0; i < placed_.size(); ++i) {
      const Footprint& p = placed_[i];
      const bool other_target = i < 2 && static_cast<int>(i) != spot.own_target;
      const double gap = other_target  ? spot.target_gap
                         : blocker_[i] ? std::max(s_.min_gap, spot.blocker_gap)
                                       : s_.min_gap;
      const double need = f.radius + p.radius + gap;
      const double dx = f.x - p.x, dy = f.y - p.y;
      if (dx * dx + dy * dy < need * need) return false;
    }
    return true;
  }

  /// A free footprint for `d` at `spot` (shrunk to the smallest size for the second half of the
  /// tries).
  Footprint place(Draw& d, const Spot& spot, int k) {
    const Region& r = spot.region;
    const int attempts = s_.attempts_per_object;
    for (int attempt = 0; attempt < attempts; ++attempt) {
      if (attempt == attempts / 2) d = smallest(d);
      Footprint f;
      f.radius = d.radius;
      if (spot.near != kNoTarget && attempt < attempts / 4) {
        // Near a target, mostly on the robot's side (-x) of it, where the arms come from.
        const Footprint& t =
            placed_[spot.near == kEitherTarget ? (rng_.chance(0.5) ? 0 : 1) : spot.near];
        const double distance =
            t.radius + d.radius + spot.near_gap + rng_.uniform(0.0, s_.near_target_distance);
        double angle = 0;
        if (spot.slot >= 0) {
          // In its slot of a fence facing the robot (the origin, between the bases).
          const int side = spot.slot % 2 ? 1 : -1, step = (spot.slot + 1) / 2;
          angle = std::atan2(-t.y, -t.x) + side * step * s_.blocker_spacing +
                  rng_.uniform(-0.25, 0.25) * s_.blocker_spacing;
        } else {
          angle =
              rng_.chance(0.75) ? rng_.uniform(0.5 * M_PI, 1.5 * M_PI) : rng_.uniform(-M_PI, M_PI);
        }
        f.x = round4(t.x + distance * std::cos(angle));
        f.y = round4(t.y + distance * std::sin(angle));
      } else {
        f.x = round4(rng_.uniform(r.x_min + d.radius, r.x_max - d.radius));
        f.y = round4(rng_.uniform(r.y_min + d.radius, r.y_max - d.radius));
      }
      if (free(f, spot)) return f;
    }
    // Random tries failed: scan a 1 mm grid, from a random corner, for any free spot.
    const double step = 1e-3;
    const double x0 = r.x_min + d.radius, x1 = r.x_max - d.radius;
    const double y0 = r.y_min + d.radius, y1 = r.y_max - d.radius;
    const long nx = static_cast<long>((x1 - x0) / step) + 1,
               ny = static_cast<long>((y1 - y0) / step) + 1;
    const long offset = static_cast<long>(rng_.unit() * static_cast<double>(nx * ny));
    for (long k = 0; k < nx * ny; ++k) {
      const long cell = (k + offset) % (nx * ny);
      Footprint f;
      f.radius = d.radius;
      f.x = round4(x0 + step * static_cast<double>(cell % nx));
      f.y = round4(y0 + step * static_cast<double>(cell / nx));
      if (free(f, spot)) return f;
    }
    std::ostringstream m;
    m << "generateScene: could not place O" << k + 1 << " (object " << k + 1 << " of "
      << s_.num_objects << ") in " << regionText(r) << " with min_gap " << s_.min_gap << " after "
      << attempts
      << " random attempts and a 1 mm grid scan: expected room for it, got a region too crowded "
         "(use fewer objects, a "
         "smaller min_gap or smaller radii)";
    throw Error(m.str());
  }

  static scene::Object object(int k, const Draw& d, const Footprint& f) {
    scene::Object o;
    o.id = std::to_string(k + 1);
    o.id.insert(o.id.begin(), 'O');  // not "O" + ...: g++ 12 warns falsely (-Wrestrict)
    o.shape = d.box ? Shape::box(d.sx, d.sy, d.height) : Shape::cylinder(d.radius, d.height);
    o.pose = Pose::Identity();
    o.pose.translation() = Eigen::Vector3d(f.x, f.y, 0.5 * d.height);
    if (d.box)
      o.pose.linear() = Eigen::AngleAxisd(d.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return o;
  }

  const GeneratorSettings& s_;
  Random rng_;
  const Region region_, table_;
  double radius_min_ = 0, radius_cap_ = 0;
  std::vector<Footprint> placed_;
  std::vector<bool> blocker_;       ///< per placed object: a Sparse target's blocker
  int blockers_[2] = {0, 0};        ///< Sparse: blockers placed per target
  bool first_target_left_ = false;  ///< Sparse: O1 at y >= 0 and O2 at y <= 0, else mirrored
};

}  // namespace

std::string layoutName(Layout layout) { return layout == Layout::Sparse ? "sparse" : "dense"; }

Layout parseLayout(const std::string& name) {
  if (name == "dense") return Layout::Dense;
  if (name == "sparse") return Layout::Sparse;
  throw Error("layout: expected dense or sparse, got '" + name + "'");
}

scene::Scene generateScene(const GeneratorSettings& settings) {
  checkSettings(settings);
  return Generator(settings).run();
}

}  // namespace duet::io
