#include "io/proto_convert.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>

#include "io/input_error.h"
#include "plan/cost_model.h"

namespace hypark {
namespace {

// Values that a lossy conversion (float, text with too few digits, a local
// frame shift) would change.
constexpr double kFar = 1234567890.123456789;
constexpr double kThird = 1.0 / 3.0;
constexpr double kTiny = std::numeric_limits<double>::denorm_min();
const double kNegZero = -0.0;

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

#define EXPECT_SAME(a, b) EXPECT_TRUE(same((a), (b))) << #a " = " << (a) << " vs " #b " = " << (b)

void expectSame(const Pose2& a, const Pose2& b) {
  EXPECT_SAME(a.x, b.x);
  EXPECT_SAME(a.y, b.y);
  EXPECT_SAME(a.theta, b.theta);
}

void expectSame(const Path& a, const Path& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Segment& s = a.segments()[i];
    const Segment& t = b.segments()[i];
    expectSame(s.start, t.start);
    EXPECT_SAME(s.length_m, t.length_m);
    EXPECT_SAME(s.curvature, t.curvature);
    EXPECT_EQ(s.gear, t.gear);
  }
}

void expectSame(const PathMetrics& a, const PathMetrics& b) {
  EXPECT_SAME(a.length_m, b.length_m);
  EXPECT_EQ(a.cusps, b.cusps);
  EXPECT_SAME(a.reverse_length_m, b.reverse_length_m);
  EXPECT_SAME(a.max_abs_curvature, b.max_abs_curvature);
  EXPECT_SAME(a.smoothness, b.smoothness);
  EXPECT_SAME(a.min_clearance_m, b.min_clearance_m);
  EXPECT_SAME(a.live_lane_intrusion_m, b.live_lane_intrusion_m);
}

void expectSame(const Obstacle& a, const Obstacle& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.id, b.id);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_SAME(a.points[i].x, b.points[i].x);
    EXPECT_SAME(a.points[i].y, b.points[i].y);
  }
  EXPECT_SAME(a.width_m, b.width_m);
}

void expectSame(const WorldSpec& a, const WorldSpec& b) {
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) expectSame(a.obstacles[i], b.obstacles[i]);
  EXPECT_SAME(a.bounds.min_x, b.bounds.min_x);
  EXPECT_SAME(a.bounds.min_y, b.bounds.min_y);
  EXPECT_SAME(a.bounds.max_x, b.bounds.max_x);
  EXPECT_SAME(a.bounds.max_y, b.bounds.max_y);
}

/// Through the wire: serialize and parse, as a log does.
template <typename M>
M wire(const M& m) {
  M out;
  EXPECT_TRUE(out.ParseFromString(m.SerializeAsString()));
  return out;
}

Path samplePath() {
  return Path(
      {Segment{.start = {kFar, -kFar, std::numbers::pi}, .length_m = kThird, .curvature = 0.0, .gear = Gear::Forward},
       Segment{.start = {kFar + 0.1, kNegZero, -kThird}, .length_m = 2.5, .curvature = -0.3326, .gear = Gear::Reverse},
       Segment{.start = {kTiny, 1e-300, 3.0}, .length_m = 1e-12, .curvature = 1.0 / 3.006, .gear = Gear::Forward}});
}

WorldSpec sampleWorld() {
  WorldSpec w;
  w.obstacles.push_back({ObstacleKind::Polygon, "poly", {{0, 0}, {kThird, 0}, {kThird, kFar}}, 0.0});
  w.obstacles.push_back({ObstacleKind::Wall, "kerb", {{-1, kNegZero}, {5, 1e-17}}, 0.15});
  w.obstacles.push_back({ObstacleKind::Car, "veh.7", {{0, 0}, {4.5, 0}, {4.5, 1.8}, {0, 1.8}}, 0.0});
  w.bounds = {-kFar, kNegZero, kFar, 1e300};
  return w;
}

