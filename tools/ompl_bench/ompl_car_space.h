#pragma once

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <memory>

#include "collision/collision_world.h"
#include "core/path.h"
#include "plan/plan_problem.h"

namespace hypark::bench {

/// OMPL's view of a hypark problem: a Reeds–Shepp state space with the car's
/// minimum turning radius (rear axle), bounded by the problem's area, whose
/// state validity and motion checks are hypark's own CollisionWorld. Motions
/// are checked exactly as hypark checks its segments (CollisionWorld::collides
/// on each Reeds–Shepp piece, every point of the car within the collision
/// margin of a checked footprint), so OMPL and hypark plan against the same
/// collision world at the same resolution.
class OmplCarSpace {
 public:
  OmplCarSpace(const PlanProblem& problem, const CollisionConfig& collision = {});
  // The motion validator OMPL holds refers back to this object.
  OmplCarSpace(const OmplCarSpace&) = delete;
  OmplCarSpace& operator=(const OmplCarSpace&) = delete;

  const ompl::base::SpaceInformationPtr& spaceInformation() const { return si_; }
  const ompl::base::ReedsSheppStateSpace& stateSpace() const { return *space_; }
  const CollisionWorld& world() const { return *world_; }

  /// A state of the space at `pose` (owned by the caller via ScopedState).
  ompl::base::ScopedState<ompl::base::ReedsSheppStateSpace> state(const Pose2& pose) const;

  /// The hypark segments OMPL drives from `a` to `b`: the pieces of
  /// ReedsSheppStateSpace::reedsShepp(a, b), which is what OMPL's interpolate() follows.
  std::vector<Segment> motion(const ompl::base::State* a, const ompl::base::State* b) const;

  /// The whole OMPL path as a hypark Path (consecutive states joined as OMPL
  /// joins them), so that it is measured and checked like hypark's own.
  Path toPath(const ompl::geometric::PathGeometric& path) const;

 private:
  double turning_radius_m_;
  std::shared_ptr<ompl::base::ReedsSheppStateSpace> space_;
  std::shared_ptr<const CollisionWorld> world_;
  ompl::base::SpaceInformationPtr si_;
};

/// The rear-axle pose held by an SE(2) state.
Pose2 poseOf(const ompl::base::State* s);

}  // namespace hypark::bench
