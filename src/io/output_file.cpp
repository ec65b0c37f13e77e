#include "io/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace hypark {

void writeOutputFile(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  auto fail = [&](const char* what) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot " + std::string(what) + " " + path + ": " + why);
  };
  // A device or pipe (/dev/stdout, /dev/full) is written in place: renaming a
  // file over it would replace the device itself.
  struct stat st {};
  const bool special = ::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
  std::FILE* f = special ? nullptr : std::fopen(tmp.c_str(), "wb");
  if (!f) {
    f = std::fopen(path.c_str(), "wb");
    if (!f) fail("write");
    const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0;
    const int saved = errno;
    std::fclose(f);
    errno = saved;
    if (!ok) fail("write");
    return;
  }
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() && std::fflush(f) == 0;
  const int saved = errno;
  if (std::fclose(f) != 0 || !ok) {
    errno = ok ? errno : saved;
    fail("write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename into");
}

void checkOutputWritable(const std::string& path) {
  struct stat st {};
  const bool existed = ::stat(path.c_str(), &st) == 0;
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  ::close(fd);
  if (!existed) std::remove(path.c_str());
}

std::string createOutputFolder(const std::string& dir, const std::string& what) {
  if (dir.empty()) throw std::runtime_error("no output folder given");
  const std::filesystem::path abs = std::filesystem::absolute(std::filesystem::path(dir));
  std::error_code ec;
  std::filesystem::create_directories(abs, ec);
  if (ec) throw std::runtime_error("cannot create " + what + " " + dir + ": " + ec.message());
  if (!std::filesystem::is_directory(abs, ec))
    throw std::runtime_error("cannot create " + what + " " + dir + ": not a directory");
  return abs.string();
}

}  // namespace hypark
