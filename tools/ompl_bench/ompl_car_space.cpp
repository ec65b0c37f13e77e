#include "ompl_bench/ompl_car_space.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>

#include <cmath>

namespace hypark::bench {

namespace ob = ompl::base;

Pose2 poseOf(const ob::State* s) {
  const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), normalizeAngle(se2->getYaw())};
}

namespace {

// OMPL's state validity: the grown footprint inside the area and off every obstacle.
class WorldValidityChecker : public ob::StateValidityChecker {
 public:
  WorldValidityChecker(const ob::SpaceInformationPtr& si, std::shared_ptr<const CollisionWorld> world)
      : ob::StateValidityChecker(si), world_(std::move(world)) {}
  bool isValid(const ob::State* s) const override { return !world_->collides(poseOf(s)); }
  double clearance(const ob::State* s) const override { return world_->clearance(poseOf(s)); }

 private:
  std::shared_ptr<const CollisionWorld> world_;
};

// OMPL's motion check, done as hypark checks a path: each Reeds–Shepp piece
// by CollisionWorld's conservative advancement, not by OMPL's fixed-fraction
// sampling of the interpolated states (which on long motions can step over a
// thin obstacle, see ../shared/benchmarks/tpcap/OMPL_BASELINE.md).
class WorldMotionValidator : public ob::MotionValidator {
 public:
  WorldMotionValidator(const ob::SpaceInformationPtr& si, const OmplCarSpace& space)
      : ob::MotionValidator(si), space_(space) {}

  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    for (const Segment& s : space_.motion(a, b))
      if (space_.world().collides(s)) {
        ++invalid_;
        return false;
      }
    ++valid_;
    return true;
  }

  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    const std::vector<Segment> pieces = space_.motion(a, b);
    double total = 0.0;
    for (const Segment& s : pieces) total += s.length_m;
    double driven = 0.0;
    for (const Segment& s : pieces) {
      const double free = space_.world().freeLength_m(s);
      if (free < s.length_m) {
        // freeLength_m is where the first colliding sample lies; back off one
        // sampling step so the reported state itself is valid.
        driven += std::max(0.0, free - space_.world().sampleStep_m(s.curvature));
        last_valid.second = total > 0.0 ? driven / total : 0.0;
        if (last_valid.first) si_->getStateSpace()->interpolate(a, b, last_valid.second, last_valid.first);
        ++invalid_;
        return false;
      }
      driven += s.length_m;
    }
    ++valid_;
    return true;
  }

 private:
  const OmplCarSpace& space_;
};

}  // namespace

OmplCarSpace::OmplCarSpace(const PlanProblem& problem, const CollisionConfig& collision)
    : turning_radius_m_(problem.car.minTurningRadius_m()),
      space_(std::make_shared<ob::ReedsSheppStateSpace>(turning_radius_m_)),
      world_(std::make_shared<const CollisionWorld>(problem.world, problem.car, collision)) {
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, problem.world.bounds.min_x);
  bounds.setHigh(0, problem.world.bounds.max_x);
  bounds.setLow(1, problem.world.bounds.min_y);
  bounds.setHigh(1, problem.world.bounds.max_y);
  space_->setBounds(bounds);
  si_ = std::make_shared<ob::SpaceInformation>(space_);
  si_->setStateValidityChecker(std::make_shared<WorldValidityChecker>(si_, world_));
  si_->setMotionValidator(std::make_shared<WorldMotionValidator>(si_, *this));
  si_->setup();
}

ob::ScopedState<ob::ReedsSheppStateSpace> OmplCarSpace::state(const Pose2& pose) const {
  ob::ScopedState<ob::ReedsSheppStateSpace> s(space_);
  s->setXY(pose.x, pose.y);
  s->setYaw(pose.theta);
  // OMPL's SO(2) range is [-π, π), hypark's (-π, π]: a heading of exactly π
  // (a car facing west) would otherwise be "out of bounds" for OMPL.
  space_->enforceBounds(s.get());
  return s;
}

std::vector<Segment> OmplCarSpace::motion(const ob::State* a, const ob::State* b) const {
  const auto rs = space_->reedsShepp(a, b);
  const double rho = turning_radius_m_;
  std::vector<Segment> out;
  Pose2 at = poseOf(a);
  for (int i = 0; i < 5; ++i) {
    const auto type = rs.type_[i];
    if (type == ob::ReedsSheppStateSpace::RS_NOP) break;
    const double signed_length = rs.length_[i] * rho;
    if (signed_length == 0.0) continue;
    Segment s;
    s.start = at;
    s.length_m = std::abs(signed_length);
    s.gear = signed_length > 0.0 ? Gear::Forward : Gear::Reverse;
    // OMPL's L piece turns the heading by +length in its forward sense and
    // −length in reverse: hypark's +1/ρ steer with dθ/ds = gear·κ.
    s.curvature = type == ob::ReedsSheppStateSpace::RS_LEFT    ? 1.0 / rho
                  : type == ob::ReedsSheppStateSpace::RS_RIGHT ? -1.0 / rho
                                                               : 0.0;
    at = s.end();
    out.push_back(s);
  }
  return out;
}

Path OmplCarSpace::toPath(const ompl::geometric::PathGeometric& path) const {
  Path out;
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    for (const Segment& s : motion(path.getState(i), path.getState(i + 1))) out.append(s);
  return mergeContinuations(out);
}

}  // namespace hypark::bench
