#pragma once

#include <map>
#include <string>
#include <vector>

#include "scenario/run_observer.h"
#include "scenario/scenario_spec.h"
#include "sumo/parking_area_xml.h"
#include "sumo/scenario_files.h"

namespace hypark {

/// What a run reads from SUMO's files before SUMO starts.
struct RunInputs {
  SumoConfigFiles files;
  std::vector<ParkingAreaXml> areas;  ///< of every additional file, in file order
  std::vector<RouteVehicle> vehicles;
  std::map<std::string, double> desired_max_speeds;  ///< readVTypeDesiredMaxSpeeds
};

/// Reads the sumocfg, the parking areas and the route vehicles of `spec` and
/// checks them before SUMO sees them (it crashes on some faults, or says only
/// "Process Error"); notes on the inputs go to `observer`. Throws
/// SumoInputError for an unknown ego, parking area or space, or a bad file.
RunInputs readRunInputs(const ScenarioSpec& spec, RunObserver& observer);

/// SUMO's command line for the run: the sumocfg with collision reports on
/// (warn, min-gap factor 0), no step log, step 0.1 s unless the sumocfg or
/// the scenario's SUMO options set one, the FCD output when `fcd_file` is
/// not "", then the scenario's own SUMO options.
std::vector<std::string> sumoArgs(const ScenarioSpec& spec, const RunInputs& inputs, const std::string& fcd_file);

}  // namespace hypark
