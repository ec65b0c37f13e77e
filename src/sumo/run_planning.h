#pragma once

#include <atomic>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "plan/roadmap_library.h"
#include "plan/trajectory.h"
#include "scenario/run_observer.h"
#include "scenario/run_outcome.h"
#include "scenario/scenario_spec.h"
#include "sumo/lane_frame.h"
#include "sumo/parking_area_xml.h"
#include "sumo/run_world.h"
#include "sumo/scenario_run.h"
#include "sumo/take_over.h"

namespace hypark {

class SumoBridge;

/// A planned maneuver: the path from where the ego is, and its trajectory
/// sampled at SUMO's step.
struct ManeuverPlan {
  Path path;
  Trajectory trajectory;
};

/// Plans the ego's maneuver in the running simulation: extracts the world
/// (obstacles, the area the ego may use, the lanes that followers keep, the
/// live lanes the plan should keep out of), plans with the scenario's
/// planner settings, and time-parameterizes the path. Every plan, with its
/// world and trajectory, goes to the observer.
class RunPlanner {
 public:
  RunPlanner(const SumoBridge& sumo, const ScenarioSpec& spec, const std::vector<ParkingAreaXml>& areas,
             const TakenOverEgo& ego, RunObserver& observer, const std::atomic<bool>* cancel_planning);

  /// Plans from `start` (rear axle) moving at `speed_mps` (a moving ego first
  /// brakes straight ahead). Replaces world() whether or not a path is found.
  /// Adds the plan time to `outcome` and, for the first plan (no replans
  /// yet), its duration. Every plan of the run uses the scenario's seed, so
  /// a replan reuses the roadmaps of the plans before it when the static
  /// world (polygons, parked cars, bounds) is the same: the vehicles
  /// standing for now are lazy obstacles, checked at query time.
  /// None, with outcome.reason set, when there is no maneuver (the goal
  /// space is occupied, the planner found no path).
  std::optional<ManeuverPlan> plan(const Pose2& start, double speed_mps, RunOutcome& outcome);

  const RunWorld& world() const { return world_; }

  /// Standing cars SUMO does not have (whole-lot runs take a parked car out
  /// of the simulation while it stands): obstacles of every plan from now
  /// on, and of the static checker. Read at each plan; may be null.
  void setHiddenCars(const std::vector<Obstacle>* cars) { hidden_cars_ = cars; }
  /// Plans with these roadmaps instead of the planner's own (a whole lot's
  /// cars share one library: the lot's roadmap is built once).
  /// A null library keeps the planner's own; a required file is checked
  /// by the next plan (see RunRoadmaps).
  void useRoadmaps(const RunRoadmaps& roadmaps) {
    if (roadmaps.library) shared_roadmaps_ = roadmaps.library;
    required_roadmap_file_ = roadmaps.required_file;
  }

 private:
  WorldSpec worldNow(const Pose2& start) const;

  const SumoBridge* sumo_;
  const ScenarioSpec* spec_;
  const std::vector<ParkingAreaXml>* areas_;
  const TakenOverEgo* ego_;
  RunObserver* observer_;
  const std::atomic<bool>* cancel_planning_;
  LaneFrames lanes_;
  /// The ego's lane at the take-over (and an exit goal's), with their
  /// continuations across junctions: never live lanes.
  std::set<std::string> own_lanes_;
  RunWorld world_;
  const std::vector<Obstacle>* hidden_cars_{nullptr};
  RoadmapLibrary* shared_roadmaps_{nullptr};
  std::string required_roadmap_file_;  // checked by the next plan, then cleared
  /// The roadmaps the run's plans built, by key (behind a pointer: the
  /// library holds a mutex, and the planner is moved into place).
  std::unique_ptr<RoadmapLibrary> roadmaps_ = std::make_unique<RoadmapLibrary>();
};

}  // namespace hypark
