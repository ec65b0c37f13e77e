#include "sumo/world_extraction.h"

#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <algorithm>

#include "core/polygon.h"
#include "sumo/parking_area_xml.h"
#include "sumo/sumo_bridge.h"
#include "support/lot_scenario.h"

namespace hypark {
namespace {

const Obstacle* find(const WorldSpec& w, const std::string& id) {
  for (const Obstacle& o : w.obstacles)
    if (o.id == id) return &o;
  return nullptr;
}

TEST(WorldExtraction, ParkedCarsAndPolygonsBecomeObstacles) {
  const test::LotScenario sc = test::makeLotScenario(
      "  <poly id='building' type='building' color='red' fill='1' shape='150,-30 170,-30 170,-20 150,-20'/>\n"
      "  <poly id='kerb' type='kerb' color='gray' fill='0' lineWidth='0.3' shape='0,-16 200,-16'/>\n"
      "  <poly id='marking' type='parking' color='white' fill='0' shape='100,-5 140,-5'/>\n");
  SumoBridge bridge(sc.sumoArgs());
  ASSERT_TRUE(test::stepUntilParked(bridge.session(), sc)) << "not every car parked";
  WorldExtractionOptions options;
  options.ego_id = "s1";
  options.ignore_polygon_types = {"parking"};
  const WorldSpec w = extractWorld(bridge, options);

  // Every parked car but the ego is a 4.5 m × 1.8 m footprint whose front edge
  // is centred on SUMO's front-bumper position.
  for (const std::string& id : sc.parked_cars) {
    const Obstacle* o = find(w, id);
    if (id == "s1") {
      EXPECT_EQ(o, nullptr) << "the ego is not an obstacle";
      continue;
    }
    ASSERT_NE(o, nullptr) << id;
    EXPECT_EQ(o->kind, ObstacleKind::Car);
    ASSERT_EQ(o->points.size(), 4u);
    EXPECT_NEAR(std::abs(signedArea(o->points)), 4.5 * 1.8, 1e-9);
    const auto front = libsumo::Vehicle::getPosition(id);
    EXPECT_NEAR(0.5 * (o->points[1].x + o->points[2].x), front.x, 1e-9);
    EXPECT_NEAR(0.5 * (o->points[1].y + o->points[2].y), front.y, 1e-9);
  }
  const Obstacle* building = find(w, "building");
  ASSERT_NE(building, nullptr);
  EXPECT_EQ(building->kind, ObstacleKind::Polygon);
  EXPECT_EQ(building->points.size(), 4u);  // SUMO's closing point is dropped
  EXPECT_NEAR(std::abs(signedArea(building->points)), 200.0, 1e-9);
  const Obstacle* kerb = find(w, "kerb");
  ASSERT_NE(kerb, nullptr);
  EXPECT_EQ(kerb->kind, ObstacleKind::Wall);
  EXPECT_DOUBLE_EQ(kerb->width_m, 0.3);
  EXPECT_EQ(find(w, "marking"), nullptr) << "ignored polygon type";
  // Without a boundary polygon: the network's bounding box.
  const auto nb = libsumo::Simulation::getNetBoundary().value;
  EXPECT_DOUBLE_EQ(w.bounds.min_x, nb[0].x);
  EXPECT_DOUBLE_EQ(w.bounds.max_x, nb[1].x);
  options.boundary = std::vector<Point2>{{-5, -40}, {210, 10}};
  const WorldSpec boxed = extractWorld(bridge, options);
  EXPECT_DOUBLE_EQ(boxed.bounds.min_y, -40.0);
  EXPECT_DOUBLE_EQ(boxed.bounds.max_x, 210.0);
}

TEST(WorldExtraction, AFilledPolygonOfZeroAreaIsAWallAlongItsPoints) {
  // A kerb drawn as a filled polygon (three points on a line, SUMO's closing
  // point, a repeated point): no inside, but still in the way.
  const test::LotScenario sc = test::makeLotScenario(
      "  <poly id='line_kerb' type='kerb' color='gray' fill='1' lineWidth='0.25' "
      "shape='10,-16 50,-16 50,-16 90,-16 10,-16'/>\n"
      "  <poly id='post' type='pillar' color='gray' fill='1' shape='120,-20 121,-20 121,-19 121,-19 120,-19'/>\n");
  SumoBridge bridge(sc.sumoArgs());
  ASSERT_TRUE(test::stepUntilParked(bridge.session(), sc));
  const WorldSpec w = extractWorld(bridge, {});
  const Obstacle* kerb = find(w, "line_kerb");
  ASSERT_NE(kerb, nullptr);
  EXPECT_EQ(kerb->kind, ObstacleKind::Wall);
  EXPECT_DOUBLE_EQ(kerb->width_m, 0.25);
  ASSERT_GE(kerb->points.size(), 2u);
  for (const Point2& p : kerb->points) EXPECT_EQ(p.y, -16.0);
  EXPECT_EQ(std::min_element(kerb->points.begin(), kerb->points.end(), [](auto& a, auto& b) { return a.x < b.x; })->x,
            10.0);
  EXPECT_EQ(std::max_element(kerb->points.begin(), kerb->points.end(), [](auto& a, auto& b) { return a.x < b.x; })->x,
            90.0);
  const Obstacle* post = find(w, "post");
  ASSERT_NE(post, nullptr);
  EXPECT_EQ(post->kind, ObstacleKind::Polygon);
  EXPECT_EQ(post->points.size(), 4u) << "the repeated point is dropped";
  EXPECT_NEAR(std::abs(signedArea(post->points)), 1.0, 1e-12);
}

TEST(WorldExtraction, RepeatedPointsOfAWallAreDroppedButItsReturnToTheStartStays) {
  const test::LotScenario sc = test::makeLotScenario(
      "  <poly id='fence' type='kerb' color='gray' fill='0' lineWidth='0.2' "
      "shape='120,-20 120,-20 130,-20 130,-20 130,-25 120,-20'/>\n");
  SumoBridge bridge(sc.sumoArgs());
  ASSERT_TRUE(test::stepUntilParked(bridge.session(), sc));
  const WorldSpec w = extractWorld(bridge, {});
  const Obstacle* fence = find(w, "fence");
  ASSERT_NE(fence, nullptr);
  EXPECT_EQ(fence->kind, ObstacleKind::Wall);
  EXPECT_EQ(fence->points, (std::vector<Point2>{{120, -20}, {130, -20}, {130, -25}, {120, -20}}));
}

TEST(WorldExtraction, AShapeOfOneDistinctPointIsAnInputErrorNamingIt) {
  const test::LotScenario sc =
      test::makeLotScenario("  <poly id='dot' type='pillar' color='gray' fill='1' shape='120,-20 120,-20 120,-20'/>\n");
  SumoBridge bridge(sc.sumoArgs());
  ASSERT_TRUE(test::stepUntilParked(bridge.session(), sc));
  try {
    extractWorld(bridge, {});
    FAIL() << "no error";
  } catch (const SumoInputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"dot\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1 distinct point"), std::string::npos) << e.what();
  }
}

