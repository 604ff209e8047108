#include "duet/io/scene_io.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <system_error>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include "duet/core/error.hpp"
#include "duet/robot/kinematics.hpp"
#include "yaml_reader.hpp"

namespace duet::io {
namespace {

using detail::inQuotes;
using detail::join;
using detail::lineOf;
using detail::shortText;
using detail::Value;

class Parser : public detail::YamlReader {
 public:
  using YamlReader::YamlReader;

  std::string id(const Value& v) const {
    const std::string what = "an id (letters, digits, '_', '-', '.')";
    const std::string s = string(v, what);
    for (char c : s)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
        fail(v, what);
    return s;
  }

  Eigen::Vector3d vec3(const Value& v, const std::string& what, bool must_be_positive) const {
    if (!v.node.IsSequence() || v.node.size() != 3) fail(v, what);
    Eigen::Vector3d out;
    for (std::size_t i = 0; i < 3; ++i) {
      const YAML::Node item = v.node[i];
      const Value e{item, item.Mark().line >= 0 ? lineOf(item.Mark()) : v.line,
                    v.path + "[" + std::to_string(i) + "]"};
      out[static_cast<int>(i)] = must_be_positive ? positive(e) : number(e);
    }
    return out;
  }

  Pose pose(const std::map<std::string, Value>& f, const Value& map) const {
    const Eigen::Vector3d xyz = vec3(required(f, map, "xyz", "a position [x, y, z] (m)"),
                                     "a position [x, y, z] (m)", false);
    Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
    if (const Value* r = optional(f, "rpy"))
      rpy = vec3(*r, "angles [roll, pitch, yaw] (rad)", false);
    Pose p = Pose::Identity();
    p.translation() = xyz;
    p.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    return p;
  }

  scene::Object object(const Value& v) const {
    static const std::vector<std::string> keys = {"id",   "shape", "radius", "height",
                                                  "size", "xyz",   "rpy",    "grasps"};
    const auto f = fields(v, keys, "an object");
    scene::Object o;
    o.line = v.line;
    o.id = id(required(f, v, "id", "an id"));
    const Value& shape = required(f, v, "shape", "a shape (cylinder or box)");
    const std::string kind = shape.node.IsScalar() ? shape.node.Scalar() : std::string();
    if (kind == "cylinder") {
      for (const char* k : {"size"})
        if (const Value* bad = optional(f, k))
          fail(bad->line, bad->path, "radius and height for a cylinder", "key 'size'");
      const double r = positive(required(f, v, "radius", "a positive number (m)"));
      const double h = positive(required(f, v, "height", "a positive number (m)"));
      o.shape = Shape::cylinder(r, h);
    } else if (kind == "box") {
      for (const char* k : {"radius", "height"})
        if (const Value* bad = optional(f, k))
          fail(bad->line, bad->path, "size [x, y, z] for a box", "key " + inQuotes(k));
      const Eigen::Vector3d s = vec3(required(f, v, "size", "a size [x, y, z] (m)"),
                                     "a size [x, y, z] of positive numbers (m)", true);
      o.shape = Shape::box(s.x(), s.y(), s.z());
    } else {
      fail(shape, "a shape (cylinder or box)");
    }
    o.pose = pose(f, v);
    if (const Value* g = optional(f, "grasps"); g && !g->node.IsNull()) {
      for (const Value& item : list(*g, "a list of grasps {xyz, rpy}")) {
        const auto gf = fields(item, {"xyz", "rpy"}, "a grasp");
        o.grasps.push_back(pose(gf, item));
      }
    }
    return o;
  }

