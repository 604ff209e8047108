#include "duet/view/scene_svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "duet/core/error.hpp"
#include "duet/robot/kinematics.hpp"

namespace duet::view {
namespace {

using Point = Eigen::Vector2d;

/// One outline to draw: a polygon, or a circle when `radius` > 0.
struct Outline {
  double depth = 0.0;  ///< along the viewing direction towards the viewer: larger is nearer
  std::vector<Point> polygon;
  Point centre = Point::Zero();
  double radius = 0.0;
  std::string fill, stroke, id, label;
};

class Projector {
 public:
  explicit Projector(Projection p) : p_(p) {}
  Point operator()(const Eigen::Vector3d& w) const {
    return p_ == Projection::Top ? Point(-w.y(), w.x()) : Point(w.y(), w.z());
  }
  /// Unit vector from the scene towards the viewer.
  Eigen::Vector3d towardsViewer() const {
    return p_ == Projection::Top ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  }

 private:
  Projection p_;
};

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Andrew's monotone chain, counter-clockwise, without repeated or collinear points.
std::vector<Point> convexHull(std::vector<Point> pts) {
  std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (pts.size() < 3) return pts;
  std::vector<Point> hull(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 1e-12) --k;
    hull[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], pts[i]) <= 1e-12) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  return hull;
}

/// Points whose projections' hull is the outline of a disc of radius r, centre c, normal n.
void discPoints(const Eigen::Vector3d& c, const Eigen::Vector3d& n, double r,
                std::vector<Eigen::Vector3d>& out) {
  const Eigen::Vector3d a = n.unitOrthogonal(), b = n.cross(a);
  constexpr int kSides = 48;
  for (int i = 0; i < kSides; ++i) {
    const double angle = 2.0 * M_PI * i / kSides;
    out.push_back(c + r * (std::cos(angle) * a + std::sin(angle) * b));
  }
}

Outline outline(const Shape& shape, const Pose& pose, const Projector& project) {
  Outline o;
  const Eigen::Vector3d c = pose.translation();
  o.depth = c.dot(project.towardsViewer());
  o.centre = project(c);
  const Eigen::Vector3d axis = pose.linear().col(2);
  const bool end_on = std::abs(axis.dot(project.towardsViewer())) > 1.0 - 1e-9;
  const Eigen::Vector3d& d = shape.dims;
  std::vector<Eigen::Vector3d> pts;
  switch (shape.type) {
    case ShapeType::Hull:
      for (const auto& v : shape.hull->vertices) pts.push_back(pose * v);
      break;
    case ShapeType::Box:
      for (int i = 0; i < 8; ++i)
        pts.push_back(pose * Eigen::Vector3d((i & 1 ? 0.5 : -0.5) * d.x(),
                                             (i & 2 ? 0.5 : -0.5) * d.y(),
                                             (i & 4 ? 0.5 : -0.5) * d.z()));
      break;
    case ShapeType::Sphere:
      o.radius = d.x();
      return o;
    case ShapeType::Cylinder:
      if (end_on) {
        o.radius = d.x();
        return o;
      }
      discPoints(c + 0.5 * d.y() * axis, axis, d.x(), pts);
      discPoints(c - 0.5 * d.y() * axis, axis, d.x(), pts);
      break;
    case ShapeType::Capsule:
      if (end_on) {
        o.radius = d.x();
        return o;
      }
      discPoints(c + 0.5 * d.y() * axis, project.towardsViewer(), d.x(), pts);
      discPoints(c - 0.5 * d.y() * axis, project.towardsViewer(), d.x(), pts);
      break;
  }
  std::vector<Point> flat;
  for (const auto& p : pts) flat.push_back(project(p));
  o.polygon = convexHull(std::move(flat));
  return o;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

const char* roleColour(const std::string& role) {
  if (role == "target") return "#43a047";
  if (role == "R1") return "#1e88e5";
  if (role == "R2") return "#fb8c00";
  return "#b0b0b0";
}

constexpr std::array<const char*, kNumArms> kArmColours{"#7986cb", "#e57373"};

void write(std::ostringstream& svg, const Outline& o) {
  const std::string id = o.id.empty() ? "" : " id=\"" + o.id + "\"";
  const std::string paint = " fill=\"" + o.fill + "\" stroke=\"" + o.stroke + "\"" +
                            (o.fill == "none" ? " stroke-dasharray=\"0.008 0.004\"" : "");
  if (o.radius > 0.0) {
    svg << "<circle" << id << " cx=\"" << num(o.centre.x()) << "\" cy=\"" << num(-o.centre.y())
        << "\" r=\"" << num(o.radius) << "\"" << paint << "/>\n";
  } else {
    svg << "<polygon" << id << " points=\"";
    for (std::size_t i = 0; i < o.polygon.size(); ++i)
      svg << (i ? " " : "") << num(o.polygon[i].x()) << "," << num(-o.polygon[i].y());
    svg << "\"" << paint << "/>\n";
  }
  if (!o.label.empty())
    svg << "<text x=\"" << num(o.centre.x()) << "\" y=\"" << num(-o.centre.y() + 0.006)
        << "\" class=\"label\">" << o.label << "</text>\n";
}

}  // namespace

Projection parseProjection(const std::string& name) {
  if (name == "top") return Projection::Top;
  if (name == "front") return Projection::Front;
  throw Error("--view: expected top or front, got " + name);
}

