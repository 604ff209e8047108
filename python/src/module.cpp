// The compiled part of the Python package `duet` (duet._core); python/duet/__init__.py is the
// public face. Planning, loading and validation release the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mutex>

#include "bindings.hpp"
#include "duet/core/error.hpp"
#include "duet/io/joint_trajectory.hpp"
#include "duet/io/paths.hpp"
#include "duet/io/plan_json.hpp"
#include "duet/io/robot_io.hpp"
#include "duet/io/scene_generator.hpp"
#include "duet/io/scene_io.hpp"
#include "duet/planning/planner_factory.hpp"
#include "duet/robot/kinematics.hpp"
#include "duet/validate/validator.hpp"

namespace py = pybind11;

namespace duet::python {

ArmId armIndex(const py::object& arm) {
  if (py::isinstance<py::str>(arm)) {
    const auto name = arm.cast<std::string>();
    if (name == "R1") return 0;
    if (name == "R2") return 1;
    throw Error("arm: expected R1 or R2, got '" + name + "'");
  }
  const int index = arm.cast<int>();
  DUET_THROW_UNLESS(index >= 0 && index < kNumArms,
                    "arm: expected 0 or 1, got " + std::to_string(index));
  return index;
}

ObjectId objectIndex(const scene::Scene& scene, const std::string& name) {
  const ObjectId id = scene.objectIndex(name);
  DUET_THROW_UNLESS(id >= 0,
                    "object '" + name + "': not a removable object of scene '" + scene.name + "'");
  return id;
}

py::array_t<double> matrix(const std::vector<JointVector>& rows, Eigen::Index cols) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(cols)});
  auto m = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (Eigen::Index k = 0; k < cols; ++k) m(static_cast<py::ssize_t>(i), k) = rows[i][k];
  return out;
}

std::string PyPlan::json() const {
  io::PlanJsonOptions options;
  options.include_wall_times = false;  // as `duet plan --json`: the same bytes every run
  const auto& world = *scene->world;
  return io::planToJson(run.plan, run.timed ? &*run.timed : nullptr, world.objectNames(),
                        &world.robot, options)
             .dump(2) +
         "\n";
}

namespace {

ScenePtr loadScene(const std::string& path_or_text, bool is_text, const std::string& source) {
  auto scene = std::make_shared<PyScene>();
  py::gil_scoped_release release;
  scene->world =
      is_text ? loadWorld(io::parseScene(path_or_text, source)) : loadWorld(path_or_text);
  return scene;
}

std::shared_ptr<PyPlan> plan(const ScenePtr& scene, const std::string& planner,
                             std::optional<std::uint64_t> seed, bool optimal,
                             std::optional<long long> budget, const py::object& overrides,
                             const std::string& objective,
                             const std::optional<std::string>& dispose) {
  DUET_THROW_UNLESS(
      !budget || (*budget >= 1 && *budget <= 1'000'000),
      "budget: expected a whole number in [1, 1000000], got " + std::to_string(budget.value_or(0)));
  std::optional<int> vertices;
  if (budget) vertices = static_cast<int>(*budget);
  const PlanOptions options{planning::parsePlannerKind(planner),
                            seed,
                            optimal,
                            vertices,
                            parseObjective(objective),
                            dispose ? std::optional(scene::parseDispose(*dispose)) : std::nullopt};
  Settings settings = scene->world->settings(options);
  applySettings(overrides, settings.planner);
  auto out = std::make_shared<PyPlan>();
  out->scene = scene;
  py::gil_scoped_release release;
  std::lock_guard<std::mutex> lock(scene->mutex);
  out->run = planWorld(*scene->world, settings);
  return out;
}

py::tuple trajectory(const PyPlan& plan, const py::object& arm_name) {
  const ArmId arm = armIndex(arm_name);
  const auto& robot = plan.scene->world->robot;
  const auto dof = static_cast<Eigen::Index>(robot.arms[arm].dof());
  io::JointTrajectory trajectory;
  if (plan.run.timed) {
    trajectory = io::armTrajectory(*plan.run.timed, robot, arm);
  } else {
    trajectory.points.push_back({0.0, {}, {}, {}});
    const auto& home = robot.arms[arm].home;
    trajectory.points.back().positions.assign(home.data(), home.data() + home.size());
    trajectory.points.back().velocities.assign(static_cast<std::size_t>(dof), 0.0);
  }
  const auto n = static_cast<py::ssize_t>(trajectory.points.size());
  py::array_t<double> t(n), q({n, static_cast<py::ssize_t>(dof)}),
      qd({n, static_cast<py::ssize_t>(dof)});
  auto tm = t.mutable_unchecked<1>();
  auto qm = q.mutable_unchecked<2>();
  auto qdm = qd.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& p = trajectory.points[static_cast<std::size_t>(i)];
    tm(i) = p.time_from_start;
    for (Eigen::Index k = 0; k < dof; ++k) {
      qm(i, k) = p.positions[static_cast<std::size_t>(k)];
      qdm(i, k) = p.velocities[static_cast<std::size_t>(k)];
    }
  }
  return py::make_tuple(t, q, qd);
}

