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

/// Whether `line` is a JSON object with a "lot" member: a whole-lot run's
/// line rather than a one-ego outcome (false for text that is no JSON).
bool isLotOutcomeJson(const std::string& line);

/// The lot outcome of a line written by lotOutcomeJsonLine (the scenario and
/// seed are not part of it). Unlike a one-ego line, every field is required:
/// a missing one, a value of the wrong type (null for a number too) or an
/// unknown status throws InputError naming the field, e.g.
/// "lot outcome JSON: lot.aisle_blocked_s is missing". Each maneuver's
/// outcome is read as parseOutcomeJson reads a one-ego line.
LotOutcome parseLotOutcomeJson(const std::string& line);

}  // namespace hypark
