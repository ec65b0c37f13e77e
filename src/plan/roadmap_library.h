#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "plan/cprm_roadmap.h"
#include "plan/roadmap_key.h"

namespace hypark {

/// Roadmaps by their key (RoadmapKey), kept across queries: a plan finds the
/// roadmaps it needs here and adds those it builds, so a replan, the next car
/// in the lot or a plan loaded from a roadmap file (hypark roadmap build)
/// does not build them again. Thread-safe: the k runs of a plan share one.
class RoadmapLibrary {
 public:
  struct Entry {
    RoadmapKey key;
    std::shared_ptr<const CprmRoadmap> roadmap;
  };

  /// The roadmap with this key, or null.
  std::shared_ptr<const CprmRoadmap> find(const RoadmapKey& key) const;
  /// Adds `roadmap` under `key` (a key already held keeps its roadmap: both are equal).
  void add(const RoadmapKey& key, std::shared_ptr<const CprmRoadmap> roadmap);
  /// Every roadmap, in the order of their keys' digests (independent of
  /// which thread added which first, so a file written from it is too).
  std::vector<Entry> entries() const;
  std::size_t size() const;

  /// Why no roadmap here has `key`, in one phrase: the first differing part
  /// against the held roadmap that agrees with `key` in the most parts, e.g.
  /// "key part \"seed\" differs"; "it holds no roadmap" when empty.
  std::string mismatch(const RoadmapKey& key) const;

 private:
  mutable std::mutex mutex_;
  std::vector<Entry> entries_;  // sorted by key digest
  std::vector<std::string> digests_;
};

}  // namespace hypark
