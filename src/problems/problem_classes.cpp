#include "problems/problem_classes.h"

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
      p.world.obstacles.push_back(parkedInSpace("opposite_" + std::to_string(i), cx, far_wall, far_wall + space_l));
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
      p.world.obstacles.push_back(
          parkedInSpace("row_" + std::to_string(i), row_x0 + (i + 0.5) * space_w, row_y, row_y + space_l));
  const double row_end = row_x0 + spaces * space_w;
  p.world.obstacles.push_back(
      box("row_kerb", ObstacleKind::Polygon, row_x0, row_y + space_l, row_end, row_y + space_l + 0.3));
  p.world.obstacles.push_back(
      box("far_side", ObstacleKind::Polygon, row_x0, -0.5 * aisle - 0.3, row_end + 6.0, -0.5 * aisle));
  p.world.bounds = {0.0, -0.5 * aisle - 0.3, row_end + 6.0, row_y + space_l + 0.3};
  const double gx = row_x0 + (goal_space + 0.5) * space_w;
  // Nose out of the space (reverse-in), rear bumper 0.3 m short of the kerb.
  p.goal = {gx, row_y + space_l - 0.3 - p.car.rear_overhang_m, -kHalfPi};
  // Just past the space, in the aisle, facing away from the plaza.
  p.start = {gx + rng.uniform(2.0, 5.0), rng.uniform(-0.8, 0.3), rng.uniform(-0.1, 0.1)};
  return p;
}

// A rectangle of length `len` and width `wid` whose near short side is
// centred on `at`, running along heading h.
Obstacle strip(const std::string& id, ObstacleKind kind, const Point2& at, double h, double len, double wid) {
  const double c = std::cos(h), s = std::sin(h), hw = 0.5 * wid;
  Obstacle o{.kind = kind, .id = id, .points = {}};
  for (auto [lx, ly] : {std::pair{0.0, -hw}, {len, -hw}, {len, hw}, {0.0, hw}})
    o.points.push_back({at.x + c * lx - s * ly, at.y + s * lx + c * ly});
  return o;
}

PlanProblem angledDividers(std::uint64_t seed) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 37);
  PlanProblem p;
  p.name = "angled-dividers-" + std::to_string(seed);
  const double alpha = rng.uniform(50.0, 65.0) * std::numbers::pi / 180.0;  // spaces to the aisle
  const double aisle = rng.uniform(5.0, 6.0), depth = 5.0, space_w = rng.uniform(2.45, 2.6), divider = 0.3;
  const double pitch = space_w / std::sin(alpha);  // along the aisle
  const int spaces = 18;
  const double x0 = 3.0, rows_end = x0 + spaces * pitch + depth * std::cos(alpha);
  const double length = rows_end + 14.0;  // the turning area at the far end
  // Beyond the back of the spaces, where a tilted car's rear corner reaches.
  const double half = 0.5 * aisle, outer = half + depth * std::sin(alpha) + space_w * std::cos(alpha) + 0.3;
  const int goal_space = spaces - 2 - static_cast<int>(rng.uniform(0, 4));  // near the far end
  for (const int side : {1, -1}) {
    const double h = side * alpha;
    for (int i = 0; i <= spaces; ++i)
      p.world.obstacles.push_back(strip((side > 0 ? "divider_n" : "divider_s") + std::to_string(i),
                                        ObstacleKind::Polygon, {x0 + i * pitch, side * half}, h, depth, divider));
    for (int i = 0; i < spaces; ++i) {
      if (side > 0 && i == goal_space) continue;
      if (rng.uniform(0, 1) > 0.75) continue;
      // A parked car centred in its space.
      const Point2 mouth{x0 + (i + 0.5) * pitch, side * half};
      const Point2 back{mouth.x + 0.3 * std::cos(h), mouth.y + 0.3 * std::sin(h)};
      p.world.obstacles.push_back(
          strip((side > 0 ? "car_n" : "car_s") + std::to_string(i), ObstacleKind::Car, back, h, 4.4, 1.8));
    }
  }
  // A round island in the turning area (the car turns round it).
  const Point2 island{rows_end + 7.0, 0.0};
  Obstacle ring{.kind = ObstacleKind::Polygon, .id = "island", .points = {}};
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * std::numbers::pi * k / 16;
    ring.points.push_back({island.x + 2.0 * std::cos(a), island.y + 2.0 * std::sin(a)});
  }
  p.world.obstacles.push_back(ring);
  p.world.bounds = {0.0, -outer, length, outer};
  // The goal: forward into the free space, centred between its dividers.
  const Point2 mouth{x0 + (goal_space + 0.5) * pitch, half};
  const Point2 centre{mouth.x + 0.5 * depth * std::cos(alpha), mouth.y + 0.5 * depth * std::sin(alpha)};
  const double off = p.car.centerOffset_m();
  p.goal = {centre.x - off * std::cos(alpha), centre.y - off * std::sin(alpha), alpha};
  p.start = {1.5, rng.uniform(-0.5, 0.5), 0.0};
  return p;
}

