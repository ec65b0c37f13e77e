// libFuzzer target: the escape search out of tight spots (plan/escape_maneuver.h)
// in small lots of parked cars decoded from the bytes. Every way out it
// returns must start exactly at the pose, join up, keep the car's curvature
// limit and be collision-free, and there are at most max_results of them.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "collision/collision_world.h"
#include "core/car_model.h"
#include "fuzz/expect_input_error.h"
#include "fuzz/fuzz_bytes.h"
#include "plan/escape_maneuver.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hypark;
  fuzz::FuzzBytes in(data, size);
  const CarModel car;
  const double half_side_m = 5.0 + in.byte() % 16;  // a square lot of 10 to 40 m
  WorldSpec world{.obstacles = {}, .bounds = {-half_side_m, -half_side_m, half_side_m, half_side_m}};
  const int cars = in.byte() % 6;
  for (int i = 0; i < cars; ++i) {
    const Pose2 parked{in.within(half_side_m), in.within(half_side_m), normalizeAngle(in.within(4.0))};
    const auto corners = car.footprint(parked);
    world.obstacles.push_back(
        {.kind = ObstacleKind::Car, .id = "car_" + std::to_string(i), .points = {corners.begin(), corners.end()}});
  }
  const Pose2 pose{in.within(half_side_m), in.within(half_side_m), normalizeAngle(in.angle())};
  if (!std::isfinite(pose.theta)) return 0;
  const CollisionWorld collision(world, car);
  // A tenth of the default stroke search: a pocket with room but no way out
  // runs all its expansions (~1 s, too slow for libFuzzer under the
  // sanitizers); a smaller limit keeps every input bounded and runs the same code.
  const EscapeConfig config{.max_stroke_expansions = 300};
  const auto escapes = escapeManeuvers(collision, pose, config);
  if (static_cast<int>(escapes.size()) > config.max_results) fuzz::violated("more escapes than max_results");
  const bool start_free = !collision.collides(pose);
  for (const Path& path : escapes) {
    if (path.empty()) fuzz::violated("an empty escape");
    if (!(path.start() == pose)) fuzz::violated("an escape does not start exactly at the pose");
    for (std::size_t i = 0; i < path.size(); ++i) {
      const Segment& s = path.segments()[i];
      if (!std::isfinite(s.length_m) || !(s.length_m > 0.0)) fuzz::violated("a move of no finite length");
      if (std::abs(s.curvature) > car.maxCurvature() * (1.0 + 1e-12)) fuzz::violated("a move tighter than the car");
      if (i > 0) {
        const Pose2 e = path.segments()[i - 1].end();
        if (std::hypot(e.x - s.start.x, e.y - s.start.y) > 1e-9 ||
            std::abs(normalizeAngle(e.theta - s.start.theta)) > 1e-9)
          fuzz::violated("a move does not start where the previous one ends");
      }
    }
    if (start_free && collision.collides(path)) fuzz::violated("an escape collides");
  }
  return 0;
}
