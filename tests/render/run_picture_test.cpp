// The run pictures drawn from a small hand-built RunRecord (no SUMO): what
// is in force at a time, the executed path and trail, the other vehicles,
// the legend, the animation's timing, and the frame times.
#include "render/run_picture.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hypark {
namespace {

Obstacle box(const std::string& id, double x0, double y0) {
  return {.kind = ObstacleKind::Polygon, .id = id, .points = {{x0, y0}, {x0 + 1, y0}, {x0 + 1, y0 + 1}, {x0, y0 + 1}}};
}

Footprint square(double x, double y) { return {{{x, y}, {x + 2, y}, {x + 2, y + 1}, {x, y + 1}}}; }

/// A run from t = 1 s to 3 s: take-over and the first world and plan at 1 s,
/// a second world at 2.05 s, steps every 0.1 s driving the ego 2 m/s along x
/// from (2, 5); car_a is near until 2.0 s, car_b from 2.1 s on.
RunRecord smallRun() {
  RunRecord run;
  run.header.scenario.emplace().name = "small_lot";
  const WorldSpec w1{.obstacles = {box("box_a", 10, 1)}, .bounds = {0, 0, 20, 10}};
  const WorldSpec w2{.obstacles = {box("box_b", 12, 1)}, .bounds = {0, 0, 20, 10}};
  run.worlds = {{.t_s = 1.0, .world = w1}, {.t_s = 2.05, .world = w2}};
  TakeOver take_over;
  take_over.t_s = 1.0;
  take_over.start = {2, 5, 0};
  take_over.goal = {15, 8, 0};
  run.take_over = take_over;
  PlanResult result;
  result.status = PlanStatus::Solved;
  result.path.append(Segment{.start = {2, 5, 0}, .length_m = 6.0, .curvature = 0.0, .gear = Gear::Forward});
  result.path.append(Segment{.start = result.path.end(), .length_m = 3.0, .curvature = 0.0, .gear = Gear::Reverse});
  result.input_paths = {result.path, result.path};
  LoggedPlan plan;
  plan.t_s = 1.0;
  plan.problem.name = "small_lot";
  plan.problem.start = {2, 5, 0};
  plan.problem.goal = {15, 8, 0};
  plan.problem.world = w1;
  plan.result = result;
  run.plans = {plan};
  for (int k = 1; k <= 20; ++k) {
    RunStep s;
    s.t_s = 1.0 + 0.1 * k;
    s.commanded = {2.0 + 0.2 * k, 5.0, 0.0};
    s.reported = s.commanded;
    s.nearby = {{.id = k <= 10 ? "car_a" : "car_b", .footprint = square(5, 1)}};
    s.holding = k == 15;
    run.steps.push_back(s);
  }
  RunOutcome& outcome = run.outcome.emplace();
  outcome.status = RunStatus::Parked;
  outcome.length_m = 4.0;
  outcome.maneuver_s = 2.0;
  outcome.yield_s = 0.1;
  return run;
}

/// Parses a picture; a failure names pugixml's reason.
pugi::xml_document parse(const std::string& svg) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_string(svg.c_str());
  EXPECT_TRUE(ok) << ok.description();
  return doc;
}

pugi::xml_node byId(const pugi::xml_document& doc, const std::string& id) {
  return doc.select_node(("//*[@id='" + id + "']").c_str()).node();
}

std::vector<std::string> vehicleIds(const pugi::xml_document& doc) {
  std::vector<std::string> ids;
  for (const pugi::xpath_node& n : doc.select_nodes("//*[@class='vehicle']"))
    ids.push_back(n.node().attribute("id").value());
  return ids;
}

std::size_t pointCount(const pugi::xml_node& n) {
  std::istringstream in(n.attribute("points").value());
  std::size_t count = 0;
  for (std::string p; in >> p;) ++count;
  return count;
}

// The mean SVG y of a polygon's points.
double meanY(const pugi::xml_node& n) {
  std::istringstream in(n.attribute("points").value());
  double sum = 0;
  int count = 0;
  for (std::string p; in >> p; ++count) sum += std::stod(p.substr(p.find(',') + 1));
  return sum / count;
}

TEST(RunSpan, FromTheTakeOverToTheLastStep) {
  const RunSpan span = runSpan(smallRun());
  EXPECT_NEAR(span.begin_s, 1.0, 1e-12);
  EXPECT_NEAR(span.end_s, 3.0, 1e-9);
  EXPECT_TRUE(span.contains(3.0000000001));  // logged rounding
  EXPECT_FALSE(span.contains(3.01));
  EXPECT_FALSE(span.contains(0.99));
}

