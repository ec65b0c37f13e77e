#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace hypark {

/// Options of `hypark render`; in-class values are the defaults.
struct RenderOptions {
  std::string log_file;
  std::string svg_file;
  std::string png_file;
  std::string frames_dir;
  std::optional<double> at_s;  ///< default: the end of the run
  bool animate{false};
  double frame_interval_s{0.5};              ///< simulation time between two frames of --frames
  std::string rsvg_convert{"rsvg-convert"};  ///< the SVG-to-PNG converter, looked up on PATH
};

/// Registers `render` and its flags on the application.
CLI::App* addRenderCommand(CLI::App& app, RenderOptions& options);

/// Runs `hypark render`: 0 when every picture was written, 1 for a missing
/// or corrupt log, a time outside the run or a missing converter, 3 when an
/// output cannot be written (see exit_codes.h).
int runRenderCommand(const RenderOptions& options);

}  // namespace hypark