TEST(ProtoConvert, PoseRoundTripsBitForBit) {
  for (const Pose2& p : {Pose2{kFar, -kFar, std::numbers::pi}, Pose2{kNegZero, kTiny, -kThird}, Pose2{}}) {
    expectSame(fromProto(wire(toProto(p))), p);
  }
  // -0.0 survives the wire (proto3 only skips an all-zero bit pattern).
  EXPECT_TRUE(std::signbit(fromProto(wire(toProto(Pose2{kNegZero, 0, 0}))).x));
}

TEST(ProtoConvert, SegmentAndPathRoundTrip) {
  const Path p = samplePath();
  for (const Segment& s : p.segments()) EXPECT_EQ(fromProto(wire(toProto(s))), s);
  expectSame(fromProto(wire(toProto(p))), p);
  EXPECT_TRUE(fromProto(wire(toProto(Path{}))).empty());
  EXPECT_EQ(toProto(Gear::Forward), pb::FORWARD);
  EXPECT_EQ(toProto(Gear::Reverse), pb::REVERSE);
}

TEST(ProtoConvert, VehicleRoundTrips) {
  const CarModel car{.wheelbase_m = kThird,
                     .front_overhang_m = kNegZero,
                     .rear_overhang_m = 0.929,
                     .width_m = 1.942,
                     .max_steer_rad = 0.75};
  const CarModel back = fromProto(wire(toProto(car)));
  EXPECT_SAME(back.wheelbase_m, car.wheelbase_m);
  EXPECT_SAME(back.front_overhang_m, car.front_overhang_m);
  EXPECT_SAME(back.rear_overhang_m, car.rear_overhang_m);
  EXPECT_SAME(back.width_m, car.width_m);
  EXPECT_SAME(back.max_steer_rad, car.max_steer_rad);
}

TEST(ProtoConvert, ObstaclesAndWorldRoundTrip) {
  const WorldSpec w = sampleWorld();
  for (const Obstacle& o : w.obstacles) expectSame(fromProto(wire(toProto(o))), o);
  expectSame(fromProto(wire(toProto(w))), w);
  EXPECT_EQ(toProto(w.obstacles[0]).kind(), pb::Obstacle::POLYGON);
  EXPECT_EQ(toProto(w.obstacles[1]).kind(), pb::Obstacle::WALL);
  EXPECT_EQ(toProto(w.obstacles[2]).kind(), pb::Obstacle::CAR);
}

TEST(ProtoConvert, PlanProblemRoundTrips) {
  PlanProblem p;
  p.name = "Case1 ünïcode";
  p.car.width_m = 2.0 + kThird;
  p.start = {kFar, 2.0, -std::numbers::pi / 3};
  p.goal = {kNegZero, kTiny, std::numbers::pi};
  p.world = sampleWorld();
  p.live_lanes = {LaneStrip{"westbound_0", {{kFar, 1.6 + kThird}, {kNegZero, kTiny}}, 1.6 + kThird},
                  LaneStrip{":c_3_0", {{0.0, 0.0}, {1.0, 1.0}, {2.0, 1.5}}, 1.5}};
  p.lazy_obstacles = {sampleWorld().obstacles[2]};  // a vehicle standing for now (hypark run)
  const PlanProblem back = fromProto(wire(toProto(p)));
  EXPECT_EQ(back.name, p.name);
  EXPECT_SAME(back.car.width_m, p.car.width_m);
  expectSame(back.start, p.start);
  expectSame(back.goal, p.goal);
  expectSame(back.world, p.world);
  EXPECT_EQ(back.live_lanes, p.live_lanes);  // exact: doubles are copied bit for bit
  EXPECT_SAME(back.live_lanes[0].centreline[1].x, kNegZero);
  ASSERT_EQ(back.lazy_obstacles.size(), 1u);
  expectSame(back.lazy_obstacles[0], p.lazy_obstacles[0]);
}

TEST(ProtoConvert, AbsentVehicleIsTheTpcapCar) {
  pb::PlanRequest m;
  m.mutable_start()->set_x(1.0);
  const PlanProblem p = fromProto(m);
  EXPECT_EQ(p.car.wheelbase_m, CarModel{}.wheelbase_m);
  EXPECT_EQ(p.car.max_steer_rad, CarModel{}.max_steer_rad);
}

