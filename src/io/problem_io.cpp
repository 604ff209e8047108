#include "duet/io/problem_io.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "duet/core/error.hpp"

namespace duet::io {
namespace {

std::string quoted(const std::string& s) { return std::string("'").append(s).append("'"); }

std::string describeNode(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar:
      return quoted(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

int lineOf(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 1; }

/// Natural order of names: digit runs compare as numbers ("O2" < "O10").
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      std::string na = a.substr(i, i2 - i), nb = b.substr(j, j2 - j);
      na.erase(0, std::min(na.find_first_not_of('0'), na.size() - 1));
      nb.erase(0, std::min(nb.find_first_not_of('0'), nb.size() - 1));
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if (a.size() - i != b.size() - j) return a.size() - i < b.size() - j;
  return a < b;  // e.g. "O01" vs "O1": any fixed order
}

struct Value {
  YAML::Node node;
  int line = 1;
  std::string path;
};

class ProblemParser {
 public:
  explicit ProblemParser(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(int line, const std::string& path, const std::string& expected,
                         const std::string& got) const {
    std::string message = source_;
    message.append(":").append(std::to_string(line)).append(": ");
    if (!path.empty()) message.append("key ").append(quoted(path)).append(": ");
    throw Error(message.append("expected ").append(expected).append(", got ").append(got));
  }
  [[noreturn]] void fail(const Value& v, const std::string& expected) const {
    fail(v.line, v.path, expected, describeNode(v.node));
  }

  /// The entries of map `v` in document order; keys must be strings, each once, and (when
  /// `allowed` is not empty) one of `allowed`.
  std::vector<std::pair<std::string, Value>> entries(const Value& v,
                                                     const std::vector<std::string>& allowed,
                                                     const std::string& what) const {
    if (!v.node.IsMap()) fail(v, what);
    std::vector<std::pair<std::string, Value>> out;
    std::map<std::string, int> seen;
    for (auto it = v.node.begin(); it != v.node.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      const int key_line = lineOf(key.Mark());
      if (!key.IsScalar()) fail(key_line, v.path, "a name as key", describeNode(key));
      const std::string name = key.Scalar();
      const std::string path = v.path.empty() ? name : v.path + "." + name;
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string keys;
        for (const auto& k : allowed) keys.append(keys.empty() ? "" : ", ").append(k);
        fail(key_line, path, "one of the keys " + keys, "unknown key " + quoted(name));
      }
      auto [pos, inserted] = seen.emplace(name, key_line);
      if (!inserted)
        fail(key_line, path, "each key once",
             "a second " + quoted(name) + " (first at line " + std::to_string(pos->second) + ")");
      const int line = value.IsNull() || value.Mark().line < 0 ? key_line : lineOf(value.Mark());
      out.emplace_back(name, Value{value, line, path});
    }
    return out;
  }

  std::vector<Value> items(const Value& v, const std::string& what) const {
    if (!v.node.IsSequence()) fail(v, what);
    std::vector<Value> out;
    for (std::size_t i = 0; i < v.node.size(); ++i) {
      const YAML::Node item = v.node[i];
      const int line = item.IsNull() || item.Mark().line < 0 ? v.line : lineOf(item.Mark());
      out.push_back(Value{item, line, v.path + "[" + std::to_string(i) + "]"});
    }
    return out;
  }

  std::string name(const Value& v, const std::string& what) const {
    if (!v.node.IsScalar() || v.node.Scalar().empty()) fail(v, what);
    return v.node.Scalar();
  }

  task::AbstractProblem parse(const std::string& text) {
    task::AbstractProblem p;
    p.source = source_;
    if (text.size() > kMaxProblemBytes)
      fail(1, "", "a problem of at most " + std::to_string(kMaxProblemBytes >> 20) + " MB",
           std::to_string(text.size()) + " bytes");
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      fail(lineOf(e.mark), "", "YAML", e.msg);
    }
    const Value top{root, lineOf(root.Mark()), ""};
    const std::string top_what = "an abstract problem (a map with keys robots, targets, paths)";
    if (!root.IsMap()) fail(top, top_what);
    std::map<std::string, Value> fields;
    for (auto& [k, v] :
         entries(top, {"name", "description", "robots", "targets", "assign", "paths"}, top_what))
      fields.emplace(k, v);
    auto required = [&](const std::string& key, const std::string& what) -> const Value& {
      auto it = fields.find(key);
      if (it == fields.end()) fail(top.line, key, what, "nothing (missing key)");
      return it->second;
    };

    if (auto it = fields.find("name"); it != fields.end()) p.name = name(it->second, "a name");
    if (auto it = fields.find("description"); it != fields.end() && !it->second.node.IsScalar())
      fail(it->second, "a string");

    // Robots: which of R1, R2 exist.
    std::map<std::string, ArmId> robots;
    if (auto it = fields.find("robots"); it != fields.end()) {
      for (const Value& item : items(it->second, "a list of robots (R1, R2)")) {
        const std::string r = name(item, "a robot name (R1 or R2)");
        ArmId arm = -1;
        for (ArmId a = 0; a < kNumArms; ++a)
          if (r == armName(a)) arm = a;
        if (arm < 0) fail(item, "a robot name (R1 or R2)");
        if (!robots.emplace(r, arm).second) fail(item, "each robot once");
        p.robots.push_back(r);
      }
      if (robots.empty()) fail(it->second, "at least one robot");
    } else {
      for (ArmId a = 0; a < kNumArms; ++a) {
        robots.emplace(armName(a), a);
        p.robots.push_back(armName(a));
      }
    }
    std::string robot_list;
    for (const auto& r : p.robots) robot_list.append(robot_list.empty() ? "" : ", ").append(r);

    // Objects: the keys of paths.
    const Value& paths = required("paths", "a map object -> {robot: blocking set}");
    const auto objects = entries(paths, {}, "a map object -> {robot: blocking set}");
    std::set<std::string> keys;
    for (const auto& [n, v] : objects) {
      if (n.empty())
        fail(v.line, paths.path.empty() ? "paths" : paths.path, "an object name", "''");
      keys.insert(n);
    }
    // Objects named in a blocking set without an entry of their own: unreachable by every
    // robot (the paper's Fig. 1 lists only the nodes it explores).
    std::set<std::string> implicit;
    for (const auto& [n, v] : objects) {
      if (!v.node.IsMap()) continue;
      for (auto it = v.node.begin(); it != v.node.end(); ++it) {
        if (!it->second.IsSequence()) continue;
        for (const YAML::Node& item : it->second)
          if (item.IsScalar() && !item.Scalar().empty() && !keys.count(item.Scalar()))
            implicit.insert(item.Scalar());
      }
    }
    p.objects.assign(keys.begin(), keys.end());
    p.objects.insert(p.objects.end(), implicit.begin(), implicit.end());
    std::sort(p.objects.begin(), p.objects.end(), naturalLess);
    DUET_THROW_UNLESS(p.objects.size() <= kMaxObjects,
                      source_ + ":" + std::to_string(paths.line) +
                          ": key 'paths': expected at most " + std::to_string(kMaxObjects) +
                          " objects, got " + std::to_string(p.objects.size()));
    std::map<std::string, ObjectId> ids;
    for (std::size_t i = 0; i < p.objects.size(); ++i) {
      ids.emplace(p.objects[i], static_cast<ObjectId>(i));
      if (implicit.count(p.objects[i])) p.implicit.push_back(static_cast<ObjectId>(i));
    }
    std::string object_list;
    int listed = 0;
    for (const std::string& n : p.objects) {
      if (!keys.count(n)) continue;
      if (++listed > 12) {
        object_list.append(", ...");
        break;
      }
      object_list.append(listed > 1 ? ", " : "").append(n);
    }
    auto objectId = [&](const Value& v, const std::string& role, bool in_blocking_set) {
      const std::string n = name(v, role);
      auto it = ids.find(n);
      if (it == ids.end() || (!in_blocking_set && !keys.count(n)))
        fail(v.line, v.path, role + " listed in paths (" + object_list + ")",
             "unknown object " + quoted(n));
      return it->second;
    };

    p.paths.assign(p.objects.size(), {});
    for (const auto& [n, v] : objects) {
      const ObjectId id = ids.at(n);
      if (v.node.IsNull()) continue;  // `O9:` = no robot reaches it
      for (const auto& [robot, set] :
           entries(v, {}, "a map robot -> blocking set (e.g. {R1: [O4], R2: null})")) {
        auto r = robots.find(robot);
        if (r == robots.end())
          fail(set.line, set.path, "a robot of robots (" + robot_list + ")",
               "unknown robot " + quoted(robot));
        if (set.node.IsNull()) continue;
        ObjectSet blocking;
        for (const Value& item : items(set, "a blocking set: a list of objects, or null")) {
          const ObjectId b = objectId(item, "an object", true);
          if (b == id) fail(item, "objects other than " + quoted(n) + " itself");
          if (blocking.test(b)) fail(item, "each object once in a blocking set");
          blocking.set(b);
        }
        p.paths[id][r->second] = blocking;
      }
    }

    const Value& targets = required("targets", "a list of target objects");
    ObjectSet target_set;
    for (const Value& item : items(targets, "a list of target objects")) {
      const ObjectId t = objectId(item, "a target object", false);
      if (target_set.test(t)) fail(item, "each target once");
      target_set.set(t);
      p.targets.push_back(t);
    }
    if (p.targets.empty()) fail(targets, "at least one target");
    if (p.targets.size() > robots.size())
      fail(targets.line, targets.path,
           "at most " + std::to_string(robots.size()) + " targets (one per robot)",
           std::to_string(p.targets.size()));

    if (auto it = fields.find("assign"); it != fields.end()) {
      std::set<ArmId> used;
      for (const auto& [t, robot] : entries(it->second, {}, "a map target -> robot")) {
        auto tid = ids.find(t);
        if (tid == ids.end() || !target_set.test(tid->second))
          fail(robot.line, robot.path, "a target as key", quoted(t));
        const std::string r = name(robot, "a robot of robots (" + robot_list + ")");
        auto arm = robots.find(r);
        if (arm == robots.end()) fail(robot, "a robot of robots (" + robot_list + ")");
        if (!used.insert(arm->second).second) fail(robot, "at most one target per robot");
        p.assign[tid->second] = arm->second;
      }
    }
    return p;
  }

 private:
  std::string source_;
};

}  // namespace

AbstractProblem parseProblem(const std::string& text, const std::string& source) {
  return ProblemParser(source.empty() ? "<problem>" : source).parse(text);
}

AbstractProblem loadProblem(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw Error(path + ": expected a problem file, got no such file");
  if (!fs::is_regular_file(status))
    throw Error(path + ": expected a regular problem file, got a directory or special file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw Error(path + ": expected a readable problem file, got " + ec.message());
  if (size > kMaxProblemBytes)
    throw Error(path + ":1: expected a problem of at most " +
                std::to_string(kMaxProblemBytes >> 20) + " MB, got " + std::to_string(size) +
                " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": expected a readable problem file, got an I/O error");
  std::ostringstream text;
  text << in.rdbuf();
  return parseProblem(text.str(), path);
}

}  // namespace duet::io