PlanProblem largeLot(std::uint64_t seed) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 53);
  PlanProblem p;
  p.name = "large-lot-" + std::to_string(seed);
  const double space_w = 2.6, depth = 5.0, aisle = rng.uniform(6.0, 7.0);
  const int per_row = 14, blocks = 3;  // double rows, back to back
  const double x0 = 9.0, x1 = x0 + per_row * space_w, width = x1 + 9.0;
  // From the bottom: aisle, double row, aisle, ..., aisle, a single top row.
  double y = 0.0;
  std::vector<double> row_y;  // lower edge of each row of spaces
  y += aisle;
  for (int b = 0; b < blocks; ++b) {
    row_y.push_back(y);
    row_y.push_back(y + depth);
    y += 2 * depth + aisle;
  }
  row_y.push_back(y);  // the top row, against the far wall
  const double height = y + depth + 0.3;
  const int goal_row = static_cast<int>(row_y.size()) - 1;
  const int goal_space = per_row - 2 - static_cast<int>(rng.uniform(0, 4));
  for (std::size_t r = 0; r < row_y.size(); ++r)
    for (int i = 0; i < per_row; ++i) {
      if (static_cast<int>(r) == goal_row && i == goal_space) continue;
      if (rng.uniform(0, 1) > 0.8) continue;
      p.world.obstacles.push_back(parkedInSpace("car_" + std::to_string(r) + "_" + std::to_string(i),
                                                x0 + (i + 0.5) * space_w, row_y[r], row_y[r] + depth));
    }
  for (int b = 0; b < blocks; ++b)  // the kerb between the two halves of a double row
    p.world.obstacles.push_back(box("kerb_" + std::to_string(b), ObstacleKind::Polygon, x0, row_y[2 * b] + depth - 0.1,
                                    x1, row_y[2 * b] + depth + 0.1));
  p.world.bounds = {0.0, 0.0, width, height};
  // Start in the bottom aisle at the left; goal reversed into a space of the
  // top row at the right: round the ends of every double row.
  p.start = {2.5 + rng.uniform(0, 2), 0.5 * aisle, 0.0};
  const double gx = x0 + (goal_space + 0.5) * space_w;
  p.goal = {gx, row_y[static_cast<std::size_t>(goal_row)] + depth - 0.3 - p.car.rear_overhang_m, -kHalfPi};
  return p;
}

}  // namespace

const std::vector<std::string>& problemClassNames() {
  static const std::vector<std::string> names{"park-out-wall", "open-behind", "angled-dividers", "large-lot"};
  return names;
}

PlanProblem generatedProblem(const std::string& problem_class, std::uint64_t seed) {
  if (problem_class == "park-out-wall") return parkOutFacingWall(seed);
  if (problem_class == "open-behind") return openSpaceBehind(seed);
  if (problem_class == "angled-dividers") return angledDividers(seed);
  if (problem_class == "large-lot") return largeLot(seed);
  throw std::invalid_argument("unknown problem class '" + problem_class +
                              "' (expected park-out-wall, open-behind, angled-dividers or large-lot)");
}

}  // namespace hypark
