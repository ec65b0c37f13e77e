#include "problems/example_problems.h"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "problems/problem_classes.h"

namespace hypark {

namespace {

// A parked car's footprint: centre (cx, cy), heading h.
Obstacle parkedCar(const std::string& id, double cx, double cy, double h) {
  const double half_l = 2.3, half_w = 0.93;
  const double c = std::cos(h), s = std::sin(h);
  Obstacle o{.kind = ObstacleKind::Car, .id = id, .points = {}};
  for (auto [lx, ly] : {std::pair{-half_l, -half_w}, {half_l, -half_w}, {half_l, half_w}, {-half_l, half_w}})
    o.points.push_back({cx + c * lx - s * ly, cy + s * lx + c * ly});
  return o;
}

Obstacle wall(const std::string& id, std::vector<Point2> pts, double width) {
  return Obstacle{.kind = ObstacleKind::Wall, .id = id, .points = std::move(pts), .width_m = width};
}

// Two rows of perpendicular 2.6 m × 5.0 m spaces on either side of a 6.5 m
// aisle; the goal is the free space 3 of the lower row, every other space
// of the lower row and most of the upper row are taken.
PlanProblem perpendicularLot(bool reverse_in) {
  PlanProblem p;
  p.name = reverse_in ? "reverse-in" : "forward-in";
  const double sw = 2.6, sl = 5.0, aisle = 6.5;
  for (int i = 0; i < 7; ++i) {
    const double cx = (i + 0.5) * sw;
    if (i != 3)
      p.world.obstacles.push_back(parkedCar("lower_" + std::to_string(i), cx, -0.5 * sl, 0.5 * std::numbers::pi));
    if (i != 2 && i != 5)
      p.world.obstacles.push_back(
          parkedCar("upper_" + std::to_string(i), cx, aisle + 0.5 * sl, -0.5 * std::numbers::pi));
  }
  p.world.obstacles.push_back(wall("kerb_lower", {{0.0, -sl - 0.15}, {7 * sw, -sl - 0.15}}, 0.3));
  p.world.obstacles.push_back(wall("kerb_upper", {{0.0, aisle + sl + 0.15}, {7 * sw, aisle + sl + 0.15}}, 0.3));
  p.world.bounds = {-6.0, -sl - 0.3, 7 * sw + 6.0, aisle + sl + 0.3};
  p.start = {-2.0, 3.0, 0.0};
  const double gx = 3.5 * sw;
  // Rear bumper (reverse-in) or front bumper (forward-in) 0.3 m short of the kerb.
  p.goal = reverse_in ? Pose2{gx, -sl + 0.3 + p.car.rear_overhang_m, 0.5 * std::numbers::pi}
                      : Pose2{gx, -sl + 0.3 + p.car.wheelbase_m + p.car.front_overhang_m, -0.5 * std::numbers::pi};
  return p;
}

// A street with a kerb, two parked cars 6.6 m apart (bumper to bumper) and
// the car coming from behind in the lane.
PlanProblem parallelSlot() {
  PlanProblem p;
  p.name = "parallel";
  const double gap = 6.6;
  p.world.obstacles.push_back(parkedCar("rear_car", 2.3, 1.2, 0.0));
  p.world.obstacles.push_back(parkedCar("front_car", 4.6 + gap + 2.3, 1.2, 0.0));
  p.world.obstacles.push_back(wall("kerb", {{-4.0, 0.0}, {24.0, 0.0}}, 0.25));
  p.world.obstacles.push_back(wall("far_kerb", {{-4.0, 8.0}, {24.0, 8.0}}, 0.25));
  p.world.bounds = {-4.0, 0.12, 24.0, 7.88};
  p.start = {0.0, 4.3, 0.0};
  // Centred in the gap, 0.25 m from the kerb.
  const double mid = 4.6 + 0.5 * gap;
  p.goal = {mid - 0.5 * p.car.length_m() + p.car.rear_overhang_m, 0.125 + 0.25 + 0.5 * p.car.width_m, 0.0};
  return p;
}

}  // namespace

const std::vector<std::string>& exampleNames() {
  static const std::vector<std::string> names{"reverse-in", "forward-in", "parallel"};
  return names;
}

PlanProblem exampleProblem(const std::string& name) {
  if (name == "reverse-in") return perpendicularLot(true);
  if (name == "forward-in") return perpendicularLot(false);
  if (name == "parallel") return parallelSlot();
  // CLASS-N: instance N of a generated problem class.
  if (const auto dash = name.rfind('-'); dash != std::string::npos && dash + 1 < name.size()) {
    const std::string cls = name.substr(0, dash), n = name.substr(dash + 1);
    const auto& classes = problemClassNames();
    if (std::find(classes.begin(), classes.end(), cls) != classes.end() &&
        n.find_first_not_of("0123456789") == std::string::npos && n.size() <= 9)
      return generatedProblem(cls, std::stoull(n));
  }
  throw std::invalid_argument("unknown example '" + name +
                              "' (expected reverse-in, forward-in, parallel or CLASS-N with CLASS one of "
                              "park-out-wall, open-behind, angled-dividers, large-lot)");
}

}  // namespace hypark
