#pragma once

#include <string>

// The tests that run hypark write into scratch folders and run shipped scenarios.
#include "support/scratch_dir.h"
#include "support/shipped_scenario.h"

namespace hypark::test {

/// One run of the real `hypark` binary: exit status, stdout and stderr.
struct CommandRun {
  int status{-1};
  std::string out;
  std::string err;
};

/// Runs `hypark ARGS` (a shell word list) and waits for it.
CommandRun runHypark(const std::string& args);

}  // namespace hypark::test