  scene::Scene scene(const Value& top) const {
    static const std::vector<std::string> keys = {"name",    "robot",   "seed",
                                                  "objects", "fixed",   "targets",
                                                  "assign",  "dispose", "place_regions"};
    const auto f = fields(top, keys, "a scene");
    scene::Scene s;
    s.source = source();
    s.name = string(required(f, top, "name", "a name"), "a name (a string)");
    s.robot = string(required(f, top, "robot", "a robot (dual_ur5 or a path)"),
                     "a robot name or path (a string)");
    if (const Value* seed = optional(f, "seed"))
      s.seed = unsignedInteger(*seed, "an unsigned 64-bit integer");

    // Ids are unique over removable and fixed objects: id -> (key path, line).
    std::map<std::string, std::pair<std::string, int>> seen;
    auto add = [&](const Value& v, std::vector<scene::Object>& into) {
      scene::Object o = object(v);
      auto [it, inserted] = seen.emplace(o.id, std::make_pair(v.path, v.line));
      if (!inserted)
        fail(v.line, v.path + ".id", "an id not used before",
             inQuotes(o.id) + " (also " + it->second.first + ", line " +
                 std::to_string(it->second.second) + ")");
      into.push_back(std::move(o));
    };
    const Value& objects = required(f, top, "objects", "a list of removable objects");
    const auto object_items = list(objects, "a list of removable objects");
    if (object_items.size() > kMaxObjects)
      fail(objects.line, objects.path,
           "at most " + std::to_string(kMaxObjects) + " removable objects",
           std::to_string(object_items.size()));
    for (const Value& item : object_items) add(item, s.objects);
    if (const Value* fixed = optional(f, "fixed"); fixed && !fixed->node.IsNull())
      for (const Value& item : list(*fixed, "a list of fixed objects")) add(item, s.fixed);

    std::vector<std::string> removable_ids;
    for (const auto& o : s.objects) removable_ids.push_back(o.id);
    auto resolve = [&](const Value& v, const std::string& what) {
      const std::string name = id(v);
      const ObjectId index = s.objectIndex(name);
      if (index >= 0) return index;
      for (const auto& o : s.fixed)
        if (o.id == name) fail(v.line, v.path, what, inQuotes(name) + " (a fixed object)");
      fail(v.line, v.path, what + " (one of " + join(removable_ids) + ")",
           "unknown id " + inQuotes(name));
    };

    const Value& targets = required(f, top, "targets", "a list of 1 or 2 target ids");
    const auto target_items = list(targets, "a list of 1 or 2 target ids");
    if (target_items.empty()) fail(targets, "a list of 1 or 2 target ids");
    if (target_items.size() > static_cast<std::size_t>(kNumArms))
      fail(targets.line, targets.path,
           "at most " + std::to_string(kNumArms) + " targets (one per arm)",
           std::to_string(target_items.size()));
    for (const Value& item : target_items) {
      const ObjectId index = resolve(item, "the id of a removable object");
      if (s.isTarget(index))
        fail(item.line, item.path, "each target once", inQuotes(s.objects[index].id) + " twice");
      s.targets.push_back(index);
    }

    if (const Value* assign = optional(f, "assign"); assign && !assign->node.IsNull()) {
      if (!assign->node.IsMap()) fail(*assign, "a map target -> arm (R1 or R2)");
      std::vector<std::string> target_ids;
      for (ObjectId t : s.targets) target_ids.push_back(s.objects[t].id);
      std::map<ArmId, ObjectId> arm_used;
      for (auto it = assign->node.begin(); it != assign->node.end(); ++it) {
        const Value key{
            it->first, lineOf(it->first.Mark()),
            assign->path + "." + (it->first.IsScalar() ? shortText(it->first.Scalar()) : "?")};
        const ObjectId target = resolve(key, "a target id (one of " + join(target_ids) + ")");
        if (!s.isTarget(target))
          fail(key.line, key.path, "a target id (one of " + join(target_ids) + ")",
               inQuotes(s.objects[target].id) + " (not a target)");
        if (s.assign.count(target))
          fail(key.line, key.path, "each target once",
               "a second " + inQuotes(s.objects[target].id));
        const Value value{it->second,
                          it->second.IsNull() || it->second.Mark().line < 0
                              ? key.line
                              : lineOf(it->second.Mark()),
                          key.path};
        const std::string arm_text = value.node.IsScalar() ? value.node.Scalar() : "";
        ArmId arm = -1;
        for (ArmId a = 0; a < kNumArms; ++a)
          if (arm_text == armName(a)) arm = a;
        if (arm < 0) fail(value, "an arm (R1 or R2)");
        if (auto used = arm_used.find(arm); used != arm_used.end())
          fail(value.line, value.path,
               "an arm other than " + armName(arm) + " (it already grasps " +
                   s.objects[used->second].id + "; an arm grasps at most one target)",
               inQuotes(arm_text));
        arm_used[arm] = target;
        s.assign[target] = arm;
      }
    }
    if (const Value* dispose = optional(f, "dispose"); dispose && !dispose->node.IsNull()) {
      const std::string what = "drop, relocate or relocate,drop";
      const std::string text = string(*dispose, what);
      try {
        s.dispose = scene::parseDispose(text);
      } catch (const Error&) {
        fail(*dispose, what);
      }
    }
    if (const Value* regions = optional(f, "place_regions"); regions && !regions->node.IsNull())
      for (const Value& item :
           list(*regions, "a list of rectangles {x: [min, max], y: [min, max]}"))
        s.place_regions.push_back(placeRegion(item));
    return s;
  }

