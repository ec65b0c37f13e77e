#include "cli/render_command.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/exit_codes.h"
#include "io/input_error.h"
#include "io/output_file.h"
#include "io/run_log.h"
#include "render/run_picture.h"

namespace hypark {

CLI::App* addRenderCommand(CLI::App& app, RenderOptions& o) {
  CLI::App* cmd = app.add_subcommand("render", "Draw a logged run (or plan) as SVG or PNG, animated or as frames");
  cmd->add_option("log", o.log_file, "a log written by hypark run --log (or hypark plan --log)")->required();
  cmd->add_option("--svg", o.svg_file, "write the picture here (animated with --animate)");
  cmd->add_option("--png", o.png_file, "write the picture at --at as PNG here (needs rsvg-convert)");
  cmd->add_option("--at", o.at_s, "simulation time to draw, in seconds (default: the end of the run)");
  cmd->add_flag("--animate", o.animate,
                "make --svg one animated SVG of the whole run, in real time (SMIL; plays once, holds the end)");
  cmd->add_option("--frames", o.frames_dir,
                  "write a picture every 0.5 s of simulation time, and at the end, as DIR/frame_0000.svg ... "
                  "(older frame_N.svg files beyond them are removed)");
  return cmd;
}

namespace {

/// A user mistake worth one line and exit 1; an output failure is a runtime_error (exit 3).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A converter that is not installed: the user must install it (exit 1).
class MissingTool : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string seconds(double t_s) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(2) << t_s;
  return o.str();
}

void checkOutputs(const RenderOptions& o) {
  if (o.svg_file.empty() && o.png_file.empty() && o.frames_dir.empty())
    throw UsageError("nothing to write: give --svg FILE, --png FILE or --frames DIR");
  if (o.animate && o.svg_file.empty()) throw UsageError("--animate writes the --svg file: give --svg FILE");
}

double pictureTime(const RenderOptions& o, const RunRecord& run) {
  const RunSpan span = runSpan(run);
  const double t_s = o.at_s.value_or(span.end_s);
  if (!span.contains(t_s))
    throw UsageError("--at " + seconds(t_s) + " s is outside the time range of " + o.log_file + " (" +
                     seconds(span.begin_s) + " to " + seconds(span.end_s) + " s)");
  return t_s;
}

// Reads everything from `fd` until its end.
std::string readAll(int fd) {
  std::string data;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) return data;
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(std::string("cannot read rsvg-convert's output: ") + std::strerror(errno));
    data.append(buf, static_cast<std::size_t>(n));
  }
}

