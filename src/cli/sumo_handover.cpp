#include "cli/sumo_handover.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include "io/exit_codes.h"

namespace hypark {

namespace {

namespace fs = std::filesystem;

constexpr const char* kSumoCommandsName = "hypark-sumo";

/// Where this executable is: /proc/self/exe, so that a symlink or a relative
/// PATH entry finds the real install.
fs::path selfPath() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path{} : self;
}

}  // namespace

int handOverToSumoCommands(char** argv) {
  const fs::path self = selfPath();
  const fs::path dir = self.parent_path();
  const fs::path beside = dir / kSumoCommandsName;
  const fs::path installed = (dir / HYPARK_SUMO_COMMANDS_DIR / kSumoCommandsName).lexically_normal();
  for (const fs::path& candidate : {beside, installed}) {
    if (::access(candidate.c_str(), X_OK) != 0) continue;
    ::execv(candidate.c_str(), argv);
    std::cerr << "hypark: cannot start " << candidate.string() << ": " << std::strerror(errno) << "\n";
    return kExitNotInstalled;
  }
  std::cerr << "hypark: the SUMO commands (run, replay, batch, merge) need " << kSumoCommandsName
            << ", which is not installed: looked for " << beside.string() << " and " << installed.string() << "\n";
  return kExitNotInstalled;
}

}  // namespace hypark
