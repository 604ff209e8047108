#include "duet/io/scene_io.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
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
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include "duet/core/error.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::io {
namespace {

// ---------------------------------------------------------------------------------------------
// Messages

/// Printable, shortened form of a scalar's text for messages.
std::string shortText(const std::string& text) {
  constexpr std::size_t kMax = 40;
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  if (text.size() > kMax) out += "...";
  return out;
}

std::string inQuotes(const std::string& text) { return "'" + shortText(text) + "'"; }

/// What a node is, for the "got ..." half of a message.
std::string describe(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return node.Tag() == "!" ? "the string " + inQuotes(node.Scalar()) : inQuotes(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list of " + std::to_string(node.size()) + (node.size() == 1 ? " item" : " items");
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

int lineOf(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 1; }

std::string join(const std::vector<std::string>& items, std::size_t max_items = 8) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < max_items; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > max_items) out += ", ...";
  return out;
}

/// A value in the document: the node, where it is (line) and how to name it (key path).
struct Value {
  YAML::Node node;
  int line = 1;
  std::string path;
};

class Parser {
 public:
  explicit Parser(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& path, const std::string& expected,
                         const std::string& got) const {
    std::string message = source_ + ":" + std::to_string(line) + ": ";
    if (!path.empty()) message += path + ": ";
    throw Error(message + "expected " + expected + ", got " + got);
  }
  [[noreturn]] void fail(const Value& v, const std::string& expected) const {
    fail(v.line, v.path, expected, describe(v.node));
  }

  /// The entries of map `v`, checked against `allowed` (no unknown, no duplicate keys).
  std::map<std::string, Value> fields(const Value& v, const std::vector<std::string>& allowed,
                                      const std::string& what) const {
    if (!v.node.IsMap()) fail(v, what + " (a map with keys " + join(allowed, 99) + ")");
    std::map<std::string, Value> out;
    for (auto it = v.node.begin(); it != v.node.end(); ++it) {
      const YAML::Node& key = it->first;
      const int key_line = lineOf(key.Mark());
      if (!key.IsScalar())
        fail(key_line, v.path, "a key name (one of " + join(allowed, 99) + ")", describe(key));
      const std::string name = key.Scalar();
      const std::string path = (v.path.empty() ? "" : v.path + ".") + shortText(name);
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        fail(key_line, path, "a key of " + what + " (" + join(allowed, 99) + ")",
             "unknown key " + inQuotes(name));
      if (out.count(name))
        fail(key_line, path, "each key once",
             "a second " + inQuotes(name) + " (first at line " + std::to_string(out[name].line) +
                 ")");
      const YAML::Node& value = it->second;
      // A null value (`key:`) is marked at the next token; name the key's line instead.
      const int line = value.IsNull() || value.Mark().line < 0 ? key_line : lineOf(value.Mark());
      out[name] = Value{value, line, path};
    }
    return out;
  }

  /// The required field `name` of a map parsed by fields().
  const Value& required(const std::map<std::string, Value>& f, const Value& map,
                        const std::string& name, const std::string& what) const {
    auto it = f.find(name);
    if (it == f.end())
      fail(map.line, map.path.empty() ? name : map.path + "." + name, what,
           "nothing (missing key)");
    return it->second;
  }

  const Value* optional(const std::map<std::string, Value>& f, const std::string& name) const {
    auto it = f.find(name);
    return it == f.end() ? nullptr : &it->second;
  }

  std::string string(const Value& v, const std::string& what) const {
    if (!v.node.IsScalar() || v.node.Scalar().empty()) fail(v, what);
    return v.node.Scalar();
  }

  std::string id(const Value& v) const {
    const std::string what = "an id (letters, digits, '_', '-', '.')";
    const std::string s = string(v, what);
    for (char c : s)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
        fail(v, what);
    return s;
  }

  double number(const Value& v, const std::string& what = "a number") const {
    if (!v.node.IsScalar() || v.node.Tag() == "!") fail(v, what);
    const std::string& text = v.node.Scalar();
    std::string lower;
    for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* special : {".nan", ".inf", "+.inf", "-.inf"})
      if (lower == special) fail(v.line, v.path, "a finite " + what.substr(2), text);
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+') ++begin;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range)
      fail(v.line, v.path, "a finite " + what.substr(2), text);
    if (ec != std::errc() || ptr != end || begin == end) fail(v, what);
    if (!std::isfinite(value)) fail(v.line, v.path, "a finite " + what.substr(2), text);
    return value;
  }

