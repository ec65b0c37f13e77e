#pragma once

#include <string>
#include <vector>

namespace hypark {
class SumoSession;
}

namespace hypark::test {

/// A small SUMO scenario written to a temporary folder for tests: a straight
/// 200 m road (edge "ab", lane "ab_0") built with netconvert, a roadside
/// parkingArea "road" (lots at 20–60 m, capacity 4), a parkingArea "lot" with
/// two <space>s, and cars r0–r3, s0, s1 parking there one per second.
/// `extra_additional` is added inside <additional> (e.g. polygons),
/// `extra_vehicles` inside <routes> after the parked cars (e.g. an ego;
/// SUMO wants departures in order: the parked cars leave at 0–5 s).
struct LotScenario {
  std::string dir;
  std::string net;
  std::string additional;
  std::string routes;
  std::vector<std::string> parked_cars{"r0", "r1", "r2", "r3", "s0", "s1"};

  /// The SUMO arguments that load it (0.1 s steps, quiet).
  std::vector<std::string> sumoArgs() const;
  ~LotScenario();
};

/// Steps the simulation until every car of `sc.parked_cars` reports the
/// parking stop state (SUMO inserts them one per step); false when that has
/// not happened after `max_steps`.
bool stepUntilParked(SumoSession& sumo, const LotScenario& sc, int max_steps = 200);

LotScenario makeLotScenario(const std::string& extra_additional = "", const std::string& extra_vehicles = "");

}  // namespace hypark::test