TEST(RunSpan, NothingToDrawThrows) { EXPECT_THROW(runSpan(RunRecord{}), std::invalid_argument); }

TEST(RunPicture, ParsesAndHasEveryGroup) {
  const auto doc = parse(renderRunSvg(smallRun(), 3.0));
  for (const char* id : {"world", "plan", "input-paths", "hybrid-path", "start-goal", "ego-trail", "executed-path",
                         "vehicles", "ego", "legend", "outcome", "time"})
    EXPECT_TRUE(byId(doc, id)) << id;
  EXPECT_FALSE(byId(doc, "sumo-driven-path"));  // hypark drove throughout
}

TEST(RunPicture, HybridPathOnePolylinePerGearRunInputsThin) {
  const auto doc = parse(renderRunSvg(smallRun(), 3.0));
  const auto gear_runs = byId(doc, "hybrid-path").select_nodes("polyline");
  ASSERT_EQ(gear_runs.size(), 2u);
  EXPECT_STREQ(gear_runs[0].node().attribute("stroke").value(), "#1f6fd1");  // forward blue
  EXPECT_STREQ(gear_runs[1].node().attribute("stroke").value(), "#f08c00");  // reverse orange
  EXPECT_EQ(byId(doc, "hybrid-path").select_nodes("circle").size(), 1u);     // the cusp
  EXPECT_EQ(byId(doc, "input-paths").select_nodes("polyline").size(), 2u);
}

TEST(RunPicture, VehiclesOfTheStepAtOrJustBeforeT) {
  EXPECT_EQ(vehicleIds(parse(renderRunSvg(smallRun(), 1.55))), std::vector<std::string>{"vehicle-car_a"});
  EXPECT_EQ(vehicleIds(parse(renderRunSvg(smallRun(), 2.5))), std::vector<std::string>{"vehicle-car_b"});
  EXPECT_TRUE(vehicleIds(parse(renderRunSvg(smallRun(), 1.0))).empty());  // before the first step
}

TEST(RunPicture, VehicleLabelledWithItsId) {
  const auto doc = parse(renderRunSvg(smallRun(), 1.5));
  EXPECT_STREQ(byId(doc, "vehicle-car_a").child("text").text().get(), "car_a");
}

TEST(RunPicture, WorldInForceAtT) {
  auto obstacle = [](double t) {
    return std::string(
        parse(renderRunSvg(smallRun(), t)).select_node("//*[@id='world']/polygon/title").node().text().get());
  };
  EXPECT_EQ(obstacle(2.0), "box_a");
  EXPECT_EQ(obstacle(2.05), "box_b");
  EXPECT_EQ(obstacle(3.0), "box_b");
}

TEST(RunPicture, ExecutedPathHoldsTheStepsUpToT) {
  EXPECT_EQ(pointCount(byId(parse(renderRunSvg(smallRun(), 3.0)), "executed-path")), 20u);
  EXPECT_EQ(pointCount(byId(parse(renderRunSvg(smallRun(), 1.5)), "executed-path")), 5u);
}

TEST(RunPicture, TrailEveryMetre) {
  // 20 steps of 0.2 m: outlines at 0.2 (the first step), 1.2, 2.2, 3.2 m along.
  EXPECT_EQ(byId(parse(renderRunSvg(smallRun(), 3.0)), "ego-trail").select_nodes("polygon").size(), 4u);
  RunPictureOptions every_2m;
  every_2m.trail_spacing_m = 2.0;
  EXPECT_EQ(byId(parse(renderRunSvg(smallRun(), 3.0, every_2m)), "ego-trail").select_nodes("polygon").size(), 2u);
}

TEST(RunPicture, EgoAtTMovesAlongTheSteps) {
  auto egoX = [](double t) {
    std::istringstream in(byId(parse(renderRunSvg(smallRun(), t)), "ego").attribute("points").value());
    std::string first;
    in >> first;
    return std::stod(first.substr(0, first.find(',')));
  };
  // 24 px/m: from t = 1.5 to 2.5 s the ego moved 2 m.
  EXPECT_NEAR(egoX(2.5) - egoX(1.5), 2.0 * 24.0, 0.02);
}

