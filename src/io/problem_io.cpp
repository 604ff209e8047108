#include "duet/io/problem_io.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "duet/core/error.hpp"
#include "yaml_reader.hpp"

namespace duet::io {
namespace {

using detail::inQuotes;
using detail::Value;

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

class ProblemParser : public detail::YamlReader {
 public:
  using YamlReader::YamlReader;

  task::AbstractProblem parse(const std::string& text) {
    task::AbstractProblem p;
    p.source = source();
    const Value top = document(text, kMaxProblemBytes, "an abstract problem", "targets, paths");
    const auto fields =
        this->fields(top, {"name", "description", "robots", "targets", "assign", "paths"},
                     "an abstract problem");

    if (auto it = fields.find("name"); it != fields.end()) p.name = string(it->second, "a name");
    if (auto it = fields.find("description"); it != fields.end() && !it->second.node.IsScalar())
      fail(it->second, "a string");

    // Robots: which of R1, R2 exist.
    std::map<std::string, ArmId> robots;
    if (auto it = fields.find("robots"); it != fields.end()) {
      for (const Value& item : list(it->second, "a list of robots (R1, R2)")) {
        const std::string r = string(item, "a robot name (R1 or R2)");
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
    const Value& paths = required(fields, top, "paths", "a map object -> {robot: blocking set}");
    const auto objects = entries(paths, {}, "a map object -> {robot: blocking set}");
    std::set<std::string> keys;
    for (const auto& [n, v] : objects) {
      if (n.empty())
        fail(v.line, paths.path.empty() ? "paths" : paths.path, "an object name", "''");
      keys.insert(n);
    }
    const std::string too_many = "at most " + std::to_string(kMaxObjects) + " objects";
    if (keys.size() > kMaxObjects) fail(paths.line, "paths", too_many, std::to_string(keys.size()));
    // Objects named in a blocking set without an entry of their own: unreachable by every
    // robot (the paper's Fig. 1 lists only the nodes it explores).
    std::set<std::string> implicit;
    for (const auto& [n, v] : objects) {
      if (!v.node.IsMap()) continue;
      visit(v, v.node.size());
      for (auto it = v.node.begin(); it != v.node.end(); ++it) {
        const YAML::Node set = it->second;  // a copy: `it->` returns a temporary
        if (!set.IsSequence()) continue;
        visit(v, set.size());
        for (const YAML::Node& item : set)
          if (item.IsScalar() && !item.Scalar().empty() && !keys.count(item.Scalar()))
            implicit.insert(item.Scalar());
      }
    }
    if (keys.size() + implicit.size() > kMaxObjects)
      fail(paths.line, "paths", too_many, std::to_string(keys.size() + implicit.size()));
    p.objects.assign(keys.begin(), keys.end());
    p.objects.insert(p.objects.end(), implicit.begin(), implicit.end());
    std::sort(p.objects.begin(), p.objects.end(), naturalLess);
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
      const std::string n = string(v, role);
      auto it = ids.find(n);
      if (it == ids.end() || (!in_blocking_set && !keys.count(n)))
        fail(v.line, v.path, role + " listed in paths (" + object_list + ")",
             "unknown object " + inQuotes(n));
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
               "unknown robot " + inQuotes(robot));
        if (set.node.IsNull()) continue;
        ObjectSet blocking;
        for (const Value& item : list(set, "a blocking set: a list of objects, or null")) {
          const ObjectId b = objectId(item, "an object", true);
          if (b == id) fail(item, "objects other than " + inQuotes(n) + " itself");
          if (blocking.test(b)) fail(item, "each object once in a blocking set");
          blocking.set(b);
        }
        p.paths[id][r->second] = blocking;
      }
    }

    const Value& targets = required(fields, top, "targets", "a list of target objects");
    ObjectSet target_set;
    for (const Value& item : list(targets, "a list of target objects")) {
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
          fail(robot.line, robot.path, "a target as key", inQuotes(t));
        const std::string r = string(robot, "a robot of robots (" + robot_list + ")");
        auto arm = robots.find(r);
        if (arm == robots.end()) fail(robot, "a robot of robots (" + robot_list + ")");
        if (!used.insert(arm->second).second) fail(robot, "at most one target per robot");
        p.assign[tid->second] = arm->second;
      }
    }
    return p;
  }
};

}  // namespace

AbstractProblem parseProblem(const std::string& text, const std::string& source) {
  return ProblemParser(source.empty() ? "<problem>" : source).parse(text);
}

AbstractProblem loadProblem(const std::string& path) {
  return parseProblem(detail::readTextFile(path, kMaxProblemBytes, "a problem file"), path);
}

}  // namespace duet::io
