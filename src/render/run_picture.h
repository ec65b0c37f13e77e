#pragma once

#include <string>
#include <vector>

#include "scenario/run_record.h"

namespace hypark {

/// Options of the run pictures; in-class values are the defaults.
struct RunPictureOptions {
  double pixels_per_m{24.0};
  double trail_spacing_m{1.0};  ///< an ego outline along the executed path every this many metres
  std::string title;            ///< empty: the scenario's name (or the plan's, for a plan log)
};

/// The simulation time a record covers: from its first record (take-over,
/// world, plan or step) to its last. A `hypark plan` log covers the single
/// instant of its plan.
struct RunSpan {
  double begin_s{0.0};
  double end_s{0.0};
  double duration_s() const { return end_s - begin_s; }
  /// Within the span, give or take a microsecond (logged times carry
  /// rounding: a step at "12.7" s may be 12.700000000001).
  bool contains(double t_s) const { return t_s >= begin_s - 1e-6 && t_s <= end_s + 1e-6; }
};

/// Throws std::invalid_argument when the record holds neither a world nor a plan.
RunSpan runSpan(const RunRecord& run);

/// A picture of a run at simulation time `t_s`: the obstacles of the world in
/// force (the last world record at or before t_s), the other vehicles of the
/// step at or just before t_s with their ids, the plan in force (inputs thin,
/// the hybrid path by gear), the executed path up to t_s (the ego's commanded
/// rear-axle poses; SUMO's reported ones after a hand-back, dashed) with an
/// ego outline every `trail_spacing_m` and the ego at t_s highlighted, start
/// and goal, and a legend with the outcome and t_s. The view is the same at
/// every t_s (all worlds' bounds with start and goal), so frames line up.
/// Element ids: world, plan, input-paths, hybrid-path, start-goal,
/// ego-trail, executed-path, sumo-driven-path, vehicles (a group of class
/// `vehicle` and id `vehicle-ID` each), ego, legend (outcome, metrics, time).
/// Throws std::invalid_argument for a t_s outside runSpan or a record with
/// nothing to draw.
std::string renderRunSvg(const RunRecord& run, double t_s, const RunPictureOptions& options = {});

/// The times of a frame sequence: every `interval_s` from the span's begin,
/// and its end when that is not one of them. Throws std::invalid_argument
/// for a non-positive interval.
std::vector<double> frameTimes(const RunSpan& span, double interval_s = 0.5);

/// The whole run as one animated SVG (SMIL), in real time: the animations
/// last the span's duration (simulation seconds are picture seconds), start
/// when the picture opens, play once and hold the last state (fill=freeze),
/// so the picture ends where the static one at the end does. The ego and the
/// other vehicles jump from step to step (calcMode discrete: what SUMO
/// simulated, no interpolation between its steps); worlds (`world-N`) and
/// plans (`plan-N`) are shown while in force, the executed path faintly
/// throughout; a bar and a seconds counter (`clock`) show the time. Real time
/// rather than sped up because yielding and cusp dwells are part of what the
/// picture shows; a viewer can play it faster.
/// Throws std::invalid_argument for a record without steps.
std::string renderRunAnimation(const RunRecord& run, const RunPictureOptions& options = {});

/// A whole-lot log (RunRecord::vehicles) as one animated SVG, as
/// renderRunAnimation draws one ego: every car hypark drove (`car-ID`,
/// shown from its first step, or from the start where the first world had it
/// parked), the SUMO drivers any of them saw (`vehicles`), the world as the
/// first plan saw it without the lot's own cars, and the clock. Throws
/// std::invalid_argument for a log without a driven car.
std::string renderLotAnimation(const RunRecord& run, const RunPictureOptions& options = {});

}  // namespace hypark
