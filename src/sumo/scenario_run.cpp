#include "sumo/scenario_run.h"

#include <cmath>
#include <limits>
#include <optional>

#include "sumo/maneuver_executor.h"
#include "sumo/run_inputs.h"
#include "sumo/run_planning.h"
#include "sumo/sumo_bridge.h"
#include "sumo/take_over.h"

namespace hypark {

namespace {

/// The outcome as reported: a success with collisions is a collision; the
/// clearance is 0 when no pose was executed.
RunOutcome finish(RunOutcome outcome, const RunEnd& end, double min_clearance_m, RunObserver& observer) {
  outcome.status = end.status;
  if (!end.reason.empty()) outcome.reason = end.reason;
  if (succeeded(end.status) && (outcome.collisions_hypark > 0 || outcome.collisions_sumo > 0)) {
    outcome.status = RunStatus::Collision;
    outcome.reason = std::to_string(outcome.collisions_hypark) + " collision(s) by hypark's checker, " +
                     std::to_string(outcome.collisions_sumo) + " reported by SUMO";
  }
  outcome.min_clearance_m = std::isfinite(min_clearance_m) ? min_clearance_m : 0.0;
  observer.onOutcome(outcome);
  return outcome;
}

}  // namespace

RunOutcome runScenario(const ScenarioSpec& spec, const RunOutputs& outputs, RunObserver& observer, const RunStop& stop,
                       const RunRoadmaps& roadmaps) {
  const RunInputs inputs = readRunInputs(spec, observer);
  const std::vector<std::string> args = sumoArgs(spec, inputs, outputs.fcd_file);
  observer.onSumoStart(args);
  SumoBridge sumo(args);
  RunStepper stepper(sumo, stop);
  RunOutcome outcome;
  outcome.goal_kind = goalKind(spec.goal);
  // Declared out here: an outcome after an exception still reports what was
  // driven until then.
  std::optional<TakenOverEgo> ego;
  std::optional<RunPlanner> planner;
  std::optional<ManeuverExecutor> executor;
  auto end = [&](RunEnd e) {
    return finish(outcome, e, executor ? executor->minClearance_m() : std::numeric_limits<double>::infinity(),
                  observer);
  };
  try {
    if (auto problem = waitForTakeOver(stepper, spec, inputs.vehicles)) return end({RunStatus::Error, *problem});
    if (auto problem = waitForParkedCars(stepper, spec, inputs.vehicles)) return end({RunStatus::Error, *problem});
    outcome.take_over_s = sumo.time_s();
    ego = takeOverEgo(sumo, spec, inputs.areas, inputs.desired_max_speeds);
    observer.onTakeOver({outcome.take_over_s, ego->car, ego->start, ego->start_sumo, ego->speed_mps, ego->was_parked,
                         ego->goal.rear_axle, ego->goal.front, ego->goal.description});
    planner.emplace(sumo, spec, inputs.areas, *ego, observer, stop.cancel_planning);
    planner->useRoadmaps(roadmaps);
    const std::optional<ManeuverPlan> plan = planner->plan(ego->start, ego->speed_mps, outcome);
    if (!plan) {
      stepper.checkStop();  // a plan cut short by the stop is not a missing maneuver
      return end({RunStatus::NoPlan, ""});
    }
    executor.emplace(stepper, spec, *ego, planner->world(), observer, outcome,
                     [&](const Pose2& from) { return planner->plan(from, 0.0, outcome); });
    return end(executor->run(*plan));
  } catch (const StopRequested& e) {
    return end({RunStatus::Interrupted, e.reason});
  } catch (const GoalOccupied& e) {
    return end({RunStatus::NoPlan, e.reason});
  } catch (const SumoError& e) {
    return end({RunStatus::Error, e.what()});
  } catch (const SumoCallError& e) {
    return end({RunStatus::Error, std::string("SUMO: ") + e.what()});
  }
}

}  // namespace hypark
