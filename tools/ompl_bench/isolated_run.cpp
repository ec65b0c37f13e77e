#include "ompl_bench/isolated_run.h"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace hypark::bench {

namespace {

// The child's result as flat bytes: solved, wall time, note, then per segment
// start pose, length, curvature and gear, all as doubles (exact round trip).
std::string encode(const PlannerRun& r) {
  std::vector<double> v{r.solved ? 1.0 : 0.0, r.wall_ms, static_cast<double>(r.note.size()),
                        static_cast<double>(r.path.size())};
  for (const Segment& s : r.path.segments())
    v.insert(v.end(), {s.start.x, s.start.y, s.start.theta, s.length_m, s.curvature, sign(s.gear)});
  std::string out(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  return out + r.note;
}

PlannerRun decode(const std::string& bytes) {
  auto at = [&](std::size_t i) {
    double d = 0.0;
    if ((i + 1) * sizeof(double) > bytes.size()) throw std::runtime_error("truncated result");
    std::memcpy(&d, bytes.data() + i * sizeof(double), sizeof(double));
    return d;
  };
  PlannerRun r;
  r.solved = at(0) != 0.0;
  r.wall_ms = at(1);
  const auto note_size = static_cast<std::size_t>(at(2));
  const auto segments = static_cast<std::size_t>(at(3));
  std::vector<Segment> path;
  for (std::size_t k = 0; k < segments; ++k) {
    const std::size_t b = 4 + 6 * k;
    path.push_back(
        {{at(b), at(b + 1), at(b + 2)}, at(b + 3), at(b + 4), at(b + 5) > 0 ? Gear::Forward : Gear::Reverse});
  }
  r.path = Path(std::move(path));
  const std::size_t note_at = (4 + 6 * segments) * sizeof(double);
  if (note_at + note_size != bytes.size()) throw std::runtime_error("malformed result");
  r.note = bytes.substr(note_at);
  return r;
}

void writeAll(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

PlannerRun runIsolated(const std::function<PlannerRun()>& run, double timeout_s) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(fds[0]);
    PlannerRun r;
    try {
      r = run();
    } catch (const std::exception& e) {
      r = PlannerRun{};
      r.note = std::string("exception: ") + e.what();
    }
    writeAll(fds[1], encode(r));
    ::close(fds[1]);
    ::_exit(0);  // no atexit handlers or static destructors of the parent's state
  }
  ::close(fds[1]);
  std::string bytes;
  bool timed_out = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char buf[65536];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  PlannerRun failed;
  if (timed_out) {
    failed.note = "killed after " + std::to_string(static_cast<int>(timeout_s)) + " s";
    return failed;
  }
  if (WIFSIGNALED(status)) {
    failed.note = std::string("crashed: ") + ::strsignal(WTERMSIG(status));
    return failed;
  }
  try {
    return decode(bytes);
  } catch (const std::exception& e) {
    failed.note = std::string("child result: ") + e.what();
    return failed;
  }
}

}  // namespace hypark::bench