std::string renderSceneSvg(const robot::RobotModel& robot, const scene::Scene& scene,
                           const ViewPlan* plan, const SvgSettings& settings) {
  const Projector project(settings.projection);
  std::vector<Outline> outlines;
  for (const auto& b : robot.cell_bodies) {
    Outline o = outline(b.shape, b.origin, project);
    o.fill = "#efebe9";
    o.stroke = "#8d6e63";
    outlines.push_back(std::move(o));
  }
  for (const auto& f : scene.fixed) {
    Outline o = outline(f.shape, f.pose, project);
    o.fill = "#546e7a";
    o.stroke = "#263238";
    o.label = f.id;
    outlines.push_back(std::move(o));
  }
  const std::vector<std::string> roles = objectRoles(plan, scene);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& object = scene.objects[i];
    ObjectState state;
    state.pose = object.pose;
    if (plan) state = objectAt(*plan, robot, scene, static_cast<ObjectId>(i), settings.t);
    if (!state.visible) continue;
    Outline o = outline(object.shape, state.pose, project);
    o.fill = roleColour(roles[i]);
    o.stroke = "#333333";
    o.id = "object-" + object.id;
    o.label = object.id;
    outlines.push_back(std::move(o));
  }
  // A relocated object where it ends, outlined, and a line from where it stood.
  std::vector<std::pair<std::string, std::array<Point, 2>>> moves;
  if (plan)
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const ViewAction* last = nullptr;
      for (const auto& a : plan->actions)
        if (a.object == static_cast<ObjectId>(i) && a.place_pose &&
            (!last || a.grasp_t >= last->grasp_t))
          last = &a;
      if (!last) continue;
      const auto& object = scene.objects[i];
      Outline o = outline(object.shape, *last->place_pose, project);
      o.fill = "none";
      o.stroke = roleColour(roles[i]);
      o.id = "place-" + object.id;
      outlines.push_back(std::move(o));
      moves.push_back(
          {object.id,
           {project(object.pose.translation()), project(last->place_pose->translation())}});
    }
  for (int a = 0; a < kNumArms; ++a) {
    const robot::ArmModel& arm = robot.arms[a];
    const JointVector q = plan ? jointsAt(*plan, robot, a, settings.t) : arm.home;
    const robot::HandPreshape hidden = plan && handClosed(*plan, a, settings.t)
                                           ? robot::HandPreshape::Open
                                           : robot::HandPreshape::Closed;
    std::vector<Pose> links(arm.links.size());
    robot::forwardKinematics(arm, q.data(), links.data());
    for (const auto& body : arm.bodies) {
      if (body.preshape == hidden) continue;
      const Pose pose =
          body.link >= 0 ? links[static_cast<std::size_t>(body.link)] * body.origin : body.origin;
      Outline o = outline(body.shape, pose, project);
      o.fill = kArmColours[a];
      o.stroke = "#37474f";
      outlines.push_back(std::move(o));
    }
  }
  std::stable_sort(outlines.begin(), outlines.end(),
                   [](const Outline& a, const Outline& b) { return a.depth < b.depth; });

  double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min;
  double v_min = u_min, v_max = -u_min;
  auto grow = [&](const Point& p, double r) {
    u_min = std::min(u_min, p.x() - r), u_max = std::max(u_max, p.x() + r);
    v_min = std::min(v_min, p.y() - r), v_max = std::max(v_max, p.y() + r);
  };
  for (const auto& o : outlines) {
    grow(o.centre, o.radius);
    for (const auto& p : o.polygon) grow(p, 0.0);
  }
  // The drop markers (a 3 cm circle, its label above it) may lie beside the table.
  std::array<Point, kNumArms> drops;
  for (int a = 0; a < kNumArms; ++a) {
    drops[a] = project(robot::tcpPose(robot.arms[a], robot.arms[a].drop).translation());
    grow(drops[a], 0.03);
    grow(drops[a] + Point(0.0, 0.06), 0.0);
  }
  const double margin = 0.05;
  const double width = u_max - u_min + 2 * margin, height = v_max - v_min + 2 * margin;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" << num(u_min - margin) << " "
      << num(-v_max - margin) << " " << num(width) << " " << num(height) << "\" width=\""
      << std::lround(width * settings.pixels_per_m) << "\" height=\""
      << std::lround(height * settings.pixels_per_m) << "\" stroke-width=\"0.002\">\n"
      << "<style>.label{font:0.022px Helvetica,Arial,sans-serif;text-anchor:middle}</style>\n";
  svg << "<title>" << scene.name << " at t = " << num(settings.t) << " s, "
      << (settings.projection == Projection::Top ? "top" : "front") << " view</title>\n";
  for (const auto& o : outlines) write(svg, o);
  for (const auto& [id, ends] : moves)
    svg << "<line id=\"move-" << id << "\" x1=\"" << num(ends[0].x()) << "\" y1=\""
        << num(-ends[0].y()) << "\" x2=\"" << num(ends[1].x()) << "\" y2=\"" << num(-ends[1].y())
        << "\" stroke=\"#333333\" stroke-dasharray=\"0.006 0.004\"/>\n";
  for (int a = 0; a < kNumArms; ++a) {
    const Point& p = drops[a];
    svg << "<circle cx=\"" << num(p.x()) << "\" cy=\"" << num(-p.y())
        << "\" r=\"0.03\" fill=\"none\" stroke=\"" << kArmColours[a]
        << "\" stroke-dasharray=\"0.01 0.006\"/>\n<text x=\"" << num(p.x()) << "\" y=\""
        << num(-p.y() - 0.036) << "\" class=\"label\">" << robot.arms[a].name << " drop</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace duet::view
