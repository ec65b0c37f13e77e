#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hypark {

/// Broken user input: a file that is missing, unreadable or malformed, or a
/// value that makes no sense. The message is one line and names the file and
/// the field, value or position, so the CLI can print it as is and exit 2.
/// Planning outcomes are never InputErrors (they are PlanStatus values).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An output that cannot be written: a folder that cannot be created, a full
/// disk (/dev/full), a path under a regular file. The message is one line and
/// names the file or folder and the system's reason; the CLI exits 3.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// No hypark input comes near this; a device like /dev/zero would otherwise
/// be read until memory runs out.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20;

/// Reads a whole user-supplied file. `what` names the kind of file for the
/// message ("TPCAP file", "problem file", "log"): a missing, unreadable or
/// directory path throws InputError "cannot read WHAT PATH: <reason>", one
/// longer than kMaxInputFileBytes (256 MiB) "cannot read WHAT PATH: larger than 256 MiB".
/// POSIX calls rather than std::ifstream so the reason is the real errno
/// (an ifstream "opens" a directory and then reads nothing).
inline std::string readInputFile(const std::string& path, std::string_view what) {
  auto fail = [&](int err) {
    return InputError("cannot read " + std::string(what) + " " + path + ": " + std::strerror(err));
  };
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw fail(errno);
  std::string data;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw fail(EISDIR);
  }
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw fail(err);
    }
    data.append(buf, static_cast<std::size_t>(n));
    if (data.size() > kMaxInputFileBytes) {
      ::close(fd);
      throw InputError("cannot read " + std::string(what) + " " + path + ": larger than " +
                       std::to_string(kMaxInputFileBytes >> 20) + " MiB (not a hypark input)");
    }
  }
  ::close(fd);
  return data;
}

}  // namespace hypark
