// duet._core: the planner settings `duet plan`'s flags set, by name, from Python.
#include <pybind11/stl.h>

#include <cmath>
#include <type_traits>
#include <variant>

#include "bindings.hpp"
#include "duet/core/error.hpp"

namespace py = pybind11;

namespace duet::python {
namespace {

const planning::SettingField& settingField(const std::string& name) {
  std::string known;
  for (const planning::SettingField& field : planning::plannerSettingFields()) {
    if (field.name == name) return field;
    known += (known.empty() ? "" : ", ") + std::string(field.name);
  }
  throw Error("settings: unknown setting '" + name + "' (known: " + known + ")");
}

/// `value` as the field's type, in its range. Python's bool is an int: refused for numbers,
/// and only bool is taken for a bool field.
template <typename T>
T settingOf(const planning::SettingField& field, const py::handle& value) {
  const std::string what = "settings: " + std::string(field.name) + " ";
  std::string got = py::repr(value).cast<std::string>();
  if (got.size() > 40) got = got.substr(0, 37) + "...";
  const bool is_bool = py::isinstance<py::bool_>(value);
  if constexpr (std::is_same_v<T, bool>) {
    DUET_THROW_UNLESS(is_bool, what + "expects True or False, got " + got);
    return value.cast<bool>();
  } else {
    const bool whole = std::is_integral_v<T>;
    const bool number = !is_bool && (py::isinstance<py::int_>(value) ||
                                     (!whole && py::isinstance<py::float_>(value)));
    const std::string range = planning::settingRange(field);
    DUET_THROW_UNLESS(number, what + "expects " + (whole ? "a whole number" : "a number") + " in " +
                                  range + ", got " + got);
    // An int past a double's range (10**400) does not convert: it is outside every range.
    double x = HUGE_VAL;
    try {
      x = value.cast<double>();
    } catch (const py::cast_error&) {
    }
    DUET_THROW_UNLESS(std::isfinite(x) && x >= field.min && x <= field.max,
                      what + "= " + got + " is outside " + range);
    return whole ? static_cast<T>(value.cast<long long>()) : static_cast<T>(x);
  }
}

py::list settingsTable() {
  py::list out;
  const planning::PlannerSettings defaults;
  for (const planning::SettingField& field : planning::plannerSettingFields()) {
    py::dict row;
    row["name"] = std::string(field.name);
    row["flag"] = planning::settingFlag(field);
    std::visit([&](auto member) { row["default"] = defaults.*member; }, field.member);
    const bool is_bool = std::holds_alternative<bool planning::PlannerSettings::*>(field.member);
    row["min"] = is_bool ? py::object(py::none()) : py::object(py::float_(field.min));
    row["max"] = is_bool ? py::object(py::none()) : py::object(py::float_(field.max));
    row["robot_key"] = field.robot_key;
    row["description"] = std::string(field.description);
    out.append(row);
  }
  return out;
}

}  // namespace

void applySettings(const py::object& overrides, planning::PlannerSettings& settings) {
  if (overrides.is_none()) return;
  DUET_THROW_UNLESS(py::isinstance<py::dict>(overrides),
                    "settings: expected a dict of setting names to values, got " +
                        py::type::of(overrides).attr("__name__").cast<std::string>());
  for (const auto& item : overrides.cast<py::dict>()) {
    const py::handle key = item.first, value = item.second;
    DUET_THROW_UNLESS(py::isinstance<py::str>(key),
                      "settings: names are strings, got " + py::repr(key).cast<std::string>());
    const planning::SettingField& field = settingField(key.cast<std::string>());
    std::visit(
        [&](auto member) {
          using T = std::remove_cvref_t<decltype(settings.*member)>;
          settings.*member = settingOf<T>(field, value);
        },
        field.member);
  }
}

void bindSettings(py::module_& m) { m.def("planner_settings", &settingsTable); }

}  // namespace duet::python
