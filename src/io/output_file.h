#pragma once

#include <string>

namespace hypark {

/// Writes `content` to `path` atomically: a temporary file in the same folder
/// is written, flushed and renamed over `path`, so a failed write leaves any
/// earlier file intact. Throws std::runtime_error naming the file and the
/// system's reason.
void writeOutputFile(const std::string& path, const std::string& content);

/// Checks that `path` can be written, before a long computation that ends in
/// writing it (or hands it to SUMO, which only says "Process Error"): opens
/// it for writing without truncating, and removes it again if it did not
/// exist. Throws std::runtime_error "cannot write PATH: <reason>" (a missing
/// folder, a path under a regular file, /proc). A full device (/dev/full)
/// opens fine and is found only when written.
void checkOutputWritable(const std::string& path);

/// Creates the folder `dir` (and its parents) unless it exists, and returns
/// its absolute path. Throws std::runtime_error "cannot create WHAT DIR:
/// <reason>" when it cannot be made or is not a folder, and "no output
/// folder given" for an empty `dir`.
std::string createOutputFolder(const std::string& dir, const std::string& what);

}  // namespace hypark