TEST(RunPicture, YGrowsUpwards) {
  // The goal (y = 8) is above the start (y = 5): smaller SVG y.
  const auto doc = parse(renderRunSvg(smallRun(), 3.0));
  const auto polygons = byId(doc, "start-goal").select_nodes("polygon");
  ASSERT_EQ(polygons.size(), 2u);
  EXPECT_NEAR(meanY(polygons[0].node()) - meanY(polygons[1].node()), 3.0 * 24.0, 0.05);
}

TEST(RunPicture, SameViewAtEveryTime) {
  const auto a = parse(renderRunSvg(smallRun(), 1.0)), b = parse(renderRunSvg(smallRun(), 3.0));
  EXPECT_STREQ(a.child("svg").attribute("viewBox").value(), b.child("svg").attribute("viewBox").value());
}

TEST(RunPicture, LegendHasTheOutcomeAndT) {
  const auto doc = parse(renderRunSvg(smallRun(), 2.5));
  const std::string time = byId(doc, "time").text().get();
  EXPECT_STREQ(byId(doc, "outcome").text().get(), "small_lot — parked");
  EXPECT_STREQ(byId(doc, "metrics").text().get(),
               "length 4.00 m, 0 cusps, maneuver 2.00 s, yield 0.10 s, 0 replans, collisions 0 hypark / 0 SUMO");
  EXPECT_NE(time.find("t = 2.50 s (run 1.00–3.00 s)"), std::string::npos) << time;
  EXPECT_NE(time.find("plan 1 of 1: solved"), std::string::npos) << time;
}

TEST(RunPicture, LegendSaysWhenHolding) {
  const std::string time = byId(parse(renderRunSvg(smallRun(), 2.5)), "time").text().get();
  EXPECT_NE(time.find("holding for traffic"), std::string::npos) << time;
  EXPECT_EQ(std::string(byId(parse(renderRunSvg(smallRun(), 2.6)), "time").text().get()).find("holding"),
            std::string::npos);
}

TEST(RunPicture, OutsideTheRunThrows) {
  EXPECT_THROW(renderRunSvg(smallRun(), 3.5), std::invalid_argument);
  EXPECT_THROW(renderRunSvg(smallRun(), 0.5), std::invalid_argument);
}

TEST(RunPicture, HandBackDashedAndArrivedEgoNotDrawn) {
  RunRecord run = smallRun();
  for (std::size_t k = 10; k < run.steps.size(); ++k) {
    run.steps[k].sumo_driven = true;
    run.steps[k].reported = {run.steps[k].commanded.x, 6.0, 0.0};
  }
  run.steps.back().arrived = true;
  const auto doc = parse(renderRunSvg(run, 3.0));
  // Hypark's 10 poses; SUMO's line starts at hypark's last and holds 9 reported ones.
  EXPECT_EQ(pointCount(byId(doc, "executed-path")), 10u);
  EXPECT_EQ(pointCount(byId(doc, "sumo-driven-path")), 10u);
  EXPECT_FALSE(byId(doc, "ego"));
  EXPECT_TRUE(byId(parse(renderRunSvg(run, 2.9)), "ego"));
}

TEST(RunPicture, PlanLogRendersThePlanOnly) {
  RunRecord plan_log;
  plan_log.plans = smallRun().plans;
  plan_log.plans[0].t_s = 0.0;
  const RunSpan span = runSpan(plan_log);
  EXPECT_EQ(span.begin_s, 0.0);
  EXPECT_EQ(span.end_s, 0.0);
  const auto doc = parse(renderRunSvg(plan_log, 0.0));
  EXPECT_EQ(byId(doc, "hybrid-path").select_nodes("polyline").size(), 2u);
  EXPECT_STREQ(doc.select_node("//*[@id='world']/polygon/title").node().text().get(), "box_a");
  EXPECT_FALSE(byId(doc, "ego"));
  EXPECT_TRUE(vehicleIds(doc).empty());
  EXPECT_EQ(pointCount(byId(doc, "executed-path")), 0u);
  EXPECT_STREQ(byId(doc, "outcome").text().get(), "small_lot — plan log, no simulation");
  EXPECT_FALSE(byId(doc, "metrics"));
}

