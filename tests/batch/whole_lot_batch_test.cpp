// The whole-lot batch example (tools/whole_lot_batch.pbtxt): its family's
// arrival rates and layouts are read, expanded and planned as runs of their
// own, one generated lot each (a run id or a cached scenario shared between
// two rates would run one lot under both); a rate that is no number is a
// broken spec naming the field.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "batch/batch_runner.h"
#include "generate/lot_generator.h"
#include "io/batch_spec_reader.h"
#include "io/input_error.h"
#include "support/shipped_scenario.h"

namespace hypark {
namespace {

TEST(WholeLotBatch, TheExampleIsEighteenRunsOfDistinctLots) {
  const BatchSpec spec = readBatchSpec(std::string(HYPARK_SOURCE_DIR) + "/tools/whole_lot_batch.pbtxt");
  ASSERT_EQ(spec.families.size(), 1u);
  EXPECT_EQ(spec.families[0].arrivals_per_hour, (std::vector<double>{60, 120, 180}));
  EXPECT_EQ(spec.families[0].simulated_s, (std::vector<double>{1200}));
  EXPECT_EQ(spec.families[0].mean_stay_s, (std::vector<double>{600}));
  const std::vector<BatchRunPlan> runs = planBatchRuns(spec);
  ASSERT_EQ(runs.size(), 18u);  // 2 layouts x 3 rates x 3 seeds
  std::set<std::string> ids, names;
  std::set<std::pair<std::string, double>> combos;
  for (const BatchRunPlan& r : runs) {
    ASSERT_TRUE(r.params.has_value());
    EXPECT_EQ(r.params->maneuver, "whole_lot");
    EXPECT_GE(r.params->rows * r.params->spaces_per_row, 40);
    EXPECT_NO_THROW(validateLotFamilyParams(*r.params));
    ids.insert(r.run_id);
    names.insert(lotScenarioName(*r.params));
    combos.insert({r.params->layout, r.params->arrivals_per_hour});
  }
  EXPECT_EQ(ids.size(), 18u);
  EXPECT_EQ(names.size(), 18u);
  EXPECT_EQ(combos, (std::set<std::pair<std::string, double>>{{"perpendicular", 60},
                                                              {"perpendicular", 120},
                                                              {"perpendicular", 180},
                                                              {"angled", 60},
                                                              {"angled", 120},
                                                              {"angled", 180}}));
}

TEST(WholeLotBatch, ARateThatIsNoNumberNamesTheField) {
  for (const char* field : {"arrivals_per_hour", "simulated_s", "mean_stay_s"}) {
    const std::string text = std::string("families { name: \"w\" maneuver: \"whole_lot\" ") + field + ": nan }";
    try {
      parseBatchSpec(text, "spec.pbtxt");
      ADD_FAILURE() << field << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("spec.pbtxt: families[0] (\"w\") ") + field + "[0] = nan"),
                std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace hypark
