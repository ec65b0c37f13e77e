#pragma once

#include <string>

#include "plan/roadmap_library.h"
#include "scenario/run_observer.h"
#include "scenario/run_outcome.h"
#include "scenario/scenario_spec.h"
#include "sumo/run_stop.h"

namespace hypark {

/// Outputs of a run that SUMO itself writes.
struct RunOutputs {
  std::string fcd_file;  ///< SUMO's FCD output (--fcd-output), "" for none
};

/// The roadmaps a run plans on (hypark run --roadmap, --write-roadmap).
struct RunRoadmaps {
  /// Plans find their roadmaps here and add those they build; null: the
  /// run keeps its own.
  RoadmapLibrary* library{nullptr};
  /// Set when `library` was loaded from this file to serve the run: the
  /// first plan must find its first roadmap there, or the run is refused
  /// (SumoInputError naming the file and the first key part that differs),
  /// so a file of another lot, car, setting or seed is not silently ignored.
  std::string required_file;
};

/// Runs one scenario in SUMO: starts the simulation (with collision reports
/// on), waits for the ego and the parked cars, takes the ego over, extracts
/// the obstacles, plans, and drives the trajectory step by step, yielding to
/// the other vehicles and replanning when blocked; then holds the ego in its
/// space (park in) or hands it back to SUMO's driver until it arrives (park
/// out). Everything that happens goes to `observer` as it happens.
///
/// The steps are their own pieces: readRunInputs and sumoArgs (run_inputs.h),
/// waitForTakeOver, waitForParkedCars and takeOverEgo (take_over.h), RunPlanner
/// (run_planning.h) and ManeuverExecutor (maneuver_executor.h), all talking to
/// SUMO through one SumoBridge.
///
/// Throws SumoInputError (a file, id, lot, lane or vType param is wrong) and
/// SumoError (SUMO refused to start) before the run begins; what goes wrong
/// once the simulation runs is an outcome (status error, with SUMO's message:
/// SUMO failing in a step, the ego leaving the simulation, the simulation's
/// end time coming before the maneuver is done). When `stop` asks to stop,
/// the run ends with status interrupted and SUMO is closed; the outcome is
/// reported as always.
RunOutcome runScenario(const ScenarioSpec& spec, const RunOutputs& outputs, RunObserver& observer,
                       const RunStop& stop = {}, const RunRoadmaps& roadmaps = {});

}  // namespace hypark
