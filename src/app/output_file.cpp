#include "app/output_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace hypark {

void writeOutputFile(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  auto fail = [&](const char* what) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot " + std::string(what) + " " + path + ": " + why);
  };
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    // Some targets (a device such as /dev/full) cannot have a sibling: write in place.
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

}  // namespace hypark
