#include "collision/collision_world.h"

#include <gtest/gtest.h>

#include <numbers>
#include <thread>

#include "collision/convex_decomposition.h"
#include "core/path.h"
#include "core/polygon.h"

namespace hypark {
namespace {

constexpr double kPi = std::numbers::pi;

WorldSpec openWorld() { return WorldSpec{.obstacles = {}, .bounds = {-50, -50, 50, 50}}; }

Obstacle box(const std::string& id, double x0, double y0, double x1, double y1) {
  return Obstacle{.kind = ObstacleKind::Polygon, .id = id, .points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

TEST(CollisionWorld, OverlappingAndSeparatedFootprints) {
  WorldSpec w = openWorld();
  w.obstacles.push_back(box("b", 5, -1, 6, 1));
  const CollisionWorld world(w, CarModel{});
  // The front bumper is 3.76 m ahead of the rear axle.
  EXPECT_FALSE(world.collides(Pose2{0, 0, 0}));                     // bumper at x = 3.76
  EXPECT_TRUE(world.collides(Pose2{1.3, 0, 0}));                    // bumper at 5.06: inside
  EXPECT_FALSE(world.collides(Pose2{5.5, 1.0 + 0.971 + 0.03, 0}));  // alongside, 3 cm gap
  EXPECT_TRUE(world.collides(Pose2{5.5, 1.0 + 0.971 + 0.01, 0}));   // 1 cm gap < 2 cm margin
  EXPECT_FALSE(world.collidesExact(Pose2{5.5, 1.0 + 0.971 + 0.01, 0}));
  EXPECT_TRUE(world.collides(Pose2{5.5, 0, kPi / 2}));
}

TEST(CollisionWorld, BlockerOfNamesTheObstacleOrTheBounds) {
  WorldSpec w;
  w.bounds = {-20, -20, 20, 20};
  w.obstacles.push_back({.kind = ObstacleKind::Polygon, .id = "pillar", .points = {{5, -1}, {6, -1}, {6, 1}, {5, 1}}});
  w.obstacles.push_back({.kind = ObstacleKind::Wall, .id = "", .points = {{-10, 8}, {10, 8}}, .width_m = 0.2});
  const CollisionWorld world(w, CarModel{}, CollisionConfig{});
  EXPECT_EQ(world.blockerOf({4.0, 0.0, 0.0}, false), "obstacle \"pillar\"");
  EXPECT_EQ(world.blockerOf({0.0, 8.0, 0.0}, false), "obstacle obstacles[1]");
  EXPECT_EQ(world.blockerOf({18.0, 0.0, 0.0}, false), "the bounds");
  EXPECT_EQ(world.blockerOf({-5.0, 0.0, 0.0}, false), "");
}

TEST(CollisionWorld, BoundsAreChecked) {
  const CollisionWorld world(WorldSpec{.obstacles = {}, .bounds = {0, 0, 10, 5}}, CarModel{});
  EXPECT_FALSE(world.collides(Pose2{2, 2.5, 0}));
  EXPECT_TRUE(world.collides(Pose2{7, 2.5, 0}));  // bumper at 10.76
  EXPECT_TRUE(world.collides(Pose2{2, 0.9, 0}));  // side below y = 0
}

TEST(CollisionWorld, NonConvexPolygonNotchIsFree) {
  // A U-shaped obstacle; the car parks inside the U without touching it.
  WorldSpec w = openWorld();
  w.obstacles.push_back(Obstacle{.kind = ObstacleKind::Polygon,
                                 .id = "u",
                                 .points = {{0, 0}, {8, 0}, {8, 4}, {7, 4}, {7, 1}, {1, 1}, {1, 4}, {0, 4}}});
  const std::size_t pieces = convexPieces(w.obstacles[0].points).size();
  EXPECT_GT(pieces, 1u);
  const CollisionWorld world(w, CarModel{});
  EXPECT_EQ(world.pieceCount(), pieces);
  EXPECT_FALSE(world.collides(Pose2{2.1, 2.5, 0}));  // car spans x 1.17..5.86, y 1.53..3.47
  EXPECT_TRUE(world.collides(Pose2{2.1, 1.5, 0}));   // its side dips into the bottom bar
  EXPECT_TRUE(world.collides(Pose2{0.5, 2.5, 0}));   // its rear is in the left arm
}

TEST(CollisionWorld, ConvexPiecesCoverThePolygonArea) {
  const std::vector<Point2> poly{{0, 0}, {6, 0}, {6, 5}, {3, 2}, {0, 5}};
  double sum = 0.0;
  for (const auto& piece : convexPieces(poly)) {
    EXPECT_TRUE(isConvexPolygon(piece));
    sum += std::abs(signedArea(piece));
  }
  EXPECT_NEAR(sum, std::abs(signedArea(poly)), 1e-9);
}

// A point just inside the circle traced by the outer front corner of a
// turning car is covered by the body only for a moment: coarse samples miss it.
Point2 justInsideOuterCorner(const CarModel& car, const Segment& arc, double s, double inset_m) {
  const Pose2 p = arc.poseAt(s);
  const double left = arc.curvature > 0 ? 1.0 : -1.0;
  const Point2 centre{p.x - left * std::sin(p.theta) / std::abs(arc.curvature),
                      p.y + left * std::cos(p.theta) / std::abs(arc.curvature)};
  const Point2 corner = car.footprint(p)[arc.curvature > 0 ? 1 : 2];  // front-right for a left turn
  const double r = std::hypot(corner.x - centre.x, corner.y - centre.y);
  const double k = (r - inset_m) / r;
  return {centre.x + k * (corner.x - centre.x), centre.y + k * (corner.y - centre.y)};
}

TEST(CollisionWorld, ThinWallBetweenTwoSamplesIsFound) {
  // A 1 mm thick, 2 cm long wall just inside the outer corner's circle of a
  // right turn; samples every 10 cm all miss it.
  const CarModel car;
  const Segment arc{.start = {0, 0, 0}, .length_m = 2.0, .curvature = -car.maxCurvature(), .gear = Gear::Forward};
  const Point2 c = justInsideOuterCorner(car, arc, 1.05, 0.002);
  const Pose2 at = arc.poseAt(1.05);
  const Point2 along{std::cos(at.theta) * 0.01, std::sin(at.theta) * 0.01};
  WorldSpec w = openWorld();
  w.obstacles.push_back(Obstacle{.kind = ObstacleKind::Wall,
                                 .id = "wire",
                                 .points = {{c.x - along.x, c.y - along.y}, {c.x + along.x, c.y + along.y}},
                                 .width_m = 0.001});
  const CollisionWorld world(w, car);
  for (int i = 0; i <= 20; ++i) EXPECT_FALSE(world.collidesExact(arc.poseAt(0.1 * i))) << i;
  EXPECT_TRUE(world.collides(arc));
  // The same motion without the wall is free: the check is not just pessimistic.
  EXPECT_FALSE(CollisionWorld(openWorld(), car).collides(arc));
}

TEST(CollisionWorld, TinyPostSweptByTheCornerOnAReverseArc) {
  const CarModel car;
  const Segment arc{.start = {0, 0, 0.7}, .length_m = 3.0, .curvature = car.maxCurvature(), .gear = Gear::Reverse};
  const Point2 c = justInsideOuterCorner(car, arc, 1.525, 0.003);
  WorldSpec w = openWorld();
  w.obstacles.push_back(box("post", c.x - 0.001, c.y - 0.001, c.x + 0.001, c.y + 0.001));
  const CollisionWorld world(w, car);
  for (int i = 0; i <= 12; ++i) EXPECT_FALSE(world.collidesExact(arc.poseAt(0.25 * i))) << i;
  EXPECT_TRUE(world.collides(arc));
  EXPECT_LT(world.sampleStep_m(car.maxCurvature()), world.sampleStep_m(0.0));
}

TEST(CollisionWorld, DiscAndSweptDisc) {
  WorldSpec w = openWorld();
  w.obstacles.push_back(box("b", -0.5, 2, 0.5, 3));
  const CollisionWorld world(w, CarModel{});
  EXPECT_FALSE(world.discCollides({0, 0}, 1.0));
  EXPECT_TRUE(world.discCollides({0, 1.2}, 1.0));
  EXPECT_TRUE(world.discSweepCollides({-5, 1.5}, {5, 1.5}, 1.0));
  EXPECT_FALSE(world.discSweepCollides({-5, 0.5}, {5, 0.5}, 1.0));
  EXPECT_TRUE(world.discCollides({49.5, 0}, 1.0));  // leaves the bounds
}

TEST(CollisionWorld, ClearanceIsTheFootprintDistance) {
  WorldSpec w = openWorld();
  w.obstacles.push_back(box("b", 5, -1, 6, 1));
  const CollisionWorld world(w, CarModel{});
  EXPECT_NEAR(world.clearance(Pose2{0, 0, 0}), 5.0 - 3.76, 1e-4);
  EXPECT_DOUBLE_EQ(world.clearance(Pose2{1.5, 0, 0}), 0.0);
  // Without obstacles the bounds are still there: 50 − 3.76 m ahead is the nearest.
  const CollisionWorld empty(openWorld(), CarModel{});
  EXPECT_NEAR(empty.clearance(Pose2{0, 0, 0}), 50.0 - 3.76, 1e-12);
  EXPECT_TRUE(std::isinf(empty.obstacleClearance(Pose2{0, 0, 0})));
}

TEST(CollisionWorld, ClearanceNearTheBoundsIsTheDistanceToThem) {
  // Obstacles far away (≥ 80 m): the nearest thing the car must not touch is the bounds.
  WorldSpec w = openWorld();
  w.obstacles.push_back(box("far", -45, -45, -40, -40));
  const CollisionWorld world(w, CarModel{});
  const CarModel car;
  // Front bumper at 45 + 3.76 = 48.76: 1.24 m from max_x = 50.
  EXPECT_NEAR(world.clearance(Pose2{45, 0, 0}), 1.24, 1e-12);
  EXPECT_NEAR(world.boundsClearance(Pose2{45, 0, 0}), 1.24, 1e-12);
  EXPECT_GT(world.obstacleClearance(Pose2{45, 0, 0}), 80.0);
  // Side on: the left side at 48 + 0.971 is 1.029 m from max_y.
  EXPECT_NEAR(world.clearance(Pose2{0, 48, 0}), 50.0 - 48.0 - 0.5 * car.width_m, 1e-12);
  // Reversed towards min_x: the rear bumper 0.929 m behind the axle.
  EXPECT_NEAR(world.clearance(Pose2{-48, 0, 0}), 2.0 - car.rear_overhang_m, 1e-12);
  // Rotated 45°: the nearest corner decides.
  const Pose2 diagonal{44, 44, kPi / 4};
  double corner_gap = 1e9;
  for (const Point2& c : car.footprint(diagonal)) corner_gap = std::min({corner_gap, 50.0 - c.x, 50.0 - c.y});
  EXPECT_NEAR(world.clearance(diagonal), corner_gap, 1e-12);
  // Touching or poking out: 0, like an overlap.
  EXPECT_EQ(world.clearance(Pose2{50.0 - 3.76, 0, 0}), 0.0);
  EXPECT_EQ(world.clearance(Pose2{48, 0, 0}), 0.0);
  // Near an obstacle it is the obstacle's distance again.
  EXPECT_NEAR(world.clearance(Pose2{-38.0 + car.rear_overhang_m, -42.5, 0}), 2.0, 1e-4);
  // The free distance for conservative advancement is the same less the margin.
  EXPECT_NEAR(world.freeDistance_m(Pose2{45, 0, 0}), 1.24 - world.margin_m(), 1e-12);
}

TEST(CollisionWorld, ConcurrentQueriesAgreeWithSerialOnes) {
  WorldSpec w = openWorld();
  for (int i = 0; i < 30; ++i)
    w.obstacles.push_back(box(std::string("b").append(std::to_string(i)), -40 + 2.7 * i, 0, -39 + 2.7 * i, 2));
  const CollisionWorld world(w, CarModel{});
  std::vector<Pose2> poses;
  for (int i = 0; i < 4000; ++i) poses.push_back({-45 + 0.0225 * i, std::fmod(0.37 * i, 6.0) - 3.0, 0.01 * i});
  std::vector<char> serial(poses.size()), parallel(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) serial[i] = world.collides(poses[i]);
  std::thread t1([&] {
    for (std::size_t i = 0; i < poses.size(); i += 2) parallel[i] = world.collides(poses[i]);
  });
  std::thread t2([&] {
    for (std::size_t i = 1; i < poses.size(); i += 2) parallel[i] = world.collides(poses[i]);
  });
  t1.join();
  t2.join();
  EXPECT_EQ(serial, parallel);
  EXPECT_GT(std::count(serial.begin(), serial.end(), 1), 100);
}

}  // namespace
}  // namespace hypark
