#include "python/python_settings.h"

#include <algorithm>
#include <limits>
#include <type_traits>

#include "io/input_error.h"
#include "scenario/planner_setting_fields.h"

namespace py = pybind11;

namespace hypark::python {

namespace {

std::string pythonName(std::string_view flag) {
  std::string name(flag.substr(flag.find_first_not_of('-')));
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

std::string typeName(const py::handle& v) { return py::str(py::type::of(v).attr("__name__")); }

template <typename T>
T settingValue(const py::handle& v, const std::string& name) {
  // bool is an int to Python; k=True is a mistake, not 1.
  const bool is_bool = py::isinstance<py::bool_>(v);
  if constexpr (std::is_same_v<T, int>) {
    if (is_bool || !py::isinstance<py::int_>(v))
      throw InputError(name + " must be a whole number, got " + typeName(v) + " " + std::string(py::repr(v)));
    const long long n = v.cast<long long>();
    // Out of int's range is out of every whole-number setting's range too.
    return static_cast<int>(std::clamp<long long>(n, -1000000, 1000000));
  } else if constexpr (std::is_same_v<T, double>) {
    if (is_bool || !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)))
      throw InputError(name + " must be a number, got " + typeName(v) + " " + std::string(py::repr(v)));
    return v.cast<double>();
  } else {
    if (!py::isinstance<py::str>(v))
      throw InputError(name + " must be a string, got " + typeName(v) + " " + std::string(py::repr(v)));
    return v.cast<std::string>();
  }
}

}  // namespace

std::vector<std::string> plannerSettingNames() {
  std::vector<std::string> names;
  forEachPlannerSetting([&](const auto& field) { names.push_back(pythonName(field.flag)); });
  return names;
}

PlannerSettings plannerSettingsFromPython(const py::dict& settings) {
  PlannerSettings s;
  const std::vector<std::string> known = plannerSettingNames();
  for (const auto& [key, value] : settings) {
    const std::string name = py::str(key);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const std::string& n : known) list += (list.empty() ? "" : ", ") + n;
      throw py::type_error("unknown planner setting '" + name + "' (settings: seed, " + list + ")");
    }
  }
  forEachPlannerSetting([&](const auto& field) {
    const std::string name = pythonName(field.flag);
    if (!settings.contains(name) || settings[name.c_str()].is_none()) return;
    using T = typename std::remove_cvref_t<decltype(*(s.*field.member))>;
    const T value = settingValue<T>(settings[name.c_str()], name);
    // The command line checks these ranges in its flag parser; the weights
    // (NonNegative) are left to hybridConfigFrom there, and are here too.
    if (field.range.kind != PlannerSettingRange::Kind::NonNegative)
      if (const std::string d = settingDefect(field.range, value); !d.empty()) throw InputError(name + " " + d);
    s.*field.member = value;
  });
  return s;
}

std::uint64_t seedFromPython(const py::object& seed) {
  if (py::isinstance<py::bool_>(seed) || !py::isinstance<py::int_>(seed))
    throw InputError("seed must be a whole number, got " + typeName(seed) + " " + std::string(py::repr(seed)));
  const py::int_ n = seed.cast<py::int_>();
  if (n < py::int_(0) || n > py::int_(std::numeric_limits<std::uint64_t>::max()))
    throw InputError("seed must be in 0.." + std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got " +
                     std::string(py::str(seed)));
  return seed.cast<std::uint64_t>();
}

}  // namespace hypark::python
