#pragma once

#include <optional>
#include <string>

#include "scenario/run_record.h"

namespace hypark {

/// How closely a replay must follow its log.
struct ReplayTolerance {
  double position_m{1e-6};
  double angle_rad{1e-6};
};

/// What a replay found.
struct ReplayReport {
  bool reproduced{false};
  /// The first difference, one line ("t = 12.3 s: reported x ... logged ..."), empty when it reproduced.
  std::string first_divergence;
  int steps_compared{0};
  double max_position_err_m{0.0};
  double max_angle_err_rad{0.0};
};

/// Re-drives a `hypark run` log in SUMO without planning: starts SUMO with
/// the logged options (without an FCD output, which would overwrite the
/// run's), steps to the logged take-over, then sends each step's logged
/// command (or, after the hand-back, lets SUMO's driver go on) and compares
/// SUMO's reported pose with the logged one, and at the end SUMO's collision
/// count and the final pose error with the logged outcome. Throws
/// SumoInputError for a log that is not a run log (no scenario, no
/// take-over), SumoError when SUMO refuses to start.
ReplayReport replayRun(const RunRecord& log, bool gui = false, const ReplayTolerance& tolerance = {});

/// Plans every logged plan request again with its logged configuration and
/// seed and compares status and path bit for bit: the first difference, or
/// "" when every plan is identical.
std::string replanDifference(const RunRecord& log);

}  // namespace hypark