// A temporary file removed when it goes out of scope.
class TempFile {
 public:
  explicit TempFile(const std::string& content) {
    path_ = (std::filesystem::temp_directory_path() / "hypark_render_XXXXXX.svg").string();
    const int fd = ::mkstemps(path_.data(), 4);
    if (fd < 0) throw std::runtime_error("cannot create a temporary file: " + std::string(std::strerror(errno)));
    const bool ok = ::write(fd, content.data(), content.size()) == static_cast<ssize_t>(content.size());
    ::close(fd);
    if (!ok) throw std::runtime_error("cannot write the temporary file " + path_);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The PNG bytes of `svg`, from Debian's rsvg-convert (librsvg2-bin): spawned
// without a shell, its output read from a pipe, so that the PNG file itself
// is written atomically like every other output.
std::string svgToPng(const std::string& svg, const std::string& converter, const std::string& png_file) {
  const TempFile input(svg);
  int out[2];
  if (::pipe(out) != 0) throw std::runtime_error("cannot make a pipe: " + std::string(std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<std::string> args{converter, "--format=png", input.path()};
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, converter.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  if (spawned != 0) {
    ::close(out[0]);
    throw MissingTool("cannot run " + converter + " (" + std::strerror(spawned) + ") to write " + png_file +
                      ": install Debian's librsvg2-bin");
  }
  std::string png;
  try {
    png = readAll(out[0]);
  } catch (...) {
    ::close(out[0]);
    ::waitpid(pid, nullptr, 0);
    throw;
  }
  ::close(out[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || png.empty())
    throw std::runtime_error("cannot write " + png_file + ": " + converter + " failed to convert the picture");
  return png;
}

std::string frameName(std::size_t index) {
  std::ostringstream o;
  o << "frame_" << std::setw(4) << std::setfill('0') << index << ".svg";
  return o.str();
}

// Frames a longer earlier render left behind would run on past this run's end.
void removeStaleFrames(const std::filesystem::path& dir, std::size_t count) {
  const std::regex frame("frame_([0-9]{4,9})\\.svg");  // at most 9 digits: stoull cannot overflow
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, frame) && std::stoull(m[1].str()) >= count) std::filesystem::remove(entry.path(), ec);
  }
}

void writeFrames(const RenderOptions& o, const RunRecord& run) {
  const std::filesystem::path dir(o.frames_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the frames folder " + o.frames_dir + ": " + ec.message());
  const std::vector<double> times = frameTimes(runSpan(run), o.frame_interval_s);
  for (std::size_t i = 0; i < times.size(); ++i)
    writeOutputFile((dir / frameName(i)).string(), renderRunSvg(run, times[i]));
  removeStaleFrames(dir, times.size());
  std::cout << "frames: " << times.size() << " in " << o.frames_dir << "\n";
}

// Every picture is made before any file is written, so that a picture that
// cannot be made (a plan log to animate, no converter) leaves no output.
struct Pictures {
  std::string svg;
  std::string png;
};

Pictures makePictures(const RenderOptions& o, const RunRecord& run, double t_s) {
  Pictures p;
  const bool need_static = !o.png_file.empty() || (!o.svg_file.empty() && !o.animate);
  const std::string still = need_static ? renderRunSvg(run, t_s) : std::string();
  if (!o.svg_file.empty()) p.svg = o.animate ? renderRunAnimation(run) : still;
  if (!o.png_file.empty()) p.png = svgToPng(still, o.rsvg_convert, o.png_file);
  return p;
}

void writePictures(const RenderOptions& o, const RunRecord& run, const Pictures& p) {
  if (!o.svg_file.empty()) {
    writeOutputFile(o.svg_file, p.svg);
    std::cout << "svg: " << o.svg_file << "\n";
  }
  if (!o.png_file.empty()) {
    writeOutputFile(o.png_file, p.png);
    std::cout << "png: " << o.png_file << "\n";
  }
  if (!o.frames_dir.empty()) writeFrames(o, run);
}

}  // namespace

int runRenderCommand(const RenderOptions& o) {
  RunRecord run;
  Pictures pictures;
  try {
    checkOutputs(o);
    run = readRunLog(o.log_file);
    if (run.truncated_tail) std::cerr << "hypark render: warning: " << run.warning << "\n";
    if (!run.vehicles.empty()) {
      if (!o.animate || !o.png_file.empty() || !o.frames_dir.empty() || o.at_s)
        throw UsageError(o.log_file +
                         " is a whole-lot log: it renders as one animation of every car (--svg FILE "
                         "--animate); stills, PNG and frames are for one-ego logs");
      pictures.svg = renderLotAnimation(run);
    } else {
      pictures = makePictures(o, run, pictureTime(o, run));
    }
  } catch (const InputError& e) {
    std::cerr << "hypark render: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const UsageError& e) {
    std::cerr << "hypark render: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const MissingTool& e) {
    std::cerr << "hypark render: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {  // the log holds nothing this picture can show
    std::cerr << "hypark render: " << o.log_file << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {  // the converter failed: an output that could not be made
    std::cerr << "hypark render: " << e.what() << "\n";
    return kExitOutputError;
  }
  try {
    writePictures(o, run, pictures);
  } catch (const std::exception& e) {
    std::cerr << "hypark render: " << e.what() << "\n";
    return kExitOutputError;
  }
  return kExitOk;
}

}  // namespace hypark
