#include "plan/cprm_roadmap.h"

#include "plan/plan_clock.h"
#include "plan/random.h"
#include "plan/roadmap_library.h"

namespace hypark {

CprmRoadmap CprmRoadmap::build(const CollisionWorld& world, const CprmConfig& config) {
  CprmRoadmap rm;
  const auto t0 = Clock::now();
  Rng rng(config.seed);
  rm.control = ControlRoadmap::build(world, config, rng);
  rm.control_ms = msSince(t0);
  rm.approx = ApproximateRoadmap::build(rm.control, world);
  rm.build_ms = msSince(t0);
  return rm;
}

CprmConfig roadmapRoundConfig(const CprmConfig& base, int round) {
  CprmConfig c = base;
  for (int r = 0; r < round; ++r) {
    c.control_nodes_per_100m2 *= 2.0;
    c.max_control_nodes *= 2;
    c.narrow_passage_share = base.grown_narrow_passage_share;
    c.seed = Rng(c.seed ^ 0xA5A5A5A5DEADBEEFull).next();
  }
  return c;
}

RoadmapRounds::RoadmapRounds(const CollisionWorld& world, const CprmConfig& base) : world_(world), base_(base) {}

RoadmapRounds::RoadmapRounds(const CollisionWorld& world, const CprmConfig& base,
                             std::shared_ptr<const CprmRoadmap> first)
    : world_(world), base_(base), rounds_{std::move(first)} {}

RoadmapRounds::RoadmapRounds(const CollisionWorld& world, const CprmConfig& base, RoadmapWorldKey world_key,
                             RoadmapLibrary& library)
    : world_(world), base_(base), world_key_(std::move(world_key)), library_(&library) {}

std::shared_ptr<const CprmRoadmap> RoadmapRounds::round(int r, bool* built) const {
  // Built under the lock: a second run asking for the same round waits
  // for it rather than building it again.
  std::lock_guard<std::mutex> lock(mutex_);
  if (rounds_.size() <= static_cast<std::size_t>(r)) rounds_.resize(static_cast<std::size_t>(r) + 1);
  auto& slot = rounds_[static_cast<std::size_t>(r)];
  if (built) *built = !slot;
  if (slot) return slot;
  const CprmConfig config = roadmapRoundConfig(base_, r);
  if (library_) {
    const RoadmapKey key = roadmapKey(world_key_, config);
    slot = library_->find(key);
    if (built) *built = !slot;
    if (!slot) {
      slot = std::make_shared<const CprmRoadmap>(CprmRoadmap::build(world_, config));
      library_->add(key, slot);
    }
    return slot;
  }
  slot = std::make_shared<const CprmRoadmap>(CprmRoadmap::build(world_, config));
  return slot;
}

}  // namespace hypark
