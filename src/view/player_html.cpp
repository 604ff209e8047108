#include "duet/view/player_html.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "duet/core/error.hpp"
#include "duet/io/graph_dot.hpp"
#include "duet/io/paths.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::view {
namespace {

using nlohmann::json;

constexpr const char* kDebianThree = "/usr/share/javascript/three/three.min.js";

double round6(double v) {
  const double out = std::round(v * 1e6) / 1e6;
  return out == 0.0 ? 0.0 : out;
}

json pose(const Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  const Eigen::Vector3d t = p.translation();
  return {round6(t.x()), round6(t.y()), round6(t.z()), round6(q.x()),
          round6(q.y()), round6(q.z()), round6(q.w())};
}

json vector(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) out.push_back(round6(v[k]));
  return out;
}

json shape(const Shape& s) {
  static const char* kNames[] = {"box", "cylinder", "capsule", "sphere", "hull"};
  json out = {{"type", kNames[static_cast<int>(s.type)]}, {"dims", vector(s.dims)}};
  if (s.type == ShapeType::Hull) {
    json v = json::array(), t = json::array();
    for (const auto& p : s.hull->vertices)
      for (int k = 0; k < 3; ++k) v.push_back(p[k]);
    for (const auto& tri : s.hull->triangles)
      for (int k : tri) t.push_back(k);
    out["vertices"] = std::move(v);
    out["triangles"] = std::move(t);
  }
  return out;
}

json object(const scene::Object& o) {
  return {{"id", o.id}, {"shape", shape(o.shape)}, {"pose", pose(o.pose)}};
}

const char* preshapeName(robot::HandPreshape preshape) {
  switch (preshape) {
    case robot::HandPreshape::Open:
      return "open";
    case robot::HandPreshape::Closed:
      return "closed";
    case robot::HandPreshape::Any:
      break;
  }
  return "always";
}

json arm(const robot::RobotModel& robot, ArmId a) {
  const robot::ArmModel& m = robot.arms[a];
  json joints = json::array(), links = json::array(), bodies = json::array();
  for (const auto& j : m.joints)
    joints.push_back({{"name", j.name}, {"origin", pose(j.origin)}, {"axis", vector(j.axis)}});
  for (const auto& l : m.links)
    links.push_back({{"name", l.name}, {"joint", l.joint}, {"offset", pose(l.offset)}});
  for (const auto& b : m.bodies)
    bodies.push_back({{"link", b.link},
                      {"shape", shape(b.shape)},
                      {"origin", pose(b.origin)},
                      {"show", preshapeName(b.preshape)}});
  return {{"name", m.name},
          {"base", pose(m.base_pose)},
          {"joints", std::move(joints)},
          {"links", std::move(links)},
          {"bodies", std::move(bodies)},
          {"tip", m.tip},
          {"tip_to_tcp", pose(m.tip_to_tcp)},
          {"home", vector(m.home)},
          {"drop", vector(m.drop)},
          {"drop_tcp", pose(robot::tcpPose(m, m.drop))}};
}

json planData(const ViewPlan& plan) {
  json steps = json::array(), actions = json::array();
  for (const auto& s : plan.steps) {
    json acts = json::array();
    for (int idx : s.action)
      if (idx >= 0) acts.push_back(idx);
    steps.push_back({{"start_t", s.start_t},
                     {"duration", s.duration},
                     {"label", s.label},
                     {"actions", std::move(acts)}});
  }
  for (const auto& a : plan.actions) {
    json q = json::array();
    for (const auto& v : a.q)
      for (Eigen::Index k = 0; k < v.size(); ++k) q.push_back(v[k]);
    actions.push_back({{"arm", a.arm},
                       {"object", a.object},
                       {"remove", a.remove},
                       {"step", a.step},
                       {"blocking_set", a.blocking_set},
                       {"t", a.t},
                       {"q", std::move(q)},
                       {"grasp_t", a.grasp_t},
                       {"release_t", a.release_t ? json(*a.release_t) : json(nullptr)},
                       {"close_t", a.close_t},
                       {"open_t", a.open_t ? json(*a.open_t) : json(nullptr)},
                       {"place_pose", a.place_pose ? pose(*a.place_pose) : json(nullptr)}});
  }
  return {
      {"makespan", plan.makespan}, {"steps", std::move(steps)}, {"actions", std::move(actions)}};
}

