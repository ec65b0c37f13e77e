#pragma once

#include <string>

#include "plan/roadmap_library.h"

namespace hypark {

/// Writes every roadmap of `library` with its key to `path` (protobuf
/// RoadmapFile, proto/hypark.proto), atomically. `problem` names what it
/// was built for (kept in the file, informative). Throws OutputError naming
/// the file and the reason.
void writeRoadmapFile(const std::string& path, const RoadmapLibrary& library, const std::string& problem);

/// Adds the roadmaps of the file at `path` to `library`. A file that cannot
/// be read, is not a roadmap file, is truncated (its checksum is missing or
/// wrong), is of another format version or holds a broken roadmap throws
/// InputError, one line naming the file and what is wrong.
void readRoadmapFile(const std::string& path, RoadmapLibrary& library);

/// Refuses `library` (loaded from `path`) for a plan whose first roadmap has
/// `key`: throws InputError "PATH: the roadmap file does not match this
/// problem: key part "seed" differs (...)" when no roadmap in it has that key.
void requireRoadmapFor(const RoadmapLibrary& library, const RoadmapKey& key, const std::string& path);

}  // namespace hypark
