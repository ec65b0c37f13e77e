#pragma once

#include <cstdint>
#include <string>

#include "scenario/run_outcome.h"

namespace hypark {

/// The one JSON encoding of a run's outcome: the line `hypark run --json`
/// prints, and what `hypark batch` reads back from each of its runs. One
/// object, keys in alphabetical order: the RunOutcome's fields (collisions
/// as {"hypark": N, "sumo": N}, goal_kind as "goal"), plus the scenario's
/// name and the run's seed. Non-finite numbers are written as null.
std::string outcomeJsonLine(const RunOutcome& outcome, const std::string& scenario, std::uint64_t seed);

/// The outcome of a line written by outcomeJsonLine (the scenario and seed
/// are not part of it). A missing field keeps RunOutcome's default (status
/// "error"). Throws InputError for text that is not a JSON object, a value of
/// the wrong type (null for a number too) or an unknown status.
RunOutcome parseOutcomeJson(const std::string& line);

}  // namespace hypark
