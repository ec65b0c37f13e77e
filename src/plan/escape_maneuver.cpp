#include "plan/escape_maneuver.h"

#include <cmath>
#include <numbers>

namespace hypark {

namespace {

// Longest collision-free prefix of a full-lock move, found by stepping at the
// collision world's sampling step so the kept prefix is checked as densely as
// any other motion.
double freeLength(const CollisionWorld& world, const Segment& move, double max_length_m) {
  const double step = world.sampleStep_m(move.curvature);
  double s = 0.0;
  Segment probe = move;
  while (s + step <= max_length_m) {
    probe.length_m = s + step;
    if (world.collides(probe.end())) break;
    s += step;
  }
  return s;
}

}  // namespace

std::vector<Path> escapeManeuvers(const CollisionWorld& world, const Pose2& pose, int depth) {
  const double kappa = world.car().maxCurvature();
  const double quarter_turn_m = 0.5 * std::numbers::pi / kappa;
  // Moves shorter than this make no progress worth a cusp.
  const double min_move_m = 0.05;
  std::vector<Path> out;
  for (const Gear first_gear : {Gear::Forward, Gear::Reverse}) {
    for (const double first_steer : {1.0, -1.0}) {
      Path path;
      Pose2 p = pose;
      Gear gear = first_gear;
      double steer = first_steer;
      for (int i = 0; i < depth; ++i) {
        Segment move{.start = p, .length_m = 0.0, .curvature = steer * kappa, .gear = gear};
        move.length_m = freeLength(world, move, quarter_turn_m);
        if (move.length_m < min_move_m) break;
        path.append(move);
        p = move.end();
        gear = opposite(gear);
        steer = -steer;
      }
      if (!path.empty()) out.push_back(std::move(path));
    }
  }
  return out;
}

}  // namespace hypark
