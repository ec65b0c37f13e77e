#include "cli/inspect_command.h"

#include <iostream>

#include "io/exit_codes.h"
#include "io/input_error.h"
#include "io/log_json.h"
#include "io/log_reader.h"

namespace hypark {

CLI::App* addInspectCommand(CLI::App& app, InspectOptions& o) {
  CLI::App* cmd = app.add_subcommand(
      "inspect",
      "Show what a hypark log holds: the header, the count of each record kind, the take-over, the plans, "
      "the steps' events and the outcome");
  cmd->add_option("log", o.log_file, "the log file")->required();
  cmd->add_flag("--json", o.json, "print every record as JSON (protobuf's JSON printer), one per line");
  return cmd;
}

int runInspectCommand(const InspectOptions& o) {
  try {
    const LogReadResult log = readLog(o.log_file);
    if (log.truncated_tail) std::cerr << "hypark inspect: warning: " << log.warning << "\n";
    if (o.json) {
      for (const auto& rec : log.records) std::cout << recordToJson(rec, false) << "\n";
    } else {
      std::cout << summarizeLog(log);
    }
  } catch (const InputError& e) {
    std::cerr << "hypark inspect: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace hypark
