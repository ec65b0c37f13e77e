#pragma once

#include <fstream>
#include <iterator>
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

/// The whole file, as bytes ("" when it cannot be read).
inline std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

/// Writes `bytes` as the whole file.
inline void writeFileText(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// Exactly one line, ended by its newline: what every error message must be.
inline bool isOneLine(const std::string& s) { return !s.empty() && s.find('\n') == s.size() - 1; }

}  // namespace hypark::test