TEST(RunPicture, OddIdsAreEscapedAndMadeValidIds) {
  RunRecord run = smallRun();
  run.steps.back().nearby[0].id = "a&b<'c\"";
  run.header.scenario->name = "lot <1> & co";
  const auto doc = parse(renderRunSvg(run, 3.0));
  const pugi::xml_node v = byId(doc, "vehicle-a_b__c_");
  ASSERT_TRUE(v);
  EXPECT_STREQ(v.child("text").text().get(), "a&b<'c\"");
  EXPECT_STREQ(byId(doc, "outcome").text().get(), "lot <1> & co — parked");
}

TEST(FrameTimes, EveryIntervalAndTheEnd) {
  const std::vector<double> t = frameTimes({1.0, 3.0}, 0.5);
  ASSERT_EQ(t.size(), 5u);
  for (std::size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], 1.0 + 0.5 * static_cast<double>(i), 1e-12);
  const std::vector<double> odd = frameTimes({1.0, 3.2}, 0.5);
  ASSERT_EQ(odd.size(), 6u);
  EXPECT_NEAR(odd.back(), 3.2, 1e-12);
  EXPECT_EQ(frameTimes({0.0, 0.0}, 0.5).size(), 1u);
  EXPECT_THROW(frameTimes({0.0, 1.0}, 0.0), std::invalid_argument);
}

TEST(RunAnimation, LastsTheRunInRealTime) {
  const auto doc = parse(renderRunAnimation(smallRun()));
  const auto animations = doc.select_nodes("//*[local-name()='animate']");
  ASSERT_FALSE(animations.empty());
  for (const pugi::xpath_node& a : animations) {
    EXPECT_STREQ(a.node().attribute("dur").value(), "2.000s");
    EXPECT_STREQ(a.node().attribute("fill").value(), "freeze");
  }
}

TEST(RunAnimation, EgoTakesEveryStep) {
  const auto doc = parse(renderRunAnimation(smallRun()));
  const pugi::xml_node moves = byId(doc, "ego").select_node("animate[@attributeName='points']").node();
  ASSERT_TRUE(moves);
  EXPECT_STREQ(moves.attribute("calcMode").value(), "discrete");
  const std::string times = moves.attribute("keyTimes").value();
  // The start at 0, then the 20 steps: 0.1 s of 2 s is 0.05.
  EXPECT_EQ(std::count(times.begin(), times.end(), ';'), 20);
  EXPECT_EQ(times.substr(0, 11), "0;0.050000;");
  EXPECT_EQ(times.substr(times.size() - 8), "1.000000");
}

TEST(RunAnimation, VehiclesShownWhileNear) {
  const auto doc = parse(renderRunAnimation(smallRun()));
  EXPECT_EQ(vehicleIds(doc), (std::vector<std::string>{"vehicle-car_a", "vehicle-car_b"}));
  const pugi::xml_node a = byId(doc, "vehicle-car_a").select_node("animate[@attributeName='visibility']").node();
  const pugi::xml_node b = byId(doc, "vehicle-car_b").select_node("animate[@attributeName='visibility']").node();
  // car_a from its first step (1.1 s) until car_b's first (2.1 s); car_b from then to the end.
  EXPECT_STREQ(a.attribute("values").value(), "hidden;visible;hidden");
  EXPECT_STREQ(a.attribute("keyTimes").value(), "0.000000;0.050000;0.550000");
  EXPECT_STREQ(b.attribute("values").value(), "hidden;visible");
  EXPECT_STREQ(b.attribute("keyTimes").value(), "0.000000;0.550000");
  EXPECT_STREQ(byId(doc, "vehicle-car_b").attribute("visibility").value(), "hidden");  // for viewers without SMIL
}

TEST(RunAnimation, WorldsAndPlansWhileInForce) {
  const auto doc = parse(renderRunAnimation(smallRun()));
  const pugi::xml_node w0 = byId(doc, "world-0").child("animate"), w1 = byId(doc, "world-1").child("animate");
  EXPECT_STREQ(w0.attribute("values").value(), "visible;hidden");
  EXPECT_STREQ(w0.attribute("keyTimes").value(), "0.000000;0.525000");
  EXPECT_STREQ(w1.attribute("values").value(), "hidden;visible");
  EXPECT_TRUE(byId(doc, "plan-0"));
  EXPECT_TRUE(byId(doc, "clock"));
}

TEST(RunAnimation, PlanLogHasNothingToAnimate) {
  RunRecord plan_log;
  plan_log.plans = smallRun().plans;
  EXPECT_THROW(renderRunAnimation(plan_log), std::invalid_argument);
}

}  // namespace
}  // namespace hypark
