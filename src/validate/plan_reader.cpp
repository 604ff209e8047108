// The validator's own plan JSON reader (it shares no code with io::planToJson).
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "duet/core/error.hpp"
#include "duet/validate/validator.hpp"

namespace duet::validate {
namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw Error(source_ + ": key '" + key + "': " + what);
  }

  static std::string typeOf(const json& j) {
    if (j.is_null()) return "null";
    if (j.is_boolean()) return "a boolean";
    if (j.is_number()) return "a number";
    if (j.is_string()) return "a string";
    if (j.is_array()) return "an array";
    return "an object";
  }

  const json& member(const json& obj, const std::string& name, const std::string& key) const {
    const auto it = obj.find(name);
    if (it == obj.end()) fail(key, "missing");
    return *it;
  }
  const json& object(const json& j, const std::string& key) const {
    if (!j.is_object()) fail(key, "expected an object, got " + typeOf(j));
    return j;
  }
  const json& array(const json& j, const std::string& key) const {
    if (!j.is_array()) fail(key, "expected an array, got " + typeOf(j));
    return j;
  }
  std::string string(const json& j, const std::string& key) const {
    if (!j.is_string()) fail(key, "expected a string, got " + typeOf(j));
    return j.get<std::string>();
  }
  double number(const json& j, const std::string& key) const {
    if (!j.is_number()) fail(key, "expected a number, got " + typeOf(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(key, "expected a finite number");
    return v;
  }

  ReplayTrajectory trajectory(const json& j, const std::string& key) const {
    object(j, key);
    ReplayTrajectory out;
    const json& names = array(member(j, "joint_names", key + ".joint_names"), key + ".joint_names");
    for (std::size_t k = 0; k < names.size(); ++k)
      out.joint_names.push_back(string(names[k], key + ".joint_names[" + std::to_string(k) + "]"));
    const json& points = array(member(j, "points", key + ".points"), key + ".points");
    if (points.empty()) fail(key + ".points", "expected at least one point");
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::string pk = key + ".points[" + std::to_string(k) + "]";
      object(points[k], pk);
      out.t.push_back(number(member(points[k], "t", pk + ".t"), pk + ".t"));
      const json& q = array(member(points[k], "q", pk + ".q"), pk + ".q");
      if (q.size() != names.size())
        fail(pk + ".q", "expected " + std::to_string(names.size()) +
                            " values (one per joint name), got " + std::to_string(q.size()));
      JointVector v(static_cast<Eigen::Index>(q.size()));
      for (std::size_t d = 0; d < q.size(); ++d)
        v[static_cast<Eigen::Index>(d)] = number(q[d], pk + ".q[" + std::to_string(d) + "]");
      out.q.push_back(std::move(v));
    }
    return out;
  }

  /// {"xyz": [x, y, z], "rpy": [roll, pitch, yaw]}: R = Rz(yaw) Ry(pitch) Rx(roll).
  Pose pose(const json& j, const std::string& key) const {
    object(j, key);
    std::array<Eigen::Vector3d, 2> v;
    const char* names[2] = {"xyz", "rpy"};
    for (int i = 0; i < 2; ++i) {
      const std::string k = key + "." + names[i];
      const json& a = array(member(j, names[i], k), k);
      if (a.size() != 3) fail(k, "expected 3 numbers, got " + std::to_string(a.size()));
      for (std::size_t d = 0; d < 3; ++d)
        v[i][static_cast<Eigen::Index>(d)] = number(a[d], k + "[" + std::to_string(d) + "]");
    }
    Pose p = Pose::Identity();
    p.linear() = (Eigen::AngleAxisd(v[1].z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(v[1].y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(v[1].x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    p.translation() = v[0];
    return p;
  }

  ReplayAction action(const json& j, const std::string& key) const {
    object(j, key);
    ReplayAction a;
    a.object = string(member(j, "object", key + ".object"), key + ".object");
    a.action = string(member(j, "action", key + ".action"), key + ".action");
    if (a.action != "remove" && a.action != "grasp")
      fail(key + ".action", "expected 'remove' or 'grasp', got '" + a.action + "'");
    if (const auto it = j.find("trajectory"); it != j.end() && !it->is_null())
      a.trajectory = trajectory(*it, key + ".trajectory");
    if (const auto it = j.find("grasp_t"); it != j.end() && !it->is_null())
      a.grasp_t = number(*it, key + ".grasp_t");
    if (const auto it = j.find("release_t"); it != j.end() && !it->is_null())
      a.release_t = number(*it, key + ".release_t");
    if (const auto it = j.find("close_t"); it != j.end() && !it->is_null())
      a.close_t = number(*it, key + ".close_t");
    if (const auto it = j.find("open_t"); it != j.end() && !it->is_null())
      a.open_t = number(*it, key + ".open_t");
    if (const auto it = j.find("place_pose"); it != j.end() && !it->is_null())
      a.place_pose = pose(*it, key + ".place_pose");
    if (a.trajectory && !a.grasp_t) fail(key + ".grasp_t", "missing (required with a trajectory)");
    if (a.action == "remove" && a.trajectory && !a.release_t)
      fail(key + ".release_t", "missing (required for a removal with a trajectory)");
    return a;
  }

  ReplayPlan plan(const json& root) const {
    ReplayPlan out;
    out.source = source_;
    object(root, "(root)");
    out.status = string(member(root, "status", "status"), "status");
    if (out.status != "solved" && out.status != "no_solution")
      fail("status", "expected 'solved' or 'no_solution', got '" + out.status + "'");
    if (const auto it = root.find("reason"); it != root.end() && !it->is_null())
      out.reason = string(*it, "reason");
    const json& steps = array(member(root, "steps", "steps"), "steps");
    for (std::size_t s = 0; s < steps.size(); ++s) {
      const std::string sk = "steps[" + std::to_string(s) + "]";
      object(steps[s], sk);
      ReplayStep step;
      for (int a = 0; a < kNumArms; ++a) {
        const auto it = steps[s].find(armName(a));
        if (it == steps[s].end() || it->is_null()) continue;
        step.arms[a] = action(*it, sk + "." + armName(a));
      }
      out.steps.push_back(std::move(step));
    }
    return out;
  }

 private:
  std::string source_;
};

/// The plan contract nests about eight levels deep; refuse absurd nesting before the
/// (recursive) parser sees it.
void checkNesting(const std::string& text, const std::string& source) {
  constexpr int kMaxDepth = 64;
  int depth = 0;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    if (c == '[' || c == '{') {
      if (++depth > kMaxDepth)
        throw Error(source + ": not a plan: nested deeper than " + std::to_string(kMaxDepth) +
                    " levels");
    }
    if (c == ']' || c == '}') --depth;
  }
}

}  // namespace

ReplayPlan parsePlanJson(const std::string& text, const std::string& source) {
  DUET_THROW_UNLESS(text.size() <= kMaxPlanBytes, source + ":1: expected a plan of at most " +
                                                      std::to_string(kMaxPlanBytes >> 20) +
                                                      " MB, got " + std::to_string(text.size()) +
                                                      " bytes");
  checkNesting(text, source);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(source + ": not valid JSON: " + e.what());
  }
  return Reader(source).plan(root);
}

ReplayPlan readPlanJson(const std::string& path_or_text) {
  for (char c : path_or_text) {
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    if (c == '{') return parsePlanJson(path_or_text, "<text>");
    break;
  }
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_or_text, ec);
  DUET_THROW_UNLESS(ec || size <= kMaxPlanBytes, path_or_text +
                                                     ":1: expected a plan file of at most " +
                                                     std::to_string(kMaxPlanBytes >> 20) +
                                                     " MB, got " + std::to_string(size) + " bytes");
  std::ifstream in(path_or_text, std::ios::binary);
  DUET_THROW_UNLESS(in, path_or_text + ": cannot open the plan file");
  std::ostringstream text;
  text << in.rdbuf();
  DUET_THROW_UNLESS(!text.str().empty(), path_or_text + ": empty plan file");
  return parsePlanJson(text.str(), path_or_text);
}

}  // namespace duet::validate
