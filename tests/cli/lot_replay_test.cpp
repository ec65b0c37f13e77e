// `hypark replay` and `hypark render` on a whole-lot log. Replay runs the
// lot again from the logged scenario and seed and compares both logs record
// by record: a real run reproduces (with k > 1 on two threads too), a
// tampered record of one car is named with its car and field, wall-clock
// times are not compared. Render animates every car the lot drove.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "io/input_file.h"
#include "io/log_reader.h"
#include "io/log_writer.h"
#include "support/hypark_command.h"
#include "support/managed_lot.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::runHypark;

void writeLog(const std::string& path, const std::vector<pb::LogRecord>& records) {
  LogWriter w(path);
  for (const pb::LogRecord& r : records) w.write(r);
  w.finish();
}

TEST(LotReplay, AWholeLotRunReproducesRecordForRecord) {
  const test::ManagedLot lot;
  const std::string log = lot.dir.path("run.log");
  const auto run = runHypark("run " + lot.scenario + " --k 3 --threads 2 --log " + log);
  // Whether every maneuver succeeded is not the point: the run is what it is, and it must reproduce.
  ASSERT_TRUE(run.status == 0 || run.status == 2) << run.out << run.err;
  const std::vector<pb::LogRecord> records = readLog(log).records;
  const auto r = runHypark("replay " + log);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("replay: reproduced " + std::to_string(records.size() - 1) + " records of 3 cars"),
            std::string::npos)
      << r.out;
}

TEST(LotReplay, ATamperedRecordIsNamedWithItsCarAndField) {
  const test::ManagedLot lot;
  const std::string log = lot.dir.path("run.log"), bad = lot.dir.path("tampered.log");
  ASSERT_EQ(runHypark("run " + lot.scenario + " --log " + log).status, 0);
  std::vector<pb::LogRecord> records = readLog(log).records;
  std::size_t tampered = 0;
  int steps = 0;
  for (std::size_t i = 0; i < records.size() && !tampered; ++i)
    if (records[i].has_step() && records[i].vehicle() == "arr_1" && ++steps == 30) {
      records[i].mutable_step()->mutable_reported()->set_x(records[i].step().reported().x() + 0.25);
      tampered = i;
    }
  ASSERT_GT(tampered, 0u) << "arr_1 has fewer than 30 steps";
  // Wall-clock times differ between any two runs: an edit of one is no divergence.
  for (pb::LogRecord& r : records)
    if (r.has_plan()) r.mutable_plan()->mutable_result()->set_plan_ms(r.plan().result().plan_ms() + 1000.0);
  writeLog(bad, records);
  const auto r = runHypark("replay " + bad);
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.out.find("replay: diverged: record " + std::to_string(tampered) +
                       " (step, car arr_1): step.reported.x: "
                       "the log has "),
            std::string::npos)
      << r.out;
}

TEST(LotReplay, GuiIsRefusedForALotLog) {
  const test::ManagedLot lot;
  const std::string log = lot.dir.path("run.log");
  ASSERT_EQ(runHypark("run " + lot.scenario + " --log " + log).status, 0);
  ::setenv("DISPLAY", ":0", 1);  // a display is there: the refusal is for the log's kind
  const auto r = runHypark("replay " + log + " --gui");
  ::unsetenv("DISPLAY");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("--gui replays one-ego logs only"), std::string::npos) << r.err;
}

TEST(LotRender, AnAnimationShowsEveryDrivenCarAndOnlyThat) {
  const test::ManagedLot lot;
  const std::string log = lot.dir.path("run.log"), svg = lot.dir.path("lot.svg");
  ASSERT_EQ(runHypark("run " + lot.scenario + " --log " + log).status, 0);
  const auto r = runHypark("render " + log + " --svg " + svg + " --animate");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::string text = readInputFile(svg, "svg");
  for (const char* car : {"arr_0", "arr_1", "parked_n1"})
    EXPECT_NE(text.find(std::string("<polygon id='car-") + car + "'"), std::string::npos) << car;
  // The two cars that stay parked all along are the world's, not the lot's.
  EXPECT_EQ(text.find("car-parked_n0"), std::string::npos);
  EXPECT_EQ(text.find("car-parked_s0"), std::string::npos);
  EXPECT_NE(text.find("attributeName='points' calcMode='discrete'"), std::string::npos);
  // An arriving car is hidden until its first step; the one parked from the start stands there.
  const std::size_t arriving = text.find("<polygon id='car-arr_0'");
  EXPECT_NE(text.find("visibility='hidden'", arriving), std::string::npos);
  EXPECT_LT(text.find("visibility='hidden'", arriving), text.find("<title>", arriving));
  const std::size_t standing = text.find("<polygon id='car-parked_n1'");
  EXPECT_GT(text.find("visibility='hidden'", standing), text.find("<title>", standing));
}

TEST(LotRender, AStillOfALotLogIsRefusedNamingTheWayThatWorks) {
  const test::ManagedLot lot;
  const std::string log = lot.dir.path("run.log");
  ASSERT_EQ(runHypark("run " + lot.scenario + " --log " + log).status, 0);
  const auto r = runHypark("render " + log + " --svg " + lot.dir.path("still.svg"));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("is a whole-lot log: it renders as one animation of every car (--svg FILE --animate)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(lot.dir.path("still.svg")));
}

}  // namespace
}  // namespace hypark
