#include "app/problem_classes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "plan/random.h"

namespace hypark {

namespace {

constexpr double kHalfPi = 0.5 * std::numbers::pi;

Obstacle box(const std::string& id, ObstacleKind kind, double x0, double y0, double x1, double y1) {
  return Obstacle{.kind = kind, .id = id, .points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// A parked car filling a perpendicular space whose long side runs along y.
Obstacle parkedInSpace(const std::string& id, double cx, double y0, double y1) {
  return box(id, ObstacleKind::Car, cx - 0.93, y0 + 0.25, cx + 0.93, y1 - 0.25);
}

PlanProblem parkOutFacingWall(std::uint64_t seed) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 11);
  PlanProblem p;
  p.name = "park-out-wall-" + std::to_string(seed);
  const double space_w = rng.uniform(2.5, 2.8), space_l = 5.0;
  const double aisle = rng.uniform(5.8, 7.0);
  const int spaces = 9;
  const int ego_space = 2 + static_cast<int>(rng.uniform(0, 5));  // 2..6
  const double length = spaces * space_w;
  // The wall the car faces (y = 0), the spaces below it, the aisle, the
  // opposite row and its wall.
  p.world.obstacles.push_back(box("front_wall", ObstacleKind::Polygon, 0.0, 0.0, length, 0.3));
  const double far_wall = -2 * space_l - aisle;
  p.world.obstacles.push_back(box("back_wall", ObstacleKind::Polygon, 0.0, far_wall - 0.3, length, far_wall));
  for (int i = 0; i <= spaces; i += 2)  // pillars at the front of every second divider
    p.world.obstacles.push_back(
        box("pillar_" + std::to_string(i), ObstacleKind::Polygon, i * space_w - 0.2, -0.8, i * space_w + 0.2, 0.0));
  for (int i = 0; i < spaces; ++i) {
    const double cx = (i + 0.5) * space_w;
    if (i != ego_space && rng.uniform(0, 1) < 0.7)
      p.world.obstacles.push_back(parkedInSpace("row_" + std::to_string(i), cx, -space_l, 0.0));
    if (rng.uniform(0, 1) < 0.6)
      p.world.obstacles.push_back(
          parkedInSpace("opposite_" + std::to_string(i), cx, far_wall, far_wall + space_l));
  }
  p.world.bounds = {0.0, far_wall, length, 0.0};
  const double nose_gap = rng.uniform(0.3, 0.6);
  const double cx = (ego_space + 0.5) * space_w;
  p.start = {cx, -nose_gap - p.car.wheelbase_m - p.car.front_overhang_m, kHalfPi};
  // Down the aisle toward the nearer end, facing the way out.
  const bool east = ego_space >= spaces / 2;
  const double along = rng.uniform(7.0, 10.0);
  const double gx = std::clamp(east ? cx + along : cx - along, 6.0, length - 6.0);
  p.goal = {gx, -space_l - 0.5 * aisle, east ? 0.0 : std::numbers::pi};
  return p;
}

PlanProblem openSpaceBehind(std::uint64_t seed) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 23);
  PlanProblem p;
  p.name = "open-behind-" + std::to_string(seed);
  const double space_w = rng.uniform(2.5, 2.9), space_l = 5.0;
  const double aisle = rng.uniform(6.0, 7.5);
  const double plaza = rng.uniform(14.0, 20.0);  // open ground behind the start
  const int spaces = 6;
  const int goal_space = 1 + static_cast<int>(rng.uniform(0, 3));  // 1..3
  const double row_x0 = plaza;
  const double row_y = 0.5 * aisle;  // the row's aisle edge
  for (int i = 0; i < spaces; ++i)
    if (i != goal_space)
      p.world.obstacles.push_back(parkedInSpace("row_" + std::to_string(i), row_x0 + (i + 0.5) * space_w, row_y,
                                                row_y + space_l));
  const double row_end = row_x0 + spaces * space_w;
  p.world.obstacles.push_back(
      box("row_kerb", ObstacleKind::Polygon, row_x0, row_y + space_l, row_end, row_y + space_l + 0.3));
  p.world.obstacles.push_back(box("far_side", ObstacleKind::Polygon, row_x0, -0.5 * aisle - 0.3, row_end + 6.0,
                                  -0.5 * aisle));
  p.world.bounds = {0.0, -0.5 * aisle - 0.3, row_end + 6.0, row_y + space_l + 0.3};
  const double gx = row_x0 + (goal_space + 0.5) * space_w;
  // Nose out of the space (reverse-in), rear bumper 0.3 m short of the kerb.
  p.goal = {gx, row_y + space_l - 0.3 - p.car.rear_overhang_m, -kHalfPi};
  // Just past the space, in the aisle, facing away from the plaza.
  p.start = {gx + rng.uniform(2.0, 5.0), rng.uniform(-0.8, 0.3), rng.uniform(-0.1, 0.1)};
  return p;
}

}  // namespace

const std::vector<std::string>& problemClassNames() {
  static const std::vector<std::string> names{"park-out-wall", "open-behind"};
  return names;
}

PlanProblem generatedProblem(const std::string& problem_class, std::uint64_t seed) {
  if (problem_class == "park-out-wall") return parkOutFacingWall(seed);
  if (problem_class == "open-behind") return openSpaceBehind(seed);
  throw std::invalid_argument("unknown problem class '" + problem_class + "' (expected park-out-wall or open-behind)");
}

}  // namespace hypark
