// Tests of the one table of planner settings (scenario/planner_setting_fields.h)
// and of what goes through it: the proto conversion, the scenario check, the
// merge of a scenario file's settings with the flags.
#include "scenario/planner_setting_fields.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

#include "io/input_error.h"
#include "io/proto_convert.h"
#include "io/scenario_reader.h"
#include "proto/hypark.pb.h"

namespace hypark {
namespace {

/// A value of each type that no default has.
template <typename T>
T sampleValue(int i) {
  if constexpr (std::is_same_v<T, int>)
    return 3 + i;
  else if constexpr (std::is_same_v<T, double>)
    return 0.1 * (i + 1) + 1e-13;
  else
    return costPresetNames().back();
}

PlannerSettings everySettingSet() {
  PlannerSettings s;
  int i = 0;
  forEachPlannerSetting([&]<typename T>(const PlannerSettingField<T>& f) { s.*f.member = sampleValue<T>(i++); });
  return s;
}

TEST(PlannerSettingFields, TheTableAndTheProtoMessageNameTheSameFields) {
  std::set<std::string> table, flags;
  forEachPlannerSetting([&](const auto& f) {
    EXPECT_TRUE(table.insert(std::string(f.name)).second) << "twice: " << f.name;
    EXPECT_TRUE(flags.insert(std::string(f.flag)).second) << "twice: " << f.flag;
    EXPECT_EQ(f.flag.substr(0, 2), "--") << f.flag;
    EXPECT_FALSE(f.help.empty()) << f.name;
    EXPECT_NE(f.apply, nullptr) << f.name;
  });
  std::set<std::string> proto;
  const google::protobuf::Descriptor* d = pb::PlannerSettings::descriptor();
  for (int i = 0; i < d->field_count(); ++i) proto.insert(d->field(i)->name());
  EXPECT_EQ(table, proto);
}

TEST(PlannerSettingFields, EverySettingRoundTripsThroughProto) {
  const PlannerSettings s = everySettingSet();
  pb::PlannerSettings m;
  ASSERT_TRUE(m.ParseFromString(toProto(s).SerializeAsString()));
  const PlannerSettings back = fromProto(m);
  forEachPlannerSetting([&](const auto& f) { EXPECT_EQ(back.*f.member, s.*f.member) << f.name; });
  // Unset stays unset.
  const PlannerSettings none = fromProto(toProto(PlannerSettings{}));
  forEachPlannerSetting([&](const auto& f) { EXPECT_FALSE((none.*f.member).has_value()) << f.name; });
  EXPECT_EQ(toProto(PlannerSettings{}).ByteSizeLong(), 0u);
}

TEST(PlannerSettingFields, TheFlagsOverrideTheFileSettingBySetting) {
  PlannerSettings file;
  file.k = 2;
  file.w_cusp = 7.0;
  file.objective = "safe";
  PlannerSettings flags;
  flags.k = 5;
  flags.w_length = 0.5;
  const PlannerSettings m = mergedPlannerSettings(file, flags);
  EXPECT_EQ(m.k, 5);
  EXPECT_EQ(m.w_cusp, 7.0);
  EXPECT_EQ(m.w_length, 0.5);
  EXPECT_EQ(m.objective, "safe");
  EXPECT_FALSE(m.threads.has_value());
  const PlannerSettings all = everySettingSet();
  const PlannerSettings over = mergedPlannerSettings(PlannerSettings{}, all);
  forEachPlannerSetting([&](const auto& f) { EXPECT_EQ(over.*f.member, all.*f.member) << f.name; });
}

TEST(PlannerSettingFields, EverySettingReachesThePlannerConfiguration) {
  PlannerSettings s;
  s.objective = "smooth";
  s.w_cusp = 9.0;  // on top of the preset
  s.k = 3;
  s.threads = 1;
  s.time_budget_ms = 1234.0;
  s.min_stroke_m = 0.75;
  s.safe_distance_m = 0.9;
  const HybridConfig c = hybridConfigFrom(s, 42);
  CostWeights want = costPreset("smooth");
  want.cusp = 9.0;
  want.safe_distance_m = 0.9;
  EXPECT_EQ(c.cprm.weights, want);
  EXPECT_EQ(c.k, 3);
  EXPECT_EQ(c.threads, 1);
  EXPECT_EQ(c.cprm.time_budget_ms, 1234.0);
  EXPECT_EQ(c.cprm.min_stroke_m, 0.75);
  EXPECT_EQ(c.cprm.seed, 42u);
  EXPECT_EQ(hybridConfigFrom(PlannerSettings{}, 1).cprm.weights, costPreset(kDefaultCostPreset));
}

std::string checkMessage(const PlannerSettings& p) {
  ScenarioSpec s;
  s.sumocfg = "a.sumocfg";
  s.ego = "ego";
  s.goal = GoalPose{};
  s.planner = p;
  try {
    validateScenario(s, "lot.pbtxt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerSettingFields, TheScenarioCheckNamesTheFieldAndTheValue) {
  PlannerSettings p;
  EXPECT_EQ(checkMessage(p), "");
  p.k = 0;
  EXPECT_EQ(checkMessage(p), "lot.pbtxt: planner.k must be in 1..64, got 0");
  p = {};
  p.threads = 65;
  EXPECT_EQ(checkMessage(p), "lot.pbtxt: planner.threads must be in 1..64, got 65");
  p = {};
  p.time_budget_ms = 0.0;
  EXPECT_EQ(checkMessage(p), "lot.pbtxt: planner.time_budget_ms must be > 0, got 0");
  p = {};
  p.time_budget_ms = std::numeric_limits<double>::infinity();
  EXPECT_EQ(checkMessage(p), "lot.pbtxt: planner.time_budget_ms inf is not finite");
  p = {};
  p.objective = "fast";
  EXPECT_EQ(checkMessage(p),
            "lot.pbtxt: planner.objective \"fast\" is not one of shortest, fewest-reversals, smooth, safe");
  p = {};
  p.w_cusp = -1.0;
  EXPECT_EQ(checkMessage(p), "lot.pbtxt: planner.w_cusp must be >= 0, got -1");
  p = {};
  p.min_stroke_m = -0.5;
  EXPECT_EQ(checkMessage(p), "lot.pbtxt: planner.min_stroke_m must be >= 0, got -0.5");
  EXPECT_EQ(checkMessage(everySettingSet()), "");
}

}  // namespace
}  // namespace hypark