TEST(ProtoConvert, MetricsCarryTheCost) {
  const PathMetrics m{.length_m = kThird,
                      .cusps = 3,
                      .reverse_length_m = kFar,
                      .max_abs_curvature = 0.3326,
                      .smoothness = kTiny,
                      .min_clearance_m = std::numeric_limits<double>::infinity(),
                      .live_lane_intrusion_m = 0.56 + kThird};
  const pb::PathMetrics pm = wire(toProto(m, 42.0 + kThird));
  expectSame(fromProto(pm), m);
  EXPECT_SAME(pm.cost(), 42.0 + kThird);
}

PlanResult sampleResult(PlanStatus status) {
  PlanResult r;
  r.status = status;
  r.reason = "lazy search exhausted after 12 iterations";
  r.path = samplePath();
  r.metrics = computeMetrics(r.path);
  r.cost = 17.25 + kThird;
  r.plan_ms = 93.0 + kThird;
  r.timings = {{"roadmap", 12.5}, {"query", kThird}, {"hybridize", 0.0}};
  r.roadmap = RoadmapStats{.control_nodes = 1200,
                           .control_edges = 9001,
                           .nodes = 18002,
                           .edges = 123456,
                           .lazy_iterations = 7,
                           .edges_checked = 314,
                           .edges_rejected = 27};
  r.input_paths = {samplePath(), reversed(samplePath())};
  r.input_metrics = {computeMetrics(r.input_paths[0]), computeMetrics(r.input_paths[1])};
  r.input_costs = {20.0 + kThird, kFar};
  return r;
}

void expectSame(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.reason, b.reason);
  expectSame(a.path, b.path);
  expectSame(a.metrics, b.metrics);
  EXPECT_SAME(a.cost, b.cost);
  EXPECT_SAME(a.plan_ms, b.plan_ms);
  ASSERT_EQ(a.timings.size(), b.timings.size());
  for (std::size_t i = 0; i < a.timings.size(); ++i) {
    EXPECT_EQ(a.timings[i].phase, b.timings[i].phase);
    EXPECT_SAME(a.timings[i].ms, b.timings[i].ms);
  }
  EXPECT_EQ(a.roadmap.control_nodes, b.roadmap.control_nodes);
  EXPECT_EQ(a.roadmap.control_edges, b.roadmap.control_edges);
  EXPECT_EQ(a.roadmap.nodes, b.roadmap.nodes);
  EXPECT_EQ(a.roadmap.edges, b.roadmap.edges);
  EXPECT_EQ(a.roadmap.lazy_iterations, b.roadmap.lazy_iterations);
  EXPECT_EQ(a.roadmap.edges_checked, b.roadmap.edges_checked);
  EXPECT_EQ(a.roadmap.edges_rejected, b.roadmap.edges_rejected);
  ASSERT_EQ(a.input_paths.size(), b.input_paths.size());
  for (std::size_t i = 0; i < a.input_paths.size(); ++i) expectSame(a.input_paths[i], b.input_paths[i]);
  ASSERT_EQ(a.input_metrics.size(), b.input_metrics.size());
  for (std::size_t i = 0; i < a.input_metrics.size(); ++i) expectSame(a.input_metrics[i], b.input_metrics[i]);
  ASSERT_EQ(a.input_costs.size(), b.input_costs.size());
  for (std::size_t i = 0; i < a.input_costs.size(); ++i) EXPECT_SAME(a.input_costs[i], b.input_costs[i]);
}

TEST(ProtoConvert, PlanResultRoundTripsForEveryStatus) {
  for (PlanStatus st : {PlanStatus::Solved, PlanStatus::StartInCollision, PlanStatus::GoalInCollision,
                        PlanStatus::NoPath, PlanStatus::BudgetExhausted}) {
    SCOPED_TRACE(toString(st));
    const PlanResult r = sampleResult(st);
    const pb::PlanResult m = wire(toProto(r));
    EXPECT_EQ(m.solved(), st == PlanStatus::Solved);
    EXPECT_EQ(m.status(), toString(st));
    expectSame(fromProto(m), r);
  }
  expectSame(fromProto(wire(toProto(PlanResult{}))), PlanResult{});
}

