#include "io/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/input_error.h"

namespace hypark {

std::string readInputFile(const std::string& path, std::string_view what) {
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