std::string rosTrajectories(const PyPlan& plan, int decimals) {
  DUET_THROW_UNLESS(plan.run.timed, "ros_trajectories: the plan is not solved");
  return io::jointTrajectoriesToJson(*plan.run.timed, plan.scene->world->robot, decimals).dump(2) +
         "\n";
}

validate::ValidationResult validateText(const ScenePtr& scene, const std::string& plan_json) {
  py::gil_scoped_release release;
  const validate::ReplayPlan replay = validate::parsePlanJson(plan_json, "<plan>");
  return validate::validatePlan(scene->world->robot, scene->world->scene, replay);
}

std::string generateYaml(int objects, std::uint64_t seed, const std::string& layout,
                         const std::string& robot) {
  io::GeneratorSettings settings;
  settings.num_objects = objects;
  settings.seed = seed;
  settings.layout = io::parseLayout(layout);
  settings.robot = robot;
  return io::writeScene(io::generateScene(settings));
}

py::dict forwardKinematics(const RobotPtr& robot, const py::object& arm_name,
                           const std::vector<double>& q) {
  const robot::ArmModel& arm = robot->arms[armIndex(arm_name)];
  DUET_THROW_UNLESS(static_cast<int>(q.size()) == arm.dof(),
                    "forward_kinematics: " + arm.name + ": expected " + std::to_string(arm.dof()) +
                        " joint values, got " + std::to_string(q.size()));
  std::vector<Pose> poses(arm.links.size());
  robot::forwardKinematics(arm, q.data(), poses.data());
  py::dict out;
  auto add = [&out](const std::string& name, const Pose& pose) {
    py::array_t<double> m({4, 4});
    auto a = m.mutable_unchecked<2>();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) a(r, c) = pose.matrix()(r, c);
    out[py::str(name)] = m;
  };
  for (std::size_t l = 0; l < arm.links.size(); ++l) add(arm.links[l].name, poses[l]);
  add("tcp", robot::tcpPose(arm, q.data()));
  return out;
}

}  // namespace

py::object yamlToPython(const std::string& text);

}  // namespace duet::python