TEST(ProtoConvert, StatusFromFlagWhenTheStringIsAbsent) {
  pb::PlanResult m;
  m.set_solved(true);
  EXPECT_EQ(fromProto(m).status, PlanStatus::Solved);
  m.set_solved(false);
  EXPECT_EQ(fromProto(m).status, PlanStatus::NoPath);
}

TEST(ProtoConvert, PlannerConfigRoundTrips) {
  HybridConfig c;
  c.k = 5;
  c.threads = 3;
  c.state_spacing_m = 0.75 + kThird;
  c.crossover_radius_m = 7.5;
  c.crossovers_per_path = 5;
  c.hybrid_rounds = 2;
  c.cprm.seed = 0xFFFF'FFFF'FFFF'FFF1ull;  // needs all 64 bits
  c.cprm.time_budget_ms = 250.0 + kThird;
  c.cprm.control_nodes_per_100m2 = 31.5;
  c.cprm.max_control_nodes = 777;
  c.cprm.connect_radius_m = 9.0 + kThird;
  c.cprm.max_neighbours = 21;
  c.cprm.start_goal_radius_m = 13.25;
  c.cprm.start_goal_candidates = 44;
  c.cprm.collision_margin_m = 0.015;
  c.cprm.escape_depth = 9;
  c.cprm.tight_clearance_m = 0.45 + kThird;
  c.cprm.roadmap_rounds = 5;
  c.cprm.tight_margin_m = 0.004 + kThird;
  c.cprm.weights = CostWeights{.length_per_m = 1.5,
                               .cusp = kThird,
                               .reverse_per_m = 0.0,
                               .smooth_per_inv_m = 2.0,
                               .clearance_per_m = 3.0,
                               .safe_distance_m = 0.45,
                               .live_lane_per_m = 2.0 + kThird};
  c.cprm.weights.limits.tracked_point_m = 3.76 + kThird;
  c.cprm.weights.limits.tracked_speed_mps = 2.0 + kThird;
  const pb::PlannerConfig m = wire(toProto(c));
  EXPECT_EQ(m.objective(), "custom");
  const HybridConfig back = fromProto(m);
  EXPECT_EQ(back.k, c.k);
  EXPECT_EQ(back.threads, c.threads);
  EXPECT_SAME(back.state_spacing_m, c.state_spacing_m);
  EXPECT_SAME(back.crossover_radius_m, c.crossover_radius_m);
  EXPECT_EQ(back.crossovers_per_path, c.crossovers_per_path);
  EXPECT_EQ(back.hybrid_rounds, c.hybrid_rounds);
  EXPECT_EQ(back.cprm.seed, c.cprm.seed);
  EXPECT_SAME(back.cprm.time_budget_ms, c.cprm.time_budget_ms);
  EXPECT_SAME(back.cprm.control_nodes_per_100m2, c.cprm.control_nodes_per_100m2);
  EXPECT_EQ(back.cprm.max_control_nodes, c.cprm.max_control_nodes);
  EXPECT_SAME(back.cprm.connect_radius_m, c.cprm.connect_radius_m);
  EXPECT_EQ(back.cprm.max_neighbours, c.cprm.max_neighbours);
  EXPECT_SAME(back.cprm.start_goal_radius_m, c.cprm.start_goal_radius_m);
  EXPECT_EQ(back.cprm.start_goal_candidates, c.cprm.start_goal_candidates);
  EXPECT_SAME(back.cprm.collision_margin_m, c.cprm.collision_margin_m);
  EXPECT_EQ(back.cprm.escape_depth, c.cprm.escape_depth);
  EXPECT_SAME(back.cprm.tight_clearance_m, c.cprm.tight_clearance_m);
  EXPECT_EQ(back.cprm.roadmap_rounds, c.cprm.roadmap_rounds);
  EXPECT_SAME(back.cprm.tight_margin_m, c.cprm.tight_margin_m);
  EXPECT_EQ(back.cprm.weights, c.cprm.weights);
  EXPECT_SAME(back.cprm.weights.cusp, c.cprm.weights.cusp);
  EXPECT_SAME(back.cprm.weights.live_lane_per_m, c.cprm.weights.live_lane_per_m);
}

