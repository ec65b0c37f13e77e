#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "collision/collision_world.h"
#include "plan/approximate_roadmap.h"
#include "plan/control_roadmap.h"
#include "plan/planner_config.h"
#include "plan/roadmap_key.h"

namespace hypark {

/// One C-PRM roadmap: the control roadmap and the approximate roadmap built
/// from it. A value: it depends only on the collision world, the car and the
/// sampling settings of the config (seed, densities, narrow-passage share,
/// connection radius and neighbours), and is only read once built, so any
/// number of queries (the k runs of a hybrid plan, replans, the next car)
/// may share it.
struct CprmRoadmap {
  ControlRoadmap control;
  ApproximateRoadmap approx;
  double control_ms{0.0};  ///< time to build the control roadmap
  double build_ms{0.0};    ///< time to build both

  static CprmRoadmap build(const CollisionWorld& world, const CprmConfig& config);
};

/// The config of the r-th roadmap of a run (r = 0 is `base` itself): each
/// further one twice as dense as the one before, its samples half aimed at
/// narrow passages, from a distinct seed stream.
CprmConfig roadmapRoundConfig(const CprmConfig& base, int round);

class RoadmapLibrary;

/// The roadmaps of one query's rounds, built on first request and shared by
/// the runs of the query. Thread-safe; what a round holds does not depend on
/// which run asks first.
class RoadmapRounds {
 public:
  RoadmapRounds(const CollisionWorld& world, const CprmConfig& base);
  /// A first roadmap built elsewhere (a loaded or reused one) as round 0.
  RoadmapRounds(const CollisionWorld& world, const CprmConfig& base, std::shared_ptr<const CprmRoadmap> first);
  /// Rounds looked up in `library` by their key (`world_key` plus the round's
  /// settings) before they are built, and added to it when built here.
  RoadmapRounds(const CollisionWorld& world, const CprmConfig& base, RoadmapWorldKey world_key,
                RoadmapLibrary& library);

  /// `built` (when given) is set to whether this call built it.
  std::shared_ptr<const CprmRoadmap> round(int r, bool* built = nullptr) const;

 private:
  const CollisionWorld& world_;
  CprmConfig base_;
  RoadmapWorldKey world_key_;
  RoadmapLibrary* library_{nullptr};
  mutable std::mutex mutex_;
  mutable std::vector<std::shared_ptr<const CprmRoadmap>> rounds_;
};

}  // namespace hypark
