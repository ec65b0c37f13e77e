#pragma once

#include "scenario/lot_outcome.h"
#include "scenario/run_observer.h"
#include "scenario/scenario_spec.h"
#include "sumo/run_stop.h"
#include "sumo/scenario_run.h"

namespace hypark {

/// Runs a whole-lot scenario (`managed_parking_areas`): every vehicle whose
/// next stop is at a managed parkingArea is taken over when it comes within
/// `take_over_distance_m` of that stop along its route, planned into the
/// first lot no standing car covers and no other hypark car is headed for,
/// driven in, held there for its stop's duration, planned out onto its lane
/// past the lot, driven out and handed back to SUMO's driver. A car that
/// stands parked in a managed area at the start (SUMO's own parking) is
/// taken over as its stop ends and driven out the same way.
///
/// All cars are driven in one simulation, one step for all of them at a
/// time, in take-over order (earlier arrivals decide first and so go
/// first): each sees the others' timed plans as traffic it yields to, and
/// their standing bodies as obstacles when it plans. Two cars waiting for
/// each other for kDeadlockWait_s are a deadlock: the later arrival plans
/// again with the other as an obstacle.
///
/// Everything goes to `observer`, each car's records after onVehicle(id).
/// Throws SumoInputError / SumoError before the simulation runs, as
/// runScenario does.
LotOutcome runLot(const ScenarioSpec& spec, const RunOutputs& outputs, RunObserver& observer, const RunStop& stop = {},
                  const RunRoadmaps& roadmaps = {});

/// Two hypark cars held by each other this long (simulation time) are a deadlock.
inline constexpr double kDeadlockWait_s = 2.0;

}  // namespace hypark
