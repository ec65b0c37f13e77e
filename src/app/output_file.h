#pragma once

#include <string>

namespace hypark {

/// Writes `content` to `path` atomically: a temporary file in the same folder
/// is written, flushed and renamed over `path`, so a failed write leaves any
/// earlier file intact. Throws std::runtime_error naming the file and the
/// system's reason.
void writeOutputFile(const std::string& path, const std::string& content);

}  // namespace hypark
