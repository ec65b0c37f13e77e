#include "plan/roadmap_library.h"

#include <algorithm>

namespace hypark {

std::shared_ptr<const CprmRoadmap> RoadmapLibrary::find(const RoadmapKey& key) const {
  const std::string d = key.digest();
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::lower_bound(digests_.begin(), digests_.end(), d);
  if (it == digests_.end() || *it != d) return nullptr;
  return entries_[static_cast<std::size_t>(it - digests_.begin())].roadmap;
}

void RoadmapLibrary::add(const RoadmapKey& key, std::shared_ptr<const CprmRoadmap> roadmap) {
  const std::string d = key.digest();
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::lower_bound(digests_.begin(), digests_.end(), d);
  if (it != digests_.end() && *it == d) return;
  const auto at = it - digests_.begin();
  entries_.insert(entries_.begin() + at, Entry{key, std::move(roadmap)});
  digests_.insert(it, d);
}

std::vector<RoadmapLibrary::Entry> RoadmapLibrary::entries() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_;
}

std::size_t RoadmapLibrary::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.size();
}

std::string RoadmapLibrary::mismatch(const RoadmapKey& key) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (entries_.empty()) return "it holds no roadmap";
  const Entry* closest = nullptr;
  std::size_t best = 0;
  for (const Entry& e : entries_) {
    std::size_t same = 0;
    for (std::size_t i = 0; i < std::min(e.key.parts.size(), key.parts.size()); ++i)
      if (e.key.parts[i].name == key.parts[i].name && e.key.parts[i].digest == key.parts[i].digest) ++same;
    if (!closest || same > best) {
      closest = &e;
      best = same;
    }
  }
  const std::string part = closest->key.firstDifference(key);
  if (part.empty()) return "";
  if (part == "parts") return "its key lists other parts";
  return "key part \"" + part + "\" differs";
}

}  // namespace hypark
