// A lot's roadmap is a value keyed by what it depends on (DESIGN.md,
// "Roadmap reuse"): the key names each part, a library hands a roadmap to
// every later plan in the lot, and vehicles standing for now are lazy
// obstacles on top of it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "plan/maneuver_planner.h"
#include "plan/roadmap_key.h"
#include "plan/roadmap_library.h"
#include "support/planner_runs.h"

namespace hypark {
namespace {

using test::aroundTwoBlocks;

RoadmapKey keyOf(const PlanProblem& p, const HybridConfig& c) { return firstRoadmapKey(p, c); }

TEST(RoadmapKey, EqualForTheSameLotWhateverTheStartGoalOrQuerySettings) {
  const PlanProblem p = aroundTwoBlocks();
  const HybridConfig c = test::hybridRuns(3, 6);
  PlanProblem other_ends = p;
  other_ends.start = {-15, 2, 0.3};
  other_ends.goal = {15, -3, 1.0};
  HybridConfig other_query = c;
  other_query.k = 1;
  other_query.cprm.weights.cusp = 7.0;
  other_query.cprm.start_goal_radius_m = 5.0;
  other_query.cprm.time_budget_ms = 10.0;
  EXPECT_EQ(keyOf(p, c), keyOf(other_ends, c));
  EXPECT_EQ(keyOf(p, c), keyOf(p, other_query));
  EXPECT_EQ(keyOf(p, c).digest().size(), 64u);
  EXPECT_EQ(keyOf(p, c).firstDifference(keyOf(other_ends, c)), "");
  std::vector<std::string> names;
  for (const RoadmapKey::Part& part : keyOf(p, c).parts) names.push_back(part.name);
  EXPECT_EQ(names, (std::vector<std::string>{"format", "obstacles", "bounds", "car", "collision", "roadmap settings",
                                             "seed"}));
}

TEST(RoadmapKey, EachPartItDependsOnChangesItAndIsNamed) {
  const PlanProblem p = aroundTwoBlocks();
  const HybridConfig c = test::hybridRuns(3, 6);
  const RoadmapKey base = keyOf(p, c);
  auto expectDiffers = [&](const PlanProblem& q, const HybridConfig& d, const std::string& part) {
    const RoadmapKey k = keyOf(q, d);
    EXPECT_FALSE(k == base) << part;
    EXPECT_NE(k.digest(), base.digest()) << part;
    EXPECT_EQ(base.firstDifference(k), part);
  };
  // One coordinate a picometre away. (One step of the double grid at 6 m
  // can vanish in the lot frame, 26 m from the corner: then the roadmap is
  // the same too, and so is the key, which is taken in that frame.)
  PlanProblem moved = p;
  moved.world.obstacles[1].points[2].x = 6.0 + 1e-12;
  expectDiffers(moved, c, "obstacles");
  PlanProblem bounds = p;  // the same lower corner (the frame), a wider lot
  bounds.world.bounds.max_x = 21;
  expectDiffers(bounds, c, "bounds");
  PlanProblem car = p;
  car.car.width_m = 1.9;
  expectDiffers(car, c, "car");
  HybridConfig margin = c;
  margin.cprm.collision_margin_m = 0.03;
  expectDiffers(p, margin, "collision");
  HybridConfig density = c;
  density.cprm.control_nodes_per_100m2 = 60.0;
  expectDiffers(p, density, "roadmap settings");
  HybridConfig radius = c;
  radius.cprm.connect_radius_m = 8.0;
  expectDiffers(p, radius, "roadmap settings");
  HybridConfig seed = c;
  seed.cprm.seed = 4;
  expectDiffers(p, seed, "seed");
}

TEST(RoadmapLibrary, NamesTheFirstDifferingPartOfTheClosestRoadmap) {
  const PlanProblem p = aroundTwoBlocks();
  RoadmapLibrary library;
  EXPECT_EQ(library.mismatch(keyOf(p, test::cprmOnly(1))), "it holds no roadmap");
  const PlanResult r = planManeuver(p, test::cprmOnly(1), nullptr, &library);
  ASSERT_TRUE(r.solved()) << r.reason;
  ASSERT_GE(library.size(), 1u);
  EXPECT_TRUE(library.find(keyOf(p, test::cprmOnly(1))));
  EXPECT_FALSE(library.find(keyOf(p, test::cprmOnly(2))));
  EXPECT_EQ(library.mismatch(keyOf(p, test::cprmOnly(2))), "key part \"seed\" differs");
  PlanProblem car = p;
  car.car.wheelbase_m = 2.7;
  EXPECT_EQ(library.mismatch(keyOf(car, test::cprmOnly(1))), "key part \"car\" differs");
}

TEST(RoadmapReuse, AnotherStartInTheLotReusesTheRoadmapsAndPlansAsIfBuiltFresh) {
  const PlanProblem first = aroundTwoBlocks();
  PlanProblem second = first;  // the next car: another start and goal in the same lot
  second.start = {-15, -8, 0.0};
  second.goal = {15, 8, std::numbers::pi};
  for (const int k : {1, 4}) {
    const HybridConfig c = test::hybridRuns(5, k, 1);
    RoadmapLibrary library;
    const PlanResult a = planManeuver(first, c, nullptr, &library);
    test::expectValid(first, a, "first");
    EXPECT_TRUE(test::builtARoadmap(a));
    const std::size_t built = library.size();
    EXPECT_GE(built, static_cast<std::size_t>(k));  // one per run at least
    const PlanResult b = planManeuver(second, c, nullptr, &library);
    test::expectValid(second, b, "second, reused roadmaps");
    EXPECT_FALSE(test::builtARoadmap(b)) << "k = " << k;
    EXPECT_EQ(library.size(), built);
    // The same plan as on roadmaps of its own, and again on the reused ones.
    test::expectSamePlanBits(b, planManeuver(second, c), "reused vs built fresh, k = " + std::to_string(k));
    test::expectSamePlanBits(b, planManeuver(second, c, nullptr, &library), "reused twice, k = " + std::to_string(k));
  }
}

TEST(RoadmapReuse, AStandingBoxAcrossTheOnlyWayIsALazyObstacleNeverDrivenThrough) {
  const PlanProblem lot = aroundTwoBlocks();
  const HybridConfig c = test::cprmOnly(2);
  RoadmapLibrary library;
  const PlanResult open = planManeuver(lot, c, nullptr, &library);
  test::expectValid(lot, open, "the lot without the box");
  const auto first = library.find(firstRoadmapKey(lot, c));
  ASSERT_TRUE(first);
  // A car standing in the 4 m column between the blocks, where the plan
  // drove: across the whole way (a 1.4 m gap is left), or leaving a way past it.
  const std::vector<std::pair<double, bool>> boxes{{0.6, false}, {-0.9, true}};
  for (const auto& [right_x, passable] : boxes) {
    const Obstacle box{.kind = ObstacleKind::Car,
                       .id = "standing",
                       .points = {{-2, -2.5}, {right_x, -2.5}, {right_x, 2.5}, {-2, 2.5}}};
    PlanProblem blocked = lot;
    blocked.lazy_obstacles.push_back(box);
    const std::string label = "box to x = " + std::to_string(right_x);
    const test::PathCheck through = test::checkPath(open.path, blocked);
    ASSERT_FALSE(through.ok) << label << ": the box must stand in the open plan's way";
    const PlanResult r = planManeuver(blocked, c, nullptr, &library);
    // The lot's roadmap is queried as it is, not rebuilt around the box
    // (when it holds no way past it, denser rounds are added, as always).
    EXPECT_EQ(library.find(firstRoadmapKey(blocked, c)), first) << label;
    EXPECT_EQ(firstRoadmapKey(blocked, c), firstRoadmapKey(lot, c)) << label << ": a lazy obstacle is not in the key";
    if (passable) {
      test::expectValid(blocked, r, label);  // around it: the checker sees the box too
    } else {
      EXPECT_FALSE(r.solved()) << label;
      EXPECT_TRUE(r.status == PlanStatus::NoPath || r.status == PlanStatus::BudgetExhausted) << toString(r.status);
    }
    // The box in the static world gives the same answer: lazy or not, it is an obstacle.
    PlanProblem fixed = lot;
    fixed.world.obstacles.push_back(box);
    EXPECT_EQ(planManeuver(fixed, c).solved(), r.solved()) << label;
  }
}

}  // namespace
}  // namespace hypark