  /// {x: [min, max], y: [min, max]} on the table top, min < max.
  scene::PlaceRegion placeRegion(const Value& v) const {
    const auto f = fields(v, {"x", "y"}, "a rectangle {x: [min, max], y: [min, max]}");
    auto range = [&](const char* key) {
      const Value& r = required(f, v, key, "a range [min, max] (m)");
      if (!r.node.IsSequence() || r.node.size() != 2) fail(r, "a range [min, max] (m)");
      std::array<double, 2> out{};
      for (std::size_t i = 0; i < 2; ++i) {
        const YAML::Node item = r.node[i];
        out[i] = number({item, item.Mark().line >= 0 ? lineOf(item.Mark()) : r.line,
                         r.path + "[" + std::to_string(i) + "]"});
      }
      if (!(out[0] < out[1])) fail(r, "a range [min, max] with min < max (m)");
      return out;
    };
    const auto x = range("x"), y = range("y");
    return {x[0], x[1], y[0], y[1], v.line};
  }
};

// ---------------------------------------------------------------------------------------------
// Geometry

/// FCL geometry of `shape`, eroded by `erosion` on every side (contact tolerance).
std::shared_ptr<fcl::CollisionGeometryd> geometry(const Shape& shape, double erosion) {
  auto shrink = [erosion](double half) { return std::max(half - erosion, 0.5 * half); };
  const Eigen::Vector3d& d = shape.dims;
  switch (shape.type) {
    case ShapeType::Box:
      return std::make_shared<fcl::Boxd>(2 * shrink(d.x() / 2), 2 * shrink(d.y() / 2),
                                         2 * shrink(d.z() / 2));
    case ShapeType::Cylinder:
      return std::make_shared<fcl::Cylinderd>(shrink(d.x()), 2 * shrink(d.y() / 2));
    case ShapeType::Capsule:
      return std::make_shared<fcl::Capsuled>(shrink(d.x()), d.y());
    case ShapeType::Sphere:
      return std::make_shared<fcl::Sphered>(shrink(d.x()));
    case ShapeType::Hull: {
      const auto hull = offsetHull(*shape.hull, -erosion);
      auto faces = std::make_shared<std::vector<int>>();
      for (const auto& t : hull->triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
      return std::make_shared<fcl::Convexd>(
          std::make_shared<std::vector<Eigen::Vector3d>>(hull->vertices),
          static_cast<int>(hull->triangles.size()), faces);
    }
  }
  return nullptr;
}

bool intersects(const fcl::CollisionGeometryd& a, const Pose& pa, const fcl::CollisionGeometryd& b,
                const Pose& pb) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&a, fcl::Transform3d(pa.matrix()), &b, fcl::Transform3d(pb.matrix()), request,
                      result) > 0;
}

/// Half extents of the world-axis-aligned box around `shape` at rotation `r`.
Eigen::Vector3d halfExtents(const Shape& shape, const Eigen::Matrix3d& r) {
  const Eigen::Vector3d& d = shape.dims;
  if (shape.type == ShapeType::Box) return r.cwiseAbs() * (0.5 * d);
  Eigen::Vector3d out;
  const Eigen::Vector3d axis = r.col(2);
  const double radius = d.x();
  const double half_length = shape.type == ShapeType::Sphere ? 0.0 : 0.5 * d.y();
  for (int i = 0; i < 3; ++i) {
    const double a = std::min(1.0, std::abs(axis[i]));
    // A capsule is a segment swept by a sphere; a cylinder a segment swept by a disc.
    const double lateral =
        shape.type == ShapeType::Cylinder ? radius * std::sqrt(1.0 - a * a) : radius;
    out[i] = half_length * a + lateral;
  }
  return out;
}

std::string fmt(double value) {
  std::ostringstream s;
  s.precision(4);
  s << std::fixed << value;
  return s.str();
}

struct Placed {
  const scene::Object* object;
  std::string key;  // "objects[2] 'O3'"
  bool removable;
  std::shared_ptr<fcl::CollisionGeometryd> half_eroded, eroded;
};

// ---------------------------------------------------------------------------------------------
// Writing

std::string number(double value) {
  if (value == 0.0) value = 0.0;  // no "-0"
  std::array<char, 64> buf{};
  const auto [ptr, ec] =
      std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::general, 15);
  return ec == std::errc() ? std::string(buf.data(), ptr) : std::string("0");
}

