#pragma once

#include <cstddef>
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

/// Waits, polling every 50 ms for at most `timeout_s`, until the batch
/// results file `csv` holds at least `rows` rows (a file whose header is not
/// written yet counts as none). How the signal tests catch a batch mid-way.
void waitForBatchRows(const std::string& csv, std::size_t rows, double timeout_s);

/// A shipped scenario: HYPARK_SOURCE_DIR/sumo_scenarios/NAME.
inline std::string shippedScenario(const std::string& name) {
  return std::string(HYPARK_SOURCE_DIR) + "/sumo_scenarios/" + name;
}

}  // namespace hypark::test
