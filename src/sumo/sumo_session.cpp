#include "sumo/sumo_session.h"

#include <fcntl.h>
#include <libsumo/libsumo.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hypark {

namespace {

std::atomic<bool> g_session_active{false};

// Runs `f` with the process's stderr sent to a temporary file; when `f`
// throws, throws a SumoError carrying what was printed there (libsumo prints
// its real error messages on stderr and throws only "Process Error").
template <typename F>
void withCapturedStderr(F&& f) {
  char path[] = "/tmp/hypark_sumo_stderr_XXXXXX";
  const int fd = ::mkstemp(path);
  if (fd < 0) {
    f();
    return;
  }
  std::fflush(stderr);
  const int saved = ::dup(STDERR_FILENO);
  ::dup2(fd, STDERR_FILENO);
  auto restore = [&] {
    std::fflush(stderr);
    ::dup2(saved, STDERR_FILENO);
    ::close(saved);
    ::close(fd);
  };
  try {
    f();
  } catch (...) {
    restore();
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    ::unlink(path);
    throw SumoError(text.str());
  }
  restore();
  ::unlink(path);
}

// The first line of SUMO's output that says what went wrong.
std::string firstErrorLine(const std::string& text, const std::string& fallback) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("Error:", 0) == 0) return line;
  std::istringstream again(text);
  for (std::string line; std::getline(again, line);)
    if (!line.empty()) return line;
  return fallback;
}

// SUMO's message on one line (its errors may continue on a second line).
std::string oneLine(const std::string& text) {
  std::string s;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto last = line.find_last_not_of(" \t\r");
    s += (s.empty() ? "" : " ") + line.substr(first, last - first + 1);
  }
  return s;
}

}  // namespace

SumoSession::SumoSession(const std::vector<std::string>& args, bool gui) {
  if (g_session_active.exchange(true)) throw SumoError("a SUMO simulation is already running in this process");
  std::vector<std::string> cmd{gui ? "sumo-gui" : "sumo"};
  cmd.insert(cmd.end(), args.begin(), args.end());
  try {
    withCapturedStderr([&] { libsumo::Simulation::start(cmd); });
  } catch (const SumoError& e) {
    g_session_active = false;
    throw SumoError("SUMO refused the scenario: " + firstErrorLine(e.what(), "Process Error"));
  }
}

SumoSession::~SumoSession() {
  try {
    libsumo::Simulation::close();
  } catch (...) {
    // Closing a simulation that failed mid-run may throw again; nothing to add.
  }
  g_session_active = false;
}

void SumoSession::step() {
  const double t = time_s();
  try {
    libsumo::Simulation::step();
  } catch (const std::exception& e) {
    // libsumo's own TraCIException, and SUMO's ProcessError (a route file
    // loaded mid-run naming an unknown edge, ...), which libsumo lets through.
    throw SumoError("SUMO failed in the step from t = " + std::to_string(t) + " s: " + oneLine(e.what()));
  }
}

double SumoSession::time_s() const { return libsumo::Simulation::getTime(); }
double SumoSession::stepLength_s() const { return libsumo::Simulation::getDeltaT(); }

}  // namespace hypark
