#pragma once

#include "collision/moving_vehicle.h"

namespace hypark::test {

/// An axis-aligned footprint centred on (cx, cy), corners counter-clockwise
/// from rear-right for a car heading +x (as CarModel::footprint gives them).
inline Footprint box(double cx, double cy, double half_x, double half_y) {
  return {Point2{cx - half_x, cy - half_y},
          {cx + half_x, cy - half_y},
          {cx + half_x, cy + half_y},
          {cx - half_x, cy + half_y}};
}

}  // namespace hypark::test
