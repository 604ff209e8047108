#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "duet/io/world.hpp"

namespace duet::python {

/// A loaded scene as Python holds it: the World and the lock that lets one run at a time use its
/// collision world (Python threads may share a Scene; different Scenes plan in parallel).
struct PyScene {
  std::unique_ptr<World> world;
  std::mutex mutex;
};
using ScenePtr = std::shared_ptr<PyScene>;
using RobotPtr = std::shared_ptr<robot::RobotModel>;

/// A planning run and the scene it belongs to.
struct PyPlan {
  ScenePtr scene;
  PlanRun run;
  /// The plan JSON exactly as `duet plan --json` writes it.
  std::string json() const;
};

/// "R1"/"R2" or 0/1. @throws duet::Error otherwise.
ArmId armIndex(const pybind11::object& arm);
/// The removable object named `name`. @throws duet::Error naming it when there is none.
ObjectId objectIndex(const scene::Scene& scene, const std::string& name);
/// Sets the planner settings named in `overrides` (None, or a dict of plannerSettingFields()
/// names to values), each checked against its type and range as `duet plan`'s flags are.
/// @throws duet::Error naming the setting.
void applySettings(const pybind11::object& overrides, planning::PlannerSettings& settings);
/// rows x cols array of the rows' first `cols` values.
pybind11::array_t<double> matrix(const std::vector<JointVector>& rows, Eigen::Index cols);

/// The parts of duet._core defined outside module.cpp.
void bindRobot(pybind11::module_& m);
void bindMotionPlanner(pybind11::module_& m);
void bindSettings(pybind11::module_& m);

}  // namespace duet::python