TEST(ProtoConvert, DefaultConfigsRoundTripAndNameTheirPreset) {
  const HybridConfig d;
  const HybridConfig back = fromProto(wire(toProto(d)));
  EXPECT_EQ(back.k, d.k);
  EXPECT_EQ(back.cprm.max_control_nodes, d.cprm.max_control_nodes);
  EXPECT_EQ(back.cprm.weights, d.cprm.weights);
  EXPECT_EQ(toProto(d).objective(), "fewest-reversals");
  for (const std::string& name : costPresetNames()) {
    HybridConfig c;
    c.cprm.weights = costPreset(name);
    EXPECT_EQ(toProto(c).objective(), name);
  }
}

TEST(ProtoConvert, ARunsSpeedModelKeepsThePresetsNameAndNoCapStaysNone) {
  // A SUMO run caps the ego's bumper at its vType's maxSpeed: the weights
  // are still the preset's.
  HybridConfig c;
  c.cprm.weights.limits.tracked_point_m = 3.76;
  c.cprm.weights.limits.tracked_speed_mps = 2.0;
  EXPECT_EQ(toProto(c).objective(), "fewest-reversals");
  EXPECT_EQ(fromProto(wire(toProto(c))).cprm.weights, c.cprm.weights);
  // No cap is written as none (0) and read back as none (infinity).
  const pb::PlannerConfig none = wire(toProto(HybridConfig{}));
  EXPECT_EQ(none.time_tracked_speed_mps(), 0.0);
  EXPECT_EQ(fromProto(none).cprm.weights.limits.tracked_speed_mps, std::numeric_limits<double>::infinity());
}

TEST(ProtoConvert, SingleCprmConfigIsKOne) {
  CprmConfig c;
  c.seed = 99;
  const pb::PlannerConfig m = toProto(c);
  EXPECT_EQ(m.k(), 1);
  EXPECT_EQ(m.threads(), 1);
  EXPECT_EQ(fromProto(m).cprm.seed, 99u);
}

TEST(ProtoConvert, ValuesWithoutCppCounterpartAreInputErrors) {
  pb::Segment s;
  s.set_length_m(1.0);  // gear left unspecified
  EXPECT_THROW(fromProto(s), InputError);
  s.set_gear(pb::FORWARD);
  s.set_length_m(-1.0);
  EXPECT_THROW(fromProto(s), InputError);
  s.set_length_m(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(fromProto(s), InputError);

  pb::Obstacle o;
  o.add_points();
  EXPECT_THROW(fromProto(o), InputError);

  pb::World w;
  w.add_obstacles();
  try {
    fromProto(w);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("world.obstacles[0]"), std::string::npos) << e.what();
  }

  pb::PlanResult r;
  r.set_status("exploded");
  EXPECT_THROW(fromProto(r), InputError);
  EXPECT_THROW(statusFromString(""), InputError);
  EXPECT_EQ(statusFromString("budget_exhausted"), PlanStatus::BudgetExhausted);
}

TEST(ProtoConvert, Utf8IsKeptOrRepaired) {
  EXPECT_EQ(validUtf8("plain ascii"), "plain ascii");
  EXPECT_EQ(validUtf8("Stra\xC3\x9F"
                      "e \xE2\x82\xAC \xF0\x9F\x9A\x97"),
            "Stra\xC3\x9F"
            "e \xE2\x82\xAC \xF0\x9F\x9A\x97");
  EXPECT_EQ(validUtf8("caf\xE9.csv"), "caf\xEF\xBF\xBD.csv");                    // Latin-1 é
  EXPECT_EQ(validUtf8("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // overlong '/'
  EXPECT_EQ(validUtf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // surrogate
  EXPECT_EQ(validUtf8("x\xE2\x82"), "x\xEF\xBF\xBD\xEF\xBF\xBD");                // cut sequence
  // A repaired string survives the wire.
  PlanProblem p;
  p.name = "caf\xE9";
  pb::PlanRequest back;
  EXPECT_TRUE(back.ParseFromString(toProto(p).SerializeAsString()));
  EXPECT_EQ(back.name(), "caf\xEF\xBF\xBD");
}

}  // namespace
}  // namespace hypark
