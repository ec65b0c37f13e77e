#pragma once

#include <optional>
#include <string>

#include "scenario/run_record.h"
#include "sumo/replay_compare.h"

namespace hypark {

/// What a replay found.
struct ReplayReport {
  bool reproduced{false};
  /// The first difference, one line ("step 57 (t = 8.1 s): reported.x: the log has 28.88, the replay
  /// 14.44"), empty when it reproduced.
  std::string first_divergence;
  int steps_compared{0};
  double max_position_err_m{0.0};
  double max_angle_err_rad{0.0};
};

/// Re-drives a `hypark run` log in SUMO without planning: starts SUMO with
/// the logged options (without an FCD output, which would overwrite the
/// run's), steps to the logged take-over, then sends each step's logged
/// command (or, after the hand-back, lets SUMO's driver go on) and compares
/// every logged pose of the step: `reported_sumo` with SUMO's report,
/// `reported` with the rear axle of that report, `commanded` with the rear
/// axle of the command sent (`commanded_sumo`; after the hand-back both are
/// copies of the reported ones). At the end it compares the outcome: the
/// take-over time, the steps hypark commanded, SUMO's collision count, the
/// largest command error, the final position and heading errors, and
/// whether the ego arrived. Throws
/// SumoInputError for a log that is not a run log (no scenario, no
/// take-over), SumoError when SUMO refuses to start.
ReplayReport replayRun(const RunRecord& log, bool gui = false, const ReplayTolerance& tolerance = {});

/// Plans every logged plan request again with its logged configuration and
/// seed and compares status and path bit for bit: the first difference, or
/// "" when every plan is identical.
std::string replanDifference(const RunRecord& log);

}  // namespace hypark
