#pragma once

namespace hypark {

/// Replaces this process by `hypark-sumo`, the executable of the commands
/// that run SUMO (run, replay, batch, merge), with the same arguments. The
/// `hypark` front does not link libsumo: loading it and its ~220 shared
/// libraries costs ~200 ms, which `plan`, `inspect` and `render` need not pay.
/// argv[0] is passed on unchanged, so help, usage and messages read as before,
/// and exec keeps the process: its exit status and signals are the command's.
/// `hypark-sumo` is looked up beside this executable (a build tree), then in
/// the install's libexec folder relative to it (HYPARK_SUMO_COMMANDS_DIR).
/// Returns only when it cannot start it: the exit status after one line on stderr.
int handOverToSumoCommands(char** argv);

}  // namespace hypark