std::string scalar(const std::string& text) {
  static const std::vector<std::string> reserved = {"true", "false", "null", "yes", "no",
                                                    "on",   "off",   "y",    "n",   "~"};
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  bool plain = !text.empty() && (std::isalpha(static_cast<unsigned char>(text[0])) ||
                                 text[0] == '_' || text[0] == '/');
  for (char c : text)
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' ||
                      c == '/' || c == '-');
  plain = plain && std::find(reserved.begin(), reserved.end(), lower) == reserved.end();
  if (plain) return text;
  std::string out = "\"";
  for (char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string vec(const Eigen::Vector3d& v) {
  return "[" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + "]";
}

/// An angle with 12 decimals at most: far below any meaningful precision, and coarse enough
/// that rpy -> rotation -> rpy prints the same digits again.
std::string angle(double value) {
  std::array<char, 64> buf{};
  const auto [ptr, ec] =
      std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::fixed, 12);
  std::string s = ec == std::errc() ? std::string(buf.data(), ptr) : std::string("0");
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string angles(const Eigen::Vector3d& v) {
  return "[" + angle(v.x()) + ", " + angle(v.y()) + ", " + angle(v.z()) + "]";
}

/// [roll, pitch, yaw] with R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d rpyOf(const Eigen::Matrix3d& r) {
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
  if (std::hypot(r(0, 0), r(1, 0)) < 1e-12) {  // gimbal lock: put the whole turn in yaw
    return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};
  }
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

std::string poseKeys(const Pose& p, bool always_rpy) {
  std::string out = "xyz: " + vec(p.translation());
  if (always_rpy || !p.linear().isIdentity(0.0)) out += ", rpy: " + angles(rpyOf(p.linear()));
  return out;
}

std::string objectLine(const scene::Object& o) {
  std::string out = "  - {id: " + scalar(o.id) + ", ";
  const Eigen::Vector3d& d = o.shape.dims;
  if (o.shape.type == ShapeType::Cylinder) {
    out += "shape: cylinder, radius: " + number(d.x()) + ", height: " + number(d.y()) + ", ";
  } else if (o.shape.type == ShapeType::Box) {
    out += "shape: box, size: " + vec(d) + ", ";
  } else {
    throw Error("writeScene: object '" + o.id +
                "': expected a cylinder or a box (the scene format's shapes), got a " +
                (o.shape.type == ShapeType::Capsule ? "capsule" : "sphere"));
  }
  out += poseKeys(o.pose, false);
  if (!o.grasps.empty()) {
    out += ", grasps: [";
    for (std::size_t i = 0; i < o.grasps.size(); ++i)
      out += (i ? ", {" : "{") + poseKeys(o.grasps[i], true) + "}";
    out += "]";
  }
  return out + "}\n";
}

}  // namespace

scene::Scene parseScene(const std::string& text, const std::string& source_name) {
  const Parser parser(source_name);
  const detail::Value root =
      parser.document(text, kMaxSceneBytes, "a scene", "name, robot, objects, targets");
  try {
    return parser.scene(root);
  } catch (const YAML::Exception& e) {
    parser.fail(detail::lineOf(e.mark), "", "a readable scene", detail::printable(e.msg));
  }
}

