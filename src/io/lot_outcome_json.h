#pragma once

#include <cstdint>
#include <string>

#include "scenario/lot_outcome.h"

namespace hypark {

/// The JSON line `hypark run --json` prints for a whole-lot run: one object,
/// keys in alphabetical order: the scenario, the seed, the run's status and
/// reason, the lot figures ("lot": maneuvers done and failed, cars refused,
/// median and longest maneuver time, aisle blocked time, longest queue,
/// through-traffic delay, longest hold, deadlocks, simulated time, plan time),
/// collisions as {"hypark": N, "sumo": N}, and "maneuvers": every maneuver as
/// {"vehicle", "kind", "outcome"} with the outcome as outcomeJsonLine has it.
std::string lotOutcomeJsonLine(const LotOutcome& lot, const std::string& scenario, std::uint64_t seed);

}  // namespace hypark
