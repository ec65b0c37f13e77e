#pragma once

#include <string>

#include "collision/obstacle.h"
#include "core/car_model.h"

namespace hypark {

/// A single planning query: car, start, goal and the static world.
struct PlanProblem {
  std::string name;
  CarModel car;
  Pose2 start;
  Pose2 goal;
  WorldSpec world;
};

}  // namespace hypark
