#include "cli/command_line.h"

#include <iostream>

#include "core/version.h"
#include "io/exit_codes.h"

namespace hypark {

std::unique_ptr<CLI::App> makeHyparkApp() {
  auto app = std::make_unique<CLI::App>("hypark " + hyparkVersion() +
                                        ": parking and maneuvering planner for SUMO simulations");
  app->set_version_flag("--version", hyparkVersion());
  app->require_subcommand(1);
  return app;
}

std::optional<int> parseHyparkCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line naming the flag or value, and the bad-input status.
    std::cerr << "hypark: " << e.what() << " (see hypark --help)\n";
    return kExitBadInput;
  }
  return std::nullopt;
}

}  // namespace hypark
