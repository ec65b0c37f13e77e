#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/planner_settings.h"

namespace hypark::python {

/// The Python name of a planner setting: its command-line flag without the
/// dashes, '-' as '_' (--budget-ms → budget_ms, --w-live-lane → w_live_lane).
std::vector<std::string> plannerSettingNames();

/// The planner settings of keyword arguments named as plannerSettingNames();
/// None leaves a setting unset (the planner's default). Refused as the
/// command line refuses the flag's value: InputError "NAME VALUE-DEFECT"
/// (settingDefect, e.g. "k must be in 1..64, got 0"); a value of the wrong
/// Python type raises InputError too, and an unknown name a TypeError that
/// lists the known ones.
PlannerSettings plannerSettingsFromPython(const pybind11::dict& settings);

/// The seed of `hypark plan --seed`: a whole number in 0..2^64-1.
std::uint64_t seedFromPython(const pybind11::object& seed);

}  // namespace hypark::python
