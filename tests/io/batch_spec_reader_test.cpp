// The batch spec reader's scenario entries: relative ones are looked up in the
// spec's folder, globs are expanded through the lookup it is given (the
// fuzzer gives one in memory so that an absolute glob cannot walk the disk),
// and an entry that finds nothing is an error naming it.
#include "io/batch_spec_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "io/input_error.h"

namespace hypark {
namespace {

struct RecordingLookup {
  std::vector<std::string> globbed, asked;
  ScenarioFileLookup lookup() {
    return {[this](const std::string& p) {
              globbed.push_back(p);
              return p == "/specs/lots/*.pbtxt" ? std::vector<std::string>{"/specs/lots/a.pbtxt", "/specs/lots/b.pbtxt"}
                                                : std::vector<std::string>{};
            },
            [this](const std::string& p) {
              asked.push_back(p);
              return p == "/specs/garage";
            }};
  }
};

TEST(BatchSpecReader, EntriesAreLookedUpRelativeToTheSpecThroughTheGivenLookup) {
  RecordingLookup files;
  const BatchSpec spec =
      parseBatchSpec("scenarios: \"lots/*.pbtxt\" scenarios: \"garage\"", "/specs/batch.pbtxt", files.lookup());
  EXPECT_EQ(spec.scenarios, (std::vector<std::string>{"/specs/lots/a.pbtxt", "/specs/lots/b.pbtxt", "/specs/garage"}));
  EXPECT_EQ(files.globbed, (std::vector<std::string>{"/specs/lots/*.pbtxt"}));
  EXPECT_EQ(files.asked, (std::vector<std::string>{"/specs/garage"}));
}

TEST(BatchSpecReader, AGlobThatMatchesNothingNamesTheEntry) {
  RecordingLookup files;
  try {
    parseBatchSpec("scenarios: \"garage\" scenarios: \"/*/*/*/*\"", "/specs/batch.pbtxt", files.lookup());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/specs/batch.pbtxt: scenarios[1] \"/*/*/*/*\" matches nothing");
  }
  EXPECT_EQ(files.globbed, (std::vector<std::string>{"/*/*/*/*"}));
}

TEST(BatchSpecReader, AMissingScenarioNamesTheEntry) {
  RecordingLookup files;
  try {
    parseBatchSpec("scenarios: \"parking\"", "/specs/batch.pbtxt", files.lookup());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/specs/batch.pbtxt: scenarios[0] \"parking\" does not exist");
  }
}

TEST(BatchSpecReader, TheFileSystemLookupGlobsTheShippedScenariosSorted) {
  const ScenarioFileLookup fs = fileSystemLookup();
  const std::vector<std::string> found = fs.glob(std::string(HYPARK_SOURCE_DIR) + "/sumo_scenarios/*/scenario.pbtxt");
  ASSERT_GE(found.size(), 2u);
  EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));
  EXPECT_TRUE(fs.exists(found.front()));
  EXPECT_FALSE(fs.exists(std::string(HYPARK_SOURCE_DIR) + "/sumo_scenarios/no_such_scenario"));
}

}  // namespace
}  // namespace hypark