  double positive(const Value& v, const std::string& what = "a positive number (m)") const {
    const double value = number(v, what);
    if (!(value > 0.0)) fail(v.line, v.path, what, v.node.Scalar());
    return value;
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

  std::vector<Value> list(const Value& v, const std::string& what) const {
    if (!v.node.IsSequence()) fail(v, what);
    std::vector<Value> out;
    std::size_t i = 0;
    for (auto it = v.node.begin(); it != v.node.end(); ++it, ++i) {
      const YAML::Node item = *it;
      const int line = item.IsNull() || item.Mark().line < 0 ? v.line : lineOf(item.Mark());
      out.push_back(Value{item, line, v.path + "[" + std::to_string(i) + "]"});
    }
    return out;
  }

  std::uint64_t unsignedInteger(const Value& v, const std::string& what) const {
    if (!v.node.IsScalar() || v.node.Tag() == "!") fail(v, what);
    const std::string& text = v.node.Scalar();
    std::uint64_t value = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) fail(v, what);
    return value;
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

  scene::Scene scene(const YAML::Node& root) const {
    static const std::vector<std::string> keys = {"name",  "robot",   "seed",  "objects",
                                                  "fixed", "targets", "assign"};
    const Value top{root, lineOf(root.Mark()), ""};
    const auto f = fields(top, keys, "a scene");
    scene::Scene s;
    s.source = source_;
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
    return s;
  }

 private:
  std::string source_;
};

/// Records where each document starts; ignores everything else.
class DocumentStarts : public YAML::EventHandler {
 public:
  explicit DocumentStarts(std::vector<YAML::Mark>& starts) : starts_(starts) {}
  void OnDocumentStart(const YAML::Mark& mark) override { starts_.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  std::vector<YAML::Mark>& starts_;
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
  if (text.size() > kMaxSceneBytes)
    parser.fail(1, "", "a scene of at most " + std::to_string(kMaxSceneBytes >> 20) + " MB",
                std::to_string(text.size()) + " bytes");
  YAML::Node root;
  std::vector<YAML::Mark> starts;
  try {
    root = YAML::Load(text);
    // Count the documents with a bounded number of parser calls: YAML::LoadAll loops forever
    // (allocating) on a stray ',' because yaml-cpp 0.7 then returns an empty document without
    // consuming anything.
    std::istringstream stream(text);
    YAML::Parser events(stream);
    DocumentStarts handler(starts);
    for (int i = 0; i < 2 && events.HandleNextDocument(handler); ++i) {
    }
  } catch (const YAML::DeepRecursion& e) {
    parser.fail(lineOf(e.mark), "", "YAML nested at most " + std::to_string(e.depth()) + " deep",
                "deeper nesting");
  } catch (const YAML::Exception& e) {
    parser.fail(lineOf(e.mark), "", "valid YAML", e.msg);
  }
  if (starts.size() >= 2 && starts[1].pos == starts[0].pos) {
    const auto pos = static_cast<std::size_t>(std::max(starts[0].pos, 0));
    parser.fail(lineOf(starts[0]), "", "valid YAML",
                "an unexpected " + inQuotes(text.substr(pos, 1)));
  }
  if (starts.size() >= 2) parser.fail(lineOf(starts[1]), "", "one YAML document", "more than one");
  if (root.IsNull())
    parser.fail(1, "", "a scene (a YAML map with keys name, robot, objects, targets)",
                "an empty document");
  try {
    return parser.scene(root);
  } catch (const YAML::Exception& e) {
    parser.fail(lineOf(e.mark), "", "a readable scene", e.msg);
  }
}

scene::Scene loadScene(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status))
    throw Error(path + ": expected a scene file, got " +
                (ec && ec != std::errc::no_such_file_or_directory ? ec.message() : "no such file"));
  if (fs::is_directory(status)) throw Error(path + ": expected a scene file, got a directory");
  if (!fs::is_regular_file(status))
    throw Error(path + ": expected a regular scene file, got a special file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw Error(path + ": expected a readable scene file, got " + ec.message());
  if (size > kMaxSceneBytes)
    throw Error(path + ":1: expected a scene of at most " + std::to_string(kMaxSceneBytes >> 20) +
                " MB, got " + std::to_string(size) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Error(path + ": expected a readable scene file, got permission denied or I/O error");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path + ": expected a readable scene file, got an I/O error");
  return parseScene(text.str(), path);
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

  // The table: over its extent, not into its top.
  const robot::Table& t = robot.table;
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
  return out;
}

}  // namespace duet::io
