#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace hypark {

/// SUMO refused a scenario or failed while running; the message is SUMO's own.
class SumoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The one libsumo simulation of this process. libsumo keeps global state and
/// allows a single simulation at a time, so this RAII class is the only place
/// that starts and closes it (and a second concurrent session is refused).
class SumoSession {
 public:
  /// Starts SUMO with `args` (what follows `sumo` on a command line). A bad
  /// file makes libsumo throw "Process Error" and print the reason on stderr:
  /// that reason is captured and becomes the SumoError's message.
  /// `gui`: Debian's libsumo opens sumo-gui in this process (only with a display).
  explicit SumoSession(const std::vector<std::string>& args, bool gui = false);
  ~SumoSession();
  SumoSession(const SumoSession&) = delete;
  SumoSession& operator=(const SumoSession&) = delete;

  void step();
  double time_s() const;
  double stepLength_s() const;
};

}  // namespace hypark
