// hybridConfigFrom: each planner setting lands in its own field of the
// planner's configuration, on top of the objective's preset weights.
#include "scenario/planner_settings.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "plan/cost_model.h"

namespace hypark {
namespace {

TEST(HybridConfigFrom, NoSettingsAreThePlannerDefaultsWithTheSeedAndTheDefaultPreset) {
  const HybridConfig cfg = hybridConfigFrom(PlannerSettings{}, 42);
  const HybridConfig d;
  EXPECT_EQ(cfg.cprm.seed, 42u);
  EXPECT_EQ(cfg.k, d.k);
  EXPECT_EQ(cfg.threads, d.threads);
  EXPECT_EQ(cfg.cprm.time_budget_ms, d.cprm.time_budget_ms);
  EXPECT_EQ(cfg.cprm.min_stroke_m, d.cprm.min_stroke_m);
  EXPECT_EQ(cfg.cprm.weights, costPreset(kDefaultCostPreset));
  EXPECT_EQ(cfg.cprm.weights.limits, TrajectoryLimits{});
}

TEST(HybridConfigFrom, EachSettingSetsItsOwnFieldAndNoOther) {
  const HybridConfig base = hybridConfigFrom(PlannerSettings{}, 1);
  struct Case {
    const char* name;
    void (*set)(PlannerSettings&);
    void (*expect)(HybridConfig&);  // sets the field it should have changed, for the comparison below
  };
  const Case cases[] = {
      {"k", [](PlannerSettings& s) { s.k = 3; }, [](HybridConfig& c) { c.k = 3; }},
      {"threads", [](PlannerSettings& s) { s.threads = 5; }, [](HybridConfig& c) { c.threads = 5; }},
      {"time_budget_ms", [](PlannerSettings& s) { s.time_budget_ms = 1234.5; },
       [](HybridConfig& c) { c.cprm.time_budget_ms = 1234.5; }},
      {"w_time", [](PlannerSettings& s) { s.w_time = 2.5; }, [](HybridConfig& c) { c.cprm.weights.time_per_s = 2.5; }},
      {"w_length", [](PlannerSettings& s) { s.w_length = 0.7; },
       [](HybridConfig& c) { c.cprm.weights.length_per_m = 0.7; }},
      {"w_cusp", [](PlannerSettings& s) { s.w_cusp = 11.0; }, [](HybridConfig& c) { c.cprm.weights.cusp = 11.0; }},
      {"w_reverse", [](PlannerSettings& s) { s.w_reverse = 0.9; },
       [](HybridConfig& c) { c.cprm.weights.reverse_per_m = 0.9; }},
      {"w_smooth", [](PlannerSettings& s) { s.w_smooth = 1.75; },
       [](HybridConfig& c) { c.cprm.weights.smooth_per_inv_m = 1.75; }},
      {"w_clearance", [](PlannerSettings& s) { s.w_clearance = 4.0; },
       [](HybridConfig& c) { c.cprm.weights.clearance_per_m = 4.0; }},
      {"safe_distance_m", [](PlannerSettings& s) { s.safe_distance_m = 0.65; },
       [](HybridConfig& c) { c.cprm.weights.safe_distance_m = 0.65; }},
      {"min_stroke_m", [](PlannerSettings& s) { s.min_stroke_m = 0.4; },
       [](HybridConfig& c) { c.cprm.min_stroke_m = 0.4; }},
      {"w_live_lane", [](PlannerSettings& s) { s.w_live_lane = 0.0; },
       [](HybridConfig& c) { c.cprm.weights.live_lane_per_m = 0.0; }},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    PlannerSettings s;
    c.set(s);
    const HybridConfig got = hybridConfigFrom(s, 1);
    HybridConfig want = base;
    c.expect(want);
    EXPECT_EQ(got.k, want.k);
    EXPECT_EQ(got.threads, want.threads);
    EXPECT_EQ(got.cprm.seed, want.cprm.seed);
    EXPECT_EQ(got.cprm.time_budget_ms, want.cprm.time_budget_ms);
    EXPECT_EQ(got.cprm.min_stroke_m, want.cprm.min_stroke_m);
    EXPECT_EQ(got.cprm.weights, want.cprm.weights);
  }
}

TEST(HybridConfigFrom, AnObjectiveIsItsPresetAndGivenWeightsGoOnTop) {
  for (const std::string& name : costPresetNames()) {
    SCOPED_TRACE(name);
    PlannerSettings s;
    s.objective = name;
    EXPECT_EQ(hybridConfigFrom(s, 1).cprm.weights, costPreset(name));
    s.w_cusp = 17.0;
    CostWeights want = costPreset(name);
    want.cusp = 17.0;
    EXPECT_EQ(hybridConfigFrom(s, 1).cprm.weights, want);
  }
  // The presets differ, so the objective does choose something.
  EXPECT_NE(costPreset("shortest"), costPreset("safe"));
}

TEST(HybridConfigFrom, TheLimitsAreTheSpeedModelOfTheTimeTerm) {
  const TrajectoryLimits limits{
      .forward_speed_mps = 3.0, .reverse_speed_mps = 0.5, .accel_mps2 = 0.8, .cusp_dwell_s = 1.0};
  EXPECT_EQ(hybridConfigFrom(PlannerSettings{}, 1, limits).cprm.weights.limits, limits);
}

TEST(HybridConfigFrom, UnusableSettingsThrowNamingTheValue) {
  PlannerSettings unknown;
  unknown.objective = "fastest-please";
  EXPECT_THROW(hybridConfigFrom(unknown, 1), std::invalid_argument);
  PlannerSettings negative_weight;
  negative_weight.w_cusp = -1.0;
  EXPECT_THROW(hybridConfigFrom(negative_weight, 1), std::invalid_argument);
  for (const double bad : {-0.1, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    PlannerSettings s;
    s.min_stroke_m = bad;
    try {
      hybridConfigFrom(s, 1);
      ADD_FAILURE() << "min_stroke_m " << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("min-stroke-m"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace hypark
