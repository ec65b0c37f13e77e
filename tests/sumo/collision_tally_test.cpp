#include "sumo/collision_tally.h"

#include <gtest/gtest.h>

#include "sumo/sumo_bridge.h"

namespace hypark {
namespace {

Footprint box(double x0, double y0, double x1, double y1) { return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}}; }

// Entering the static world counts once per entry; each vehicle and each
// SUMO report counts once over the run.
TEST(CollisionTally, CountsEachCollisionOnce) {
  CollisionTally tally;
  RunOutcome outcome;
  const Footprint ego = box(0, 0, 4, 2);
  const std::vector<MovingVehicle> around{{"a", box(3, 1, 7, 3), 0, 0}, {"b", box(10, 0, 14, 2), 0, 0}};
  RunStep first;
  tally.checkOwn(true, ego, around, outcome, first);
  EXPECT_EQ(first.events, (std::vector<std::string>{"collision static", "collision a"}));
  RunStep second;
  tally.checkOwn(true, ego, around, outcome, second);  // still in: nothing new
  EXPECT_TRUE(second.events.empty());
  RunStep out, back;
  tally.checkOwn(false, ego, {}, outcome, out);
  tally.checkOwn(true, ego, {}, outcome, back);  // in again: a second static collision
  EXPECT_EQ(back.events, (std::vector<std::string>{"collision static"}));
  EXPECT_EQ(outcome.collisions_hypark, 3);

  RunStep sumo;
  tally.countSumo({{"ego", "x"}, {"y", "ego"}, {"ego", "x"}, {"p", "q"}}, "ego", outcome, sumo);
  EXPECT_EQ(sumo.events, (std::vector<std::string>{"sumo_collision x", "sumo_collision y"}));
  EXPECT_EQ(outcome.collisions_sumo, 2);
}

}  // namespace
}  // namespace hypark
