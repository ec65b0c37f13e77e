// Roadmap files (hypark roadmap build, plan --roadmap): the roadmaps a plan
// built, with their keys, written and read back exactly, so the plan on the
// loaded roadmaps is the plan that built them, bit for bit; a file of
// another lot or seed is refused naming the key part, a damaged one in one line.
#include "io/roadmap_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "io/input_error.h"
#include "io/tpcap_reader.h"
#include "plan/maneuver_planner.h"
#include "support/planner_runs.h"
#include "support/scratch_dir.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(RoadmapFile, ThePlanOnTheLoadedRoadmapsIsThePlanThatBuiltThemBitForBit) {
  const test::ScratchDir dir("roadmap_file");
  for (const int n : {1, 7}) {  // a bay and the tight parallel slot (its second margin builds roadmaps too)
    const PlanProblem p = readTpcapFile(test::tpcapCase(n));
    for (const int k : {1, 6}) {
      const HybridConfig c = test::hybridRuns(3, k);
      RoadmapLibrary built;
      const PlanResult building = planManeuver(p, c, nullptr, &built);
      ASSERT_TRUE(building.solved()) << n << ": " << building.reason;
      ASSERT_GE(built.size(), static_cast<std::size_t>(k));
      const std::string file = dir.path("case" + std::to_string(n) + "_k" + std::to_string(k) + ".pb");
      writeRoadmapFile(file, built, p.name);
      RoadmapLibrary loaded;
      readRoadmapFile(file, loaded);
      ASSERT_EQ(loaded.size(), built.size());
      EXPECT_NO_THROW(requireRoadmapFor(loaded, firstRoadmapKey(p, c), file));
      const PlanResult replanned = planManeuver(p, c, nullptr, &loaded);
      EXPECT_FALSE(test::builtARoadmap(replanned)) << "every roadmap came from the file";
      test::expectSamePlanBits(building, replanned, "case " + std::to_string(n) + ", k = " + std::to_string(k));
      EXPECT_EQ(loaded.size(), built.size());
      // Written again, the file is the same bytes: the roadmaps are the same values.
      writeRoadmapFile(dir.path("again.pb"), loaded, p.name);
      EXPECT_EQ(fileBytes(dir.path("again.pb")), fileBytes(file));
    }
  }
}

TEST(RoadmapFile, AFileOfAnotherSeedOrLotIsRefusedNamingTheKeyPart) {
  const test::ScratchDir dir("roadmap_mismatch");
  const PlanProblem p = readTpcapFile(test::tpcapCase(1));
  RoadmapLibrary built;
  planManeuver(p, test::cprmOnly(1), nullptr, &built);
  const std::string file = dir.path("case1.pb");
  writeRoadmapFile(file, built, p.name);
  RoadmapLibrary loaded;
  readRoadmapFile(file, loaded);
  auto refusal = [&](const PlanProblem& q, const HybridConfig& c) {
    try {
      requireRoadmapFor(loaded, firstRoadmapKey(q, c), file);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string seed = refusal(p, test::cprmOnly(2));
  EXPECT_NE(seed.find(file), std::string::npos) << seed;
  EXPECT_NE(seed.find("key part \"seed\" differs"), std::string::npos) << seed;
  EXPECT_EQ(seed.find('\n'), std::string::npos);
  const PlanProblem other_lot = readTpcapFile(test::tpcapCase(2));
  const std::string lot = refusal(other_lot, test::cprmOnly(1));
  EXPECT_NE(lot.find("key part \"obstacles\" differs"), std::string::npos) << lot;
  HybridConfig denser = test::cprmOnly(1);
  denser.cprm.control_nodes_per_100m2 *= 2;
  EXPECT_NE(refusal(p, denser).find("key part \"roadmap settings\" differs"), std::string::npos);
  EXPECT_EQ(refusal(p, test::cprmOnly(1)), "accepted");
}

TEST(RoadmapFile, ATruncatedCorruptOrForeignFileIsOneLineInputError) {
  const test::ScratchDir dir("roadmap_corrupt");
  const PlanProblem p = readTpcapFile(test::tpcapCase(1));
  RoadmapLibrary built;
  planManeuver(p, test::cprmOnly(1), nullptr, &built);
  const std::string good = dir.path("good.pb");
  writeRoadmapFile(good, built, p.name);
  const std::string bytes = fileBytes(good);
  ASSERT_GT(bytes.size(), 1000u);
  std::string flipped = bytes;
  flipped[bytes.size() / 2] = static_cast<char>(flipped[bytes.size() / 2] ^ 0x01);
  const std::vector<std::pair<std::string, std::string>> damaged{
      {"half.pb", bytes.substr(0, bytes.size() / 2)},
      {"short.pb", bytes.substr(0, bytes.size() - 1)},
      {"flipped.pb", flipped},
      {"empty.pb", ""},
      {"text.pb", "this is not a roadmap\n"},
  };
  for (const auto& [name, content] : damaged) {
    writeBytes(dir.path(name), content);
    RoadmapLibrary library;
    try {
      readRoadmapFile(dir.path(name), library);
      ADD_FAILURE() << name << " was read";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(dir.path(name)), std::string::npos) << msg;
      EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
  }
  RoadmapLibrary none;
  EXPECT_THROW(readRoadmapFile(dir.path("missing.pb"), none), InputError);
}

}  // namespace
}  // namespace hypark
