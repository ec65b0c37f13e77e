#include "python/python_settings.h"

#include <algorithm>
#include <limits>
#include <type_traits>

#include "io/input_error.h"
#include "python/python_numbers.h"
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
  if constexpr (std::is_same_v<T, int>) {
    if (!isWholeNumber(v))
      throw InputError(name + " must be a whole number, got " + typeName(v) + " " + std::string(py::repr(v)));
    const py::int_ n(py::reinterpret_borrow<py::object>(v));
    // Out of int's range is out of every whole-number setting's range too.
    if (n < py::int_(-1000000)) return -1000000;
    if (n > py::int_(1000000)) return 1000000;
    return n.cast<int>();
  } else if constexpr (std::is_same_v<T, double>) {
    if (!isRealNumber(v))
      throw InputError(name + " must be a number, got " + typeName(v) + " " + std::string(py::repr(v)));
    return py::float_(py::reinterpret_borrow<py::object>(v));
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
  if (!isWholeNumber(seed))
    throw InputError("seed must be a whole number, got " + typeName(seed) + " " + std::string(py::repr(seed)));
  const py::int_ n(seed);
  if (n < py::int_(0) || n > py::int_(std::numeric_limits<std::uint64_t>::max()))
    throw InputError("seed must be in 0.." + std::to_string(std::numeric_limits<std::uint64_t>::max()) + ", got " +
                     std::string(py::str(seed)));
  return n.cast<std::uint64_t>();
}

}  // namespace hypark::python
