#pragma once

#include <stdexcept>
#include <string>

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

}  // namespace hypark
