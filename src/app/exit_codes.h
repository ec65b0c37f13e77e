#pragma once

namespace hypark {

/// Exit statuses of the hypark command line (documented in the README).
enum ExitCode : int {
  kExitOk = 0,           ///< solved / succeeded
  kExitBadInput = 1,     ///< a file, field or flag value is broken (one-line message on stderr)
  kExitNotSolved = 2,    ///< the input was fine but no maneuver was found
  kExitOutputError = 3,  ///< an output (log, picture) could not be written
};

}  // namespace hypark
