// Tests of the one table of cost presets: names, the default, the lists
// shown to users.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "plan/cost_model.h"

namespace hypark {
namespace {

TEST(CostPresets, NamesAreUniqueAndIncludeTheDefault) {
  std::set<std::string_view> names;
  for (const CostPreset& p : costPresets()) EXPECT_TRUE(names.insert(p.name).second) << p.name;
  EXPECT_EQ(names.count(kDefaultCostPreset), 1u);
  EXPECT_EQ(costPreset(kDefaultCostPreset), CostWeights{});
  ASSERT_EQ(costPresetNames().size(), costPresets().size());
  for (std::size_t i = 0; i < costPresets().size(); ++i) {
    EXPECT_EQ(costPresetNames()[i], costPresets()[i].name);
    EXPECT_EQ(costPreset(costPresetNames()[i]), costPresets()[i].weights);
  }
}

TEST(CostPresets, TheListsUsersSee) {
  EXPECT_EQ(costPresetNameList(), "shortest, fewest-reversals, smooth, safe");
  EXPECT_EQ(costPresetNameList(" (default)"), "shortest, fewest-reversals (default), smooth, safe");
}

TEST(CostPresets, AnUnknownNameListsTheValidOnes) {
  try {
    costPreset("fast");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown objective preset 'fast' (expected one of shortest, fewest-reversals, smooth, safe)");
  }
}

}  // namespace
}  // namespace hypark