TEST(WorldExtraction, AFilledPolygonThatCrossesItselfIsAnInputErrorNamingIt) {
  // SUMO accepts and draws it; it has no inside to plan around. (In x,y the
  // file check names the file first; this is the guard for converted shapes.)
  const test::LotScenario sc = test::makeLotScenario(
      "  <poly id='bow_tie' type='pillar' color='gray' fill='1' shape='120,-20 122,-18 122,-20 120,-18'/>\n");
  SumoBridge bridge(sc.sumoArgs());
  ASSERT_TRUE(test::stepUntilParked(bridge.session(), sc));
  try {
    extractWorld(bridge, {});
    FAIL() << "no error";
  } catch (const SumoInputError& e) {
    EXPECT_NE(std::string(e.what()).find("\"bow_tie\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("crosses itself"), std::string::npos) << e.what();
  }
}

TEST(SumoSession, ABadFileGivesSumosOwnMessage) {
  try {
    SumoSession sumo({"-n", "/nonexistent/net.xml", "--no-step-log", "true"});
    FAIL() << "expected SumoError";
  } catch (const SumoError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/nonexistent/net.xml"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("Process Error"), std::string::npos) << msg;
  }
}

TEST(SumoSession, OnlyOneAtATime) {
  const test::LotScenario sc = test::makeLotScenario();
  SumoSession first(sc.sumoArgs());
  EXPECT_THROW(SumoSession second(sc.sumoArgs()), SumoError);
  first.step();
  EXPECT_NEAR(first.time_s(), 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(first.stepLength_s(), 0.1);
}

}  // namespace
}  // namespace hypark