std::string readFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  DUET_THROW_UNLESS(in, path + ": cannot read the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void replaceOnce(std::string& text, const std::string& marker, const std::string& value) {
  const auto at = text.find(marker);
  DUET_THROW_UNLESS(at != std::string::npos, "playerHtml: the page template lacks " + marker);
  text.replace(at, marker.size(), value);
}

/// `</` inside a <script> element would end it: JSON allows `<\/` for it.
std::string scriptSafe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') out += '\\';
  }
  return out;
}

/// The drawing from its <svg> element on (no XML prolog or DOCTYPE inside the page).
std::string inlineSvg(const std::string& svg) {
  const auto at = svg.find("<svg");
  return at == std::string::npos ? std::string() : svg.substr(at);
}

}  // namespace

json playerData(const robot::RobotModel& robot, const scene::Scene& scene, const ViewPlan* plan) {
  json cell = json::array(), fixed = json::array(), objects = json::array();
  for (const auto& b : robot.cell_bodies)
    cell.push_back({{"name", b.name}, {"shape", shape(b.shape)}, {"pose", pose(b.origin)}});
  for (const auto& o : scene.fixed) fixed.push_back(object(o));
  const std::vector<std::string> roles = objectRoles(plan, scene);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    json o = object(scene.objects[i]);
    o["role"] = roles[i];
    objects.push_back(std::move(o));
  }
  const robot::Table& t = robot.table;
  return {{"name", scene.name},
          {"robot", robot.name},
          {"table",
           {{"x_min", t.x_min},
            {"x_max", t.x_max},
            {"y_min", t.y_min},
            {"y_max", t.y_max},
            {"thickness", t.thickness}}},
          {"cell", std::move(cell)},
          {"fixed", std::move(fixed)},
          {"objects", std::move(objects)},
          {"arms", {arm(robot, 0), arm(robot, 1)}},
          {"plan", plan ? planData(*plan) : json(nullptr)}};
}

std::string playerHtml(const robot::RobotModel& robot, const scene::Scene& scene,
                       const ViewPlan* plan, const std::string& graph_svg) {
  const char* env = std::getenv("DUET_THREE_JS");
  const std::string three_path = env && *env ? env : kDebianThree;
  const std::string three = readFile(three_path, "three.js library (install libjs-three)");
  std::string page = readFile(io::resolveDataPath("viewer/player.html"), "player page template");
  replaceOnce(page, "/*DUET_STYLE*/", readFile(io::resolveDataPath("viewer/player.css"), "style"));
  replaceOnce(page, "DUET_THREE_LICENSE",
              readFile(io::resolveDataPath("viewer/three-LICENSE.txt"), "three.js licence"));
  replaceOnce(page, "/*DUET_THREE*/", scriptSafe(three));
  json data = playerData(robot, scene, plan);
  data["graph_svg"] = inlineSvg(graph_svg);
  replaceOnce(page, "DUET_DATA", scriptSafe(data.dump()));
  replaceOnce(page, "/*DUET_PLAYER*/",
              scriptSafe(readFile(io::resolveDataPath("viewer/player.js"), "player script")));
  return page;
}

std::string taskGraphSvg(const task::Plan& plan, const std::vector<std::string>& names) {
  const auto dir = std::filesystem::temp_directory_path();
  std::string pattern = (dir / "duet-graph-svg-XXXXXX").string();
  const int fd = ::mkstemp(pattern.data());
  DUET_THROW_UNLESS(fd >= 0, "taskGraphSvg: cannot create a temporary file");
  ::close(fd);
  struct Remove {
    std::string path;
    ~Remove() { std::remove(path.c_str()); }
  } guard{pattern};
  io::renderSvg(io::taskGraphToDot(plan, names), pattern);
  return readFile(pattern, "task graph drawing");
}

}  // namespace duet::view