scene::Scene loadScene(const std::string& path) {
  return parseScene(detail::readTextFile(path, kMaxSceneBytes, "a scene file"), path);
}

void checkSceneGeometry(const scene::Scene& scene, const robot::RobotModel& robot) {
  const std::string source = scene.source.empty() ? "<scene>" : scene.source;
  constexpr double tol = kSceneContactTolerance;

  std::vector<Placed> placed;
  auto add = [&](const std::vector<scene::Object>& objects, const char* list, bool removable) {
    for (std::size_t i = 0; i < objects.size(); ++i)
      placed.push_back(
          {&objects[i], std::string(list) + "[" + std::to_string(i) + "] '" + objects[i].id + "'",
           removable, geometry(objects[i].shape, tol / 2), geometry(objects[i].shape, tol)});
  };
  add(scene.objects, "objects", true);
  add(scene.fixed, "fixed", false);
  auto fail = [&](const Placed& p, const std::string& expected, const std::string& got) {
    throw Error(source + ":" + std::to_string(std::max(p.object->line, 1)) + ": " + p.key +
                ": expected " + expected + ", got " + got);
  };

  // A robot without table_link gets the default table: it must not cut into the cell (a cell
  // body named like a table stands for the table in the collision model, and is not checked).
  const robot::Table& t = robot.table;
  const auto named_table = [](std::string name) {
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return name.find("table") != std::string::npos;
  };
  if (!t.from_link) {
    Pose pose = Pose::Identity();
    pose.translation() =
        Eigen::Vector3d(0.5 * (t.x_min + t.x_max), 0.5 * (t.y_min + t.y_max), -0.5 * t.thickness);
    const auto table =
        geometry(Shape::box(t.x_max - t.x_min, t.y_max - t.y_min, t.thickness), tol / 2);
    std::string hit;
    for (const auto& body : robot.cell_bodies)
      if (!named_table(body.name) &&
          intersects(*table, pose, *geometry(body.shape, tol / 2), body.origin))
        hit.append(hit.empty() ? "'" : ", '").append(body.name).append("'");
    if (!hit.empty())
      throw Error(robot.source + ": no key 'table_link': expected the default table (x [" +
                  fmt(t.x_min) + ", " + fmt(t.x_max) + "], y [" + fmt(t.y_min) + ", " +
                  fmt(t.y_max) + "], " + fmt(t.thickness) +
                  " m thick, top at z = 0) clear of the cell, got it through the cell body " + hit +
                  "; name the cell's table link with table_link");
  }

  for (std::size_t i = 0; i < scene.place_regions.size(); ++i) {
    const scene::PlaceRegion& r = scene.place_regions[i];
    if (r.x_max <= t.x_min || r.x_min >= t.x_max || r.y_max <= t.y_min || r.y_min >= t.y_max)
      throw Error(source + ":" + std::to_string(std::max(r.line, 1)) + ": place_regions[" +
                  std::to_string(i) + "]: expected a rectangle on the table (x [" + fmt(t.x_min) +
                  ", " + fmt(t.x_max) + "], y [" + fmt(t.y_min) + ", " + fmt(t.y_max) +
                  "]), got x [" + fmt(r.x_min) + ", " + fmt(r.x_max) + "], y [" + fmt(r.y_min) +
                  ", " + fmt(r.y_max) + "]");
  }

  // The table: over its extent, not into its top.
  for (const Placed& p : placed) {
    const Eigen::Vector3d c = p.object->pose.translation();
    const Eigen::Vector3d h = halfExtents(p.object->shape, p.object->pose.linear());
    const double bottom = c.z() - h.z();
    if (bottom < -tol)
      fail(p, "to rest on or above the table top (z = 0)",
           "its lowest point at z = " + fmt(bottom) + " (" + fmt(-bottom) + " m into the table)");
    if (c.x() - h.x() < t.x_min - tol || c.x() + h.x() > t.x_max + tol ||
        c.y() - h.y() < t.y_min - tol || c.y() + h.y() > t.y_max + tol)
      fail(p,
           "to lie within the table's extent x [" + fmt(t.x_min) + ", " + fmt(t.x_max) + "], y [" +
               fmt(t.y_min) + ", " + fmt(t.y_max) + "]",
           "x [" + fmt(c.x() - h.x()) + ", " + fmt(c.x() + h.x()) + "], y [" + fmt(c.y() - h.y()) +
               ", " + fmt(c.y() + h.y()) + "]");
  }

  // Objects against each other (fixed objects may overlap one another).
  for (std::size_t i = 0; i < placed.size(); ++i)
    for (std::size_t j = i + 1; j < placed.size(); ++j) {
      const Placed &a = placed[i], &b = placed[j];
      if (!a.removable && !b.removable) continue;
      if (intersects(*a.half_eroded, a.object->pose, *b.half_eroded, b.object->pose))
        fail(b.removable ? b : a, "no intersection with another object",
             "an intersection with " + (b.removable ? a : b).key + " (line " +
                 std::to_string((b.removable ? a : b).object->line) + ")");
    }

  // The cell's bodies and both arms at home.
  struct Body {
    std::string key;
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    Pose pose;
  };
  std::vector<Body> bodies;
  for (const auto& body : robot.cell_bodies)
    bodies.push_back({"the cell body '" + body.name + "'", geometry(body.shape, 0.0), body.origin});
  for (const auto& arm : robot.arms) {
    if (arm.bodies.empty()) continue;
    DUET_THROW_UNLESS(arm.home.size() == arm.dof(),
                      robot.source + ": arm " + arm.name + ": expected a home configuration of " +
                          std::to_string(arm.dof()) + " joint values, got " +
                          std::to_string(arm.home.size()));
    std::vector<Pose> links(arm.links.size(), Pose::Identity());
    robot::forwardKinematics(arm, arm.home.data(), links.data());
    for (const auto& body : arm.bodies) {
      const Pose pose = body.link >= 0 && static_cast<std::size_t>(body.link) < links.size()
                            ? links[body.link] * body.origin
                            : body.origin;
      bodies.push_back({"arm " + arm.name + " at home (body '" + body.name + "')",
                        geometry(body.shape, 0.0), pose});
    }
  }
  for (const Placed& p : placed)
    for (const Body& b : bodies)
      if (intersects(*p.eroded, p.object->pose, *b.geometry, b.pose))
        fail(p, "no intersection with the robot or the cell", "an intersection with " + b.key);
}

