#include "scenario/planner_setting_fields.h"

#include <algorithm>
#include <cmath>

#include "core/number_format.h"

namespace hypark {

std::string settingDefect(const PlannerSettingRange& range, int value) {
  using K = PlannerSettingRange::Kind;
  switch (range.kind) {
    case K::WholeRange:
      if (value < range.min || value > range.max)
        return "must be in " + std::to_string(range.min) + ".." + std::to_string(range.max) + ", got " +
               std::to_string(value);
      return "";
    case K::NonNegative:
    case K::Positive:
      return settingDefect(range, static_cast<double>(value));
    case K::CostPreset:
      return "is not a cost preset name";
  }
  return "";
}

std::string settingDefect(const PlannerSettingRange& range, double value) {
  using K = PlannerSettingRange::Kind;
  if (!std::isfinite(value)) return shortestNumber(value) + " is not finite";
  switch (range.kind) {
    case K::NonNegative:
      return value < 0.0 ? "must be >= 0, got " + shortestNumber(value) : "";
    case K::Positive:
      return value <= 0.0 ? "must be > 0, got " + shortestNumber(value) : "";
    case K::WholeRange:
      if (value != std::floor(value) || value < range.min || value > range.max)
        return "must be a whole number in " + std::to_string(range.min) + ".." + std::to_string(range.max) + ", got " +
               shortestNumber(value);
      return "";
    case K::CostPreset:
      return "is not a cost preset name";
  }
  return "";
}

std::string settingDefect(const PlannerSettingRange& range, const std::string& value) {
  if (range.kind != PlannerSettingRange::Kind::CostPreset) return "\"" + value + "\" is not a number";
  const std::vector<std::string>& names = costPresetNames();
  if (std::find(names.begin(), names.end(), value) != names.end()) return "";
  return "\"" + value + "\" is not one of " + costPresetNameList();
}

}  // namespace hypark
