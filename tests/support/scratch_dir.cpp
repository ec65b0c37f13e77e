#include "support/scratch_dir.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace hypark::test {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
}

ScratchDir::ScratchDir(const std::string& name) {
  static int made = 0;
  dir_ = tempPath(name + "_" + std::to_string(made++));
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
}

ScratchDir::~ScratchDir() {
  // A destructor must not throw; a folder left behind is only clutter.
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

std::string ScratchDir::write(const std::string& name, const std::string& text) const {
  std::ofstream(path(name), std::ios::binary) << text;
  return path(name);
}

}  // namespace hypark::test