std::string writeScene(const scene::Scene& scene) {
  std::string out;
  out += "name: " + scalar(scene.name) + "\n";
  out += "robot: " + scalar(scene.robot) + "\n";
  out += "seed: " + std::to_string(scene.seed) + "\n";
  out += scene.objects.empty() ? "objects: []\n" : "objects:\n";
  for (const auto& o : scene.objects) out += objectLine(o);
  if (!scene.fixed.empty()) {
    out += "fixed:\n";
    for (const auto& o : scene.fixed) out += objectLine(o);
  }
  auto idOf = [&](ObjectId i) {
    DUET_THROW_UNLESS(i >= 0 && static_cast<std::size_t>(i) < scene.objects.size(),
                      "writeScene: expected target ids indexing objects, got " + std::to_string(i));
    return scalar(scene.objects[i].id);
  };
  out += "targets: [";
  for (std::size_t i = 0; i < scene.targets.size(); ++i)
    out += (i ? ", " : "") + idOf(scene.targets[i]);
  out += "]\n";
  if (!scene.assign.empty()) {
    out += "assign: {";
    bool first = true;
    for (const auto& [target, arm] : scene.assign) {
      out += (first ? "" : ", ") + idOf(target) + ": " + armName(arm);
      first = false;
    }
    out += "}\n";
  }
  if (scene.dispose != scene::Dispose::Drop)
    out += "dispose: " + scalar(scene::disposeName(scene.dispose)) + "\n";
  if (!scene.place_regions.empty()) {
    out += "place_regions:\n";
    for (const auto& r : scene.place_regions)
      out += "  - {x: [" + number(r.x_min) + ", " + number(r.x_max) + "], y: [" + number(r.y_min) +
             ", " + number(r.y_max) + "]}\n";
  }
  return out;
}

}  // namespace duet::io
