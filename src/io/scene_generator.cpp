#include "duet/io/scene_generator.hpp"

#include <algorithm>
#include <cmath>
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

void checkSettings(const GeneratorSettings& s) {
  auto bad = [](const std::string& key, const std::string& expected, const std::string& got) {
    throw Error("generateScene: " + key + ": expected " + expected + ", got " + got);
  };
  auto finite = [&](const char* key, double v) {
    if (!std::isfinite(v)) bad(key, "a finite number", num(v));
  };
  for (auto [key, v] : {std::pair<const char*, double>{"box_fraction", s.box_fraction},
                        {"x_min", s.x_min},
                        {"x_max", s.x_max},
                        {"y_max", s.y_max},
                        {"radius_min", s.radius_min},
                        {"radius_max", s.radius_max},
                        {"height_min", s.height_min},
                        {"height_max", s.height_max},
                        {"min_gap", s.min_gap},
                        {"near_target_fraction", s.near_target_fraction},
                        {"near_target_distance", s.near_target_distance}})
    finite(key, v);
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
        "x [" + num(s.x_min) + ", " + num(s.x_max) + "], |y| <= " + num(s.y_max));
  if (!(s.box_fraction >= 0 && s.box_fraction <= 1))
    bad("box_fraction", "0..1", num(s.box_fraction));
  if (!(s.near_target_fraction >= 0 && s.near_target_fraction <= 1))
    bad("near_target_fraction", "0..1", num(s.near_target_fraction));
  if (!(s.min_gap >= 0)) bad("min_gap", "a non-negative number", num(s.min_gap));
  if (!(s.near_target_distance >= 0))
    bad("near_target_distance", "a non-negative number", num(s.near_target_distance));
  if (s.attempts_per_object < 1 || s.attempts_per_object > 1000000)
    bad("attempts_per_object", "1..1000000", std::to_string(s.attempts_per_object));
}

class Generator {
 public:
  explicit Generator(const GeneratorSettings& s) : s_(s), rng_(s.seed) {}

  scene::Scene run() {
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
      const Footprint f = place(d, near, k);
      scene.objects.push_back(object(k, d, f));
      placed_.push_back(f);
    }
    scene.targets = {0, 1};
    return scene;
  }

 private:
  Draw draw(bool box) {
    Draw d;
    d.box = box;
    d.height = round4(rng_.uniform(s_.height_min, s_.height_max));
    if (!box) {
      d.radius = round4(rng_.uniform(s_.radius_min, radius_cap_));
      return d;
    }
    const double rho = rng_.uniform(s_.radius_min, radius_cap_);
    const double angle = rng_.uniform(M_PI / 6, M_PI / 3);  // side ratio 1 .. sqrt(3)
    d.sx = round4(2 * rho * std::cos(angle));
    d.sy = round4(2 * rho * std::sin(angle));
    d.radius = 0.5 * std::hypot(d.sx, d.sy);
    d.yaw = round4(rng_.uniform(-0.5 * M_PI, 0.5 * M_PI));  // a box is symmetric under a half turn
    return d;
  }

  /// Largest radius drawn, so that the footprints (grown by half the gap) cover at most
  /// kDensity of the region (grown likewise) on average: random placement gets slow, then
  /// stuck, well before the densest packing (random sequential adsorption of discs jams near
  /// 0.55), so dense scenes get smaller objects. Never below radius_min.
  double radiusCap() const {
    constexpr double kDensity = 0.33;
    const double area = (s_.x_max - s_.x_min + s_.min_gap) * (2 * s_.y_max + s_.min_gap);
    const double mean = std::sqrt(kDensity * area / (s_.num_objects * M_PI)) - 0.5 * s_.min_gap;
    return std::clamp(2 * mean - s_.radius_min, s_.radius_min, s_.radius_max);
  }

  /// The smallest version of `d`: radius_min, same proportions.
  Draw smallest(const Draw& d) const {
    Draw out = d;
    if (!d.box) {
      out.radius = round4(s_.radius_min);
      return out;
    }
    const double scale = s_.radius_min / d.radius;
    out.sx = std::floor(d.sx * scale * 1e4) / 1e4;
    out.sy = std::floor(d.sy * scale * 1e4) / 1e4;
    out.radius = 0.5 * std::hypot(out.sx, out.sy);
    return out;
  }

  bool free(const Footprint& f) const {
    if (f.x - f.radius < s_.x_min || f.x + f.radius > s_.x_max || f.y - f.radius < -s_.y_max ||
        f.y + f.radius > s_.y_max)
      return false;
    for (const Footprint& p : placed_) {
      const double need = f.radius + p.radius + s_.min_gap;
      const double dx = f.x - p.x, dy = f.y - p.y;
      if (dx * dx + dy * dy < need * need) return false;
    }
    return true;
  }

  /// A free footprint for `d` (shrunk to the smallest size for the second half of the tries).
  Footprint place(Draw& d, bool near, int k) {
    const int attempts = s_.attempts_per_object;
    for (int attempt = 0; attempt < attempts; ++attempt) {
      if (attempt == attempts / 2) d = smallest(d);
      Footprint f;
      f.radius = d.radius;
      if (near && attempt < attempts / 4) {
        // Near a target, mostly on the robot's side (-x) of it, where the arms come from.
        const Footprint& t = placed_[rng_.chance(0.5) ? 0 : 1];
        const double distance =
            t.radius + d.radius + s_.min_gap + rng_.uniform(0.0, s_.near_target_distance);
        const double angle =
            rng_.chance(0.75) ? rng_.uniform(0.5 * M_PI, 1.5 * M_PI) : rng_.uniform(-M_PI, M_PI);
        f.x = round4(t.x + distance * std::cos(angle));
        f.y = round4(t.y + distance * std::sin(angle));
      } else {
        f.x = round4(rng_.uniform(s_.x_min + d.radius, s_.x_max - d.radius));
        f.y = round4(rng_.uniform(-s_.y_max + d.radius, s_.y_max - d.radius));
      }
      if (free(f)) return f;
    }
    // Random tries failed: scan a 1 mm grid, from a random corner, for any free spot.
    const double step = 1e-3;
    const double x0 = s_.x_min + d.radius, x1 = s_.x_max - d.radius;
    const double y0 = -s_.y_max + d.radius, y1 = s_.y_max - d.radius;
    const long nx = static_cast<long>((x1 - x0) / step) + 1,
               ny = static_cast<long>((y1 - y0) / step) + 1;
    const long offset = static_cast<long>(rng_.unit() * static_cast<double>(nx * ny));
    for (long k = 0; k < nx * ny; ++k) {
      const long cell = (k + offset) % (nx * ny);
      Footprint f;
      f.radius = d.radius;
      f.x = round4(x0 + step * static_cast<double>(cell % nx));
      f.y = round4(y0 + step * static_cast<double>(cell / nx));
      if (free(f)) return f;
    }
    std::ostringstream m;
    m << "generateScene: could not place O" << k + 1 << " (object " << k + 1 << " of "
      << s_.num_objects << ") in x [" << s_.x_min << ", " << s_.x_max << "], |y| <= " << s_.y_max
      << " with min_gap " << s_.min_gap << " after " << attempts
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
  double radius_cap_ = 0;
  std::vector<Footprint> placed_;
};

}  // namespace

scene::Scene generateScene(const GeneratorSettings& settings) {
  checkSettings(settings);
  return Generator(settings).run();
}

}  // namespace duet::io
