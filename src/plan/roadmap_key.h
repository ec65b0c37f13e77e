#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "collision/collision_world.h"
#include "collision/obstacle.h"
#include "core/car_model.h"
#include "plan/planner_config.h"

namespace hypark {

/// The version of how roadmaps are built: raised when a change to the
/// roadmap code makes an older roadmap of the same key differ, so that a
/// roadmap file written before is refused rather than reused.
inline constexpr int kRoadmapFormatVersion = 2;  // 2: walls have square ends in the distance field

/// What a C-PRM roadmap depends on, as SHA-256 digests of its parts, each
/// over a canonical serialization (exact doubles, in order): the static
/// obstacles, the bounds, the car (and the format version), the collision settings, the roadmap
/// settings and the seed. Two roadmaps with equal keys are equal, so a
/// roadmap built once serves every query with that key (DESIGN.md, "Roadmap
/// reuse"); a key that differs names its first differing part.
struct RoadmapKey {
  struct Part {
    std::string name;    ///< "format", "obstacles", "bounds", "car", "collision", "roadmap settings", "seed"
    std::string digest;  ///< SHA-256, 64 lowercase hex digits
  };
  std::vector<Part> parts;

  /// SHA-256 over the parts' digests in order (64 hex digits): the key as one value.
  std::string digest() const;
  /// The name of the first part whose digest differs from `other`'s ("" when
  /// equal; "parts" when the two do not list the same parts).
  std::string firstDifference(const RoadmapKey& other) const;
  bool operator==(const RoadmapKey& other) const {
    return parts.size() == other.parts.size() && digest() == other.digest();
  }
};

/// The parts of the key that the world of a planning attempt fixes: its
/// obstacles and bounds (in the frame the roadmap is built in), the car and
/// the collision settings. Computed once per attempt; every roadmap of the
/// attempt adds its own settings (roadmapKey).
struct RoadmapWorldKey {
  std::vector<RoadmapKey::Part> parts;
};

/// SHA-256 of `bytes` as 64 lowercase hex digits (OpenSSL libcrypto): the
/// digest of the key's parts, also a roadmap file's checksum.
std::string sha256Hex(std::string_view bytes);

RoadmapWorldKey roadmapWorldKey(const WorldSpec& world, const CarModel& car, const CollisionConfig& collision);

/// The key of the roadmap CprmRoadmap::build makes with `config` in the
/// world of `world_key`: only the config's sampling settings and seed count
/// (the query's settings, weights and budgets do not change a roadmap).
RoadmapKey roadmapKey(const RoadmapWorldKey& world_key, const CprmConfig& config);

}  // namespace hypark
