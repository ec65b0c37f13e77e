#pragma once

#include <string>

namespace hypark::test {

/// A path in the temporary folder that is unique to this test process.
std::string tempPath(const std::string& name);

/// A folder of one test's own files: tempPath(NAME + a count), so that two
/// test processes (ctest -j) or two folders of one test never share it; made
/// fresh (emptied when left over) and removed with everything in it at the end.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::string& dir() const { return dir_; }
  /// The path of `name` inside the folder (not created).
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  /// Writes `text` to path(name), byte for byte, and returns that path.
  std::string write(const std::string& name, const std::string& text) const;

 private:
  std::string dir_;
};

}  // namespace hypark::test
