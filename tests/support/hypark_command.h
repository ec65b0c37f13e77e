#pragma once

#include <string>

namespace hypark::test {

/// One run of the real `hypark` binary: exit status, stdout and stderr.
struct CommandRun {
  int status{-1};
  std::string out;
  std::string err;
};

/// Runs `hypark ARGS` (a shell word list) and waits for it.
CommandRun runHypark(const std::string& args);

/// A path in the temporary folder that is unique to this test process.
std::string tempPath(const std::string& name);

/// A shipped scenario: HYPARK_SOURCE_DIR/sumo_scenarios/NAME.
inline std::string shippedScenario(const std::string& name) {
  return std::string(HYPARK_SOURCE_DIR) + "/sumo_scenarios/" + name;
}

}  // namespace hypark::test
