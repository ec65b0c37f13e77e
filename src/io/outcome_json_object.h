#pragma once

#include <nlohmann/json.hpp>

#include "scenario/run_outcome.h"

namespace hypark {

// The JSON object behind outcome_json.h's line, for the io files that embed
// an outcome in their own JSON (a whole lot's maneuvers).

/// outcomeJsonLine's object without the scenario and the seed.
nlohmann::json outcomeJsonObject(const RunOutcome& outcome);

/// parseOutcomeJson of an object already parsed, with the same refusals.
RunOutcome outcomeFromJsonObject(const nlohmann::json& j);

}  // namespace hypark