PYBIND11_MODULE(_core, m) {
  using namespace duet;
  using namespace duet::python;
  m.doc() = "Duet's C++ library (use the package duet, not this module)";
  py::register_exception<Error>(m, "Error");

  bindRobot(m);

  py::class_<PyScene, ScenePtr>(m, "Scene")
      .def_property_readonly("name", [](const PyScene& s) { return s.world->scene.name; })
      .def_property_readonly("source", [](const PyScene& s) { return s.world->scene.source; })
      .def_property_readonly("seed", [](const PyScene& s) { return s.world->scene.seed; })
      .def_property_readonly("objects", [](const PyScene& s) { return s.world->objectNames(); })
      .def_property_readonly("targets",
                             [](const PyScene& s) {
                               std::vector<std::string> out;
                               for (ObjectId t : s.world->scene.targets)
                                 out.push_back(s.world->scene.objects.at(t).id);
                               return out;
                             })
      .def_property_readonly("robot",
                             [](const ScenePtr& s) {
                               return RobotPtr(s, &s->world->robot);  // shares the scene's life
                             })
      .def("yaml", [](const PyScene& s) { return io::writeScene(s.world->scene); })
      .def("__repr__", [](const PyScene& s) {
        return "<duet.Scene '" + s.world->scene.name +
               "': " + std::to_string(s.world->scene.objects.size()) + " objects>";
      });

  py::class_<PyPlan, std::shared_ptr<PyPlan>>(m, "Plan", py::dynamic_attr())
      .def_property_readonly("status",
                             [](const PyPlan& p) {
                               return p.run.plan.status == task::PlanStatus::Solved ? "solved"
                                                                                    : "no_solution";
                             })
      .def_property_readonly("reason", [](const PyPlan& p) { return p.run.plan.reason; })
      .def_property_readonly("proven", [](const PyPlan& p) { return p.run.plan.proven; })
      .def_property_readonly("search", [](const PyPlan& p) { return p.run.plan.search; })
      .def_property_readonly("makespan",
                             [](const PyPlan& p) -> std::optional<double> {
                               if (!p.run.timed) return std::nullopt;
                               return p.run.timed->makespan;
                             })
      .def_property_readonly("removals", [](const PyPlan& p) { return p.run.plan.removals(); })
      .def_property_readonly("planning_time_s",
                             [](const PyPlan& p) { return p.run.plan.planning_time_s; })
      .def_property_readonly("wall_time_s", [](const PyPlan& p) { return p.run.wall_time_s; })
      .def_property_readonly("scene", [](const PyPlan& p) { return p.scene; })
      .def("to_json", &PyPlan::json)
      .def("trajectory", &trajectory, py::arg("arm"))
      .def("_ros_trajectories", &rosTrajectories, py::arg("decimals") = 6);

  py::class_<validate::ValidationResult>(m, "Validation")
      .def_readonly("valid", &validate::ValidationResult::valid)
      .def_readonly("first_violation", &validate::ValidationResult::first_violation)
      .def_readonly("violation_t", &validate::ValidationResult::violation_t)
      .def_readonly("samples_checked", &validate::ValidationResult::samples_checked)
      .def_readonly("pair_checks", &validate::ValidationResult::pair_checks)
      .def_readonly("duration", &validate::ValidationResult::duration)
      .def_readonly("note", &validate::ValidationResult::note)
      .def("summary", &validate::ValidationResult::summary)
      .def("__bool__", [](const validate::ValidationResult& r) { return r.valid; })
      .def("__repr__", [](const validate::ValidationResult& r) {
        return std::string("<duet.Validation ") +
               (r.valid ? "valid: " + r.summary() : "invalid: " + r.first_violation) + ">";
      });

  bindMotionPlanner(m);
  bindSettings(m);

  m.def("load_scene_file", [](const std::string& path) { return loadScene(path, false, ""); });
  m.def("load_scene_text", [](const std::string& text, const std::string& source) {
    return loadScene(text, true, source);
  });
  m.def("plan", &plan, py::arg("scene"), py::arg("planner") = "mcr", py::arg("seed") = py::none(),
        py::arg("optimal") = false, py::arg("budget") = py::none(),
        py::arg("settings") = py::none(), py::arg("objective") = "removals",
        py::arg("dispose") = py::none());
  m.def("validate_text", &validateText);
  m.def("generate_yaml", &generateYaml, py::arg("objects"), py::arg("seed"),
        py::arg("layout") = "dense", py::arg("robot") = "dual_ur5");
  m.def("yaml_to_python", &yamlToPython);
  m.def("forward_kinematics", &forwardKinematics);
  m.def("data_directory", &io::dataDirectory);
}
