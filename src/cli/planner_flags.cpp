#include "cli/planner_flags.h"

#include <type_traits>

#include "plan/cost_model.h"
#include "scenario/planner_setting_fields.h"

namespace hypark {

void addPlannerFlags(CLI::App* cmd, PlannerSettings& s) {
  forEachPlannerSetting([&](const auto& field) {
    CLI::Option* option = cmd->add_option(std::string(field.flag), s.*field.member, field.help);
    using K = PlannerSettingRange::Kind;
    switch (field.range.kind) {
      case K::WholeRange:
        option->check(CLI::Range(field.range.min, field.range.max));
        break;
      case K::Positive:
        option->check(CLI::PositiveNumber);
        break;
      case K::CostPreset:
        option->check(CLI::IsMember(costPresetNames()));
        break;
      // Not checked by CLI11: validate(CostWeights) refuses a bad weight with
      // a message that names the flag, and the scenario check names the field.
      case K::NonNegative:
        break;
    }
  });
}

}  // namespace hypark
