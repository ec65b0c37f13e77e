#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/stubs/common.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <google/protobuf/util/json_util.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <sstream>
#include <string>

#include "io/input_error.h"
#include "io/log_json.h"
#include "io/log_reader.h"
#include "io/log_writer.h"
#include "io/proto_convert.h"
#include "io/tpcap_reader.h"
#include "support/scratch_dir.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using google::protobuf::util::MessageDifferencer;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// The message of readLog(path), or "" when it does not throw.
std::string errorOf(const std::string& path) {
  try {
    readLog(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

PlanResult sampleResult() {
  PlanResult r;
  r.status = PlanStatus::Solved;
  const Segment first{.start = {1.0, 2.0, 0.5}, .length_m = 3.25, .curvature = 0.0, .gear = Gear::Forward};
  r.path =
      Path({first, Segment{.start = first.end(), .length_m = 1.0 / 3.0, .curvature = -0.33, .gear = Gear::Reverse}});
  r.metrics = computeMetrics(r.path);
  r.cost = 31.5;
  r.plan_ms = 12.75;
  r.timings = {{"roadmap", 8.0}, {"query", 4.75}};
  r.roadmap.control_nodes = 300;
  r.roadmap.edges_checked = 41;
  r.input_paths = {r.path, r.path};
  r.input_metrics = {r.metrics, r.metrics};
  r.input_costs = {31.5, 40.0};
  return r;
}

class Log : public testing::Test {
 protected:
  void SetUp() override {
    problem_ = readTpcapFile(test::tpcapCase(1));
    config_.k = 4;
    config_.cprm.seed = 7;
    result_ = sampleResult();
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// Writes header, world, plan; returns the file's size after each record.
  std::vector<std::size_t> writeSample(const std::string& file) {
    LogWriter w(file);
    const std::string partial = LogWriter::partialPath(file);
    std::vector<std::size_t> ends;
    w.writeHeader({"hypark", "plan", "--tpcap", "Case1.csv"}, "0.1.0", "1.15.0");
    ends.push_back(fs::file_size(partial));  // visible at once: nothing is buffered
    w.writeWorld(problem_.world);
    ends.push_back(fs::file_size(partial));
    w.writePlan(problem_, config_, result_);
    ends.push_back(fs::file_size(partial));
    EXPECT_FALSE(fs::exists(file));  // only a finished log takes the name
    w.finish();
    EXPECT_FALSE(fs::exists(partial));
    return ends;
  }

  test::ScratchDir scratch_{"hypark_log"};
  fs::path dir_{scratch_.dir()};
  PlanProblem problem_;
  HybridConfig config_;
  PlanResult result_;
};

TEST_F(Log, RoundTripOfEveryRecordType) {
  const std::string file = path("run.hlog");
  writeSample(file);
  const LogReadResult log = readLog(file);
  EXPECT_FALSE(log.truncated_tail);
  EXPECT_EQ(log.warning, "");
  ASSERT_EQ(log.records.size(), 3u);

  ASSERT_TRUE(log.records[0].has_header());
  const pb::Header& h = log.records[0].header();
  EXPECT_EQ(h.format_version(), kLogFormatVersion);
  EXPECT_EQ(h.hypark_version(), "0.1.0");
  EXPECT_EQ(h.sumo_version(), "1.15.0");
  EXPECT_EQ(h.protobuf_version(), google::protobuf::internal::VersionString(GOOGLE_PROTOBUF_VERSION));
  ASSERT_EQ(h.command_line_size(), 4);
  EXPECT_EQ(h.command_line(3), "Case1.csv");
  EXPECT_TRUE(std::regex_match(h.created_utc(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << h.created_utc();

  ASSERT_TRUE(log.records[1].has_world());
  EXPECT_TRUE(MessageDifferencer::Equals(log.records[1].world(), toProto(problem_.world)));

  ASSERT_TRUE(log.records[2].has_plan());
  const pb::Plan& plan = log.records[2].plan();
  EXPECT_TRUE(MessageDifferencer::Equals(plan.request(), toProto(problem_)));
  EXPECT_TRUE(MessageDifferencer::Equals(plan.config(), toProto(config_)));
  EXPECT_TRUE(MessageDifferencer::Equals(plan.result(), toProto(result_)));
  // And back to C++.
  const PlanProblem p = fromProto(plan.request());
  EXPECT_EQ(p.name, "Case1");
  EXPECT_EQ(p.world.obstacles.size(), problem_.world.obstacles.size());
  EXPECT_EQ(fromProto(plan.config()).k, 4);
  const PlanResult r = fromProto(plan.result());
  EXPECT_EQ(r.status, PlanStatus::Solved);
  EXPECT_EQ(r.path.segments(), result_.path.segments());
  EXPECT_EQ(r.input_costs, result_.input_costs);
}

TEST_F(Log, FramingIsMagicThenSizeCrcRecordCrc) {
  const std::string file = path("run.hlog");
  const std::vector<std::size_t> ends = writeSample(file);
  const std::string bytes = slurp(file);
  ASSERT_EQ(bytes.substr(0, 8), "HYPKLOG2");
  // Walked with protobuf's varint decoder and zlib's crc32 alone.
  const auto crc = [](const std::string& b, std::size_t at, std::size_t n) {
    return static_cast<std::uint32_t>(::crc32(0, reinterpret_cast<const Bytef*>(b.data() + at), static_cast<uInt>(n)));
  };
  const auto le32 = [&bytes](std::size_t at) {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + k])) << (8 * k);
    return v;
  };
  std::size_t at = 8;
  for (const std::size_t end : ends) {
    google::protobuf::io::CodedInputStream in(reinterpret_cast<const std::uint8_t*>(bytes.data() + at),
                                              static_cast<int>(bytes.size() - at));
    std::uint32_t size = 0;
    ASSERT_TRUE(in.ReadVarint32(&size));
    const auto used = static_cast<std::size_t>(in.CurrentPosition());
    EXPECT_EQ(le32(at + used), crc(bytes, at, used));
    pb::LogRecord rec;
    EXPECT_TRUE(rec.ParseFromArray(bytes.data() + at + used + 4, static_cast<int>(size)));
    EXPECT_EQ(le32(at + used + 4 + size), crc(bytes, at + used + 4, size));
    at += used + 4 + size + 4;
    EXPECT_EQ(at, end);
  }
  EXPECT_EQ(readLog(file).record_offsets, (std::vector<std::size_t>{8, ends[0], ends[1]}));
}

TEST_F(Log, AVersion1LogStillReads) {
  // Written by hypark before version 2 (the fuzz corpus keeps it): protobuf's
  // delimited stream, no magic and no checksum.
  const std::string v1 = std::string(HYPARK_SOURCE_DIR) + "/tests/fuzz/corpus/log/plan_parallel_k1.log";
  ASSERT_NE(slurp(v1).substr(0, 7), "HYPKLOG");
  const LogReadResult old = readLog(v1);
  ASSERT_EQ(old.records.size(), 2u);
  EXPECT_EQ(old.records[0].header().format_version(), 1u);
  EXPECT_TRUE(old.records[1].has_plan());
  EXPECT_FALSE(old.truncated_tail);
  // Rewritten through the writer, it is a version-2 log of the same records.
  {
    LogWriter w(path("upgraded.hlog"));
    for (const pb::LogRecord& r : old.records) w.write(r);
    w.finish();
  }
  const LogReadResult upgraded = readLog(path("upgraded.hlog"));
  ASSERT_EQ(upgraded.records.size(), 2u);
  EXPECT_EQ(upgraded.records[0].header().format_version(), 2u);
  EXPECT_TRUE(MessageDifferencer::Equals(upgraded.records[1], old.records[1]));
  // A stream written by protobuf's delimited writer is version 1 too, and a
  // version-2 run may follow a version-1 one (cat old.log new.log).
  pb::LogRecord header;
  header.mutable_header()->set_format_version(1);
  pb::LogRecord world;
  *world.mutable_world() = toProto(problem_.world);
  {
    std::ofstream out(path("pb.hlog"), std::ios::binary);
    ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToOstream(header, &out));
    ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToOstream(world, &out));
  }
  EXPECT_EQ(readLog(path("pb.hlog")).records.size(), 2u);
  writeSample(path("v2.hlog"));
  spit(path("both.hlog"), slurp(path("pb.hlog")) + slurp(path("v2.hlog")));
  const LogReadResult both = readLog(path("both.hlog"));
  ASSERT_EQ(both.records.size(), 5u);
  EXPECT_EQ(both.records[2].header().format_version(), 2u);
  // A version-2 header without its framing is not taken for a version-1 log.
  header.mutable_header()->set_format_version(2);
  {
    std::ofstream out(path("mixed.hlog"), std::ios::binary);
    ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToOstream(header, &out));
  }
  EXPECT_NE(
      errorOf(path("mixed.hlog")).find("corrupt record at byte 0 (a format version 2 header in version 1 framing)"),
      std::string::npos)
      << errorOf(path("mixed.hlog"));
}

TEST_F(Log, RecordsSurviveAWriterKilledRightAfterwards) {
  const std::string file = path("killed.hlog");
  spit(file, "an earlier log");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    LogWriter w(file);
    w.writeHeader({"hypark"}, "0.1.0");
    w.writePlan(problem_, config_, result_);
    ::raise(SIGKILL);  // no destructor, no exit handlers, no flush
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  // The killed writer's log is under PATH.partial; PATH is as it was.
  const LogReadResult log = readLog(LogWriter::partialPath(file));
  EXPECT_EQ(log.records.size(), 2u);
  EXPECT_FALSE(log.truncated_tail);
  EXPECT_EQ(slurp(file), "an earlier log");
  // The kernel released the dead writer's lock: the next writer takes over.
  LogWriter next(file);
  next.writeHeader({"hypark"}, "0.1.0");
  next.finish();
  EXPECT_EQ(readLog(file).records.size(), 1u);
}

TEST_F(Log, CutInsideTheLastRecordKeepsEveryEarlierRecord) {
  const std::string file = path("run.hlog");
  const std::vector<std::size_t> ends = writeSample(file);
  const std::string bytes = slurp(file);
  ASSERT_EQ(bytes.size(), ends[2]);
  const std::string cut = path("cut.hlog");

  spit(cut, bytes.substr(0, ends[1]));  // cut exactly between records: nothing lost
  LogReadResult clean = readLog(cut);
  EXPECT_EQ(clean.records.size(), 2u);
  EXPECT_FALSE(clean.truncated_tail);

  for (std::size_t at = ends[1] + 1; at < ends[2]; ++at) {
    SCOPED_TRACE(at);
    spit(cut, bytes.substr(0, at));
    const LogReadResult log = readLog(cut);
    ASSERT_EQ(log.records.size(), 2u);
    EXPECT_TRUE(log.records[0].has_header());
    EXPECT_TRUE(log.records[1].has_world());
    EXPECT_TRUE(log.truncated_tail);
    EXPECT_NE(log.warning.find(cut), std::string::npos) << log.warning;
    EXPECT_NE(log.warning.find("byte " + std::to_string(ends[1])), std::string::npos) << log.warning;
  }
}

TEST_F(Log, CutInsideTheHeaderIsAnInputError) {
  const std::string file = path("run.hlog");
  const std::vector<std::size_t> ends = writeSample(file);
  const std::string bytes = slurp(file);
  for (std::size_t at = 1; at < ends[0]; ++at) {
    spit(path("cut.hlog"), bytes.substr(0, at));
    EXPECT_THROW(readLog(path("cut.hlog")), InputError) << at;
  }
}

TEST_F(Log, RandomBytesAreAnInputError) {
  std::mt19937 rng(20261201);
  for (int i = 0; i < 300; ++i) {
    std::string bytes(1 + rng() % 400, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    spit(path("noise.hlog"), bytes);
    EXPECT_FALSE(errorOf(path("noise.hlog")).empty()) << "accepted noise #" << i;
  }
}

TEST_F(Log, EveryFlippedByteOfTheMiddleRecordIsACorruptRecordAtItsOffset) {
  const std::string file = path("run.hlog");
  const std::vector<std::size_t> ends = writeSample(file);
  const std::string bytes = slurp(file);
  // The world record: its size prefix, the size's CRC, its bytes, their CRC.
  // protobuf alone would accept most flips inside a double.
  const std::string want = path("flip.hlog") + ": corrupt record at byte " + std::to_string(ends[0]) + " (";
  int checked = 0;
  for (std::size_t i = ends[0]; i < ends[1]; ++i) {
    for (const unsigned char mask : {0x01, 0x10, 0x80, 0xFF}) {
      std::string b = bytes;
      b[i] = static_cast<char>(b[i] ^ mask);
      spit(path("flip.hlog"), b);
      const std::string msg = errorOf(path("flip.hlog"));
      ASSERT_EQ(msg.rfind(want, 0), 0u) << "byte " << i << " ^ " << int(mask) << ": " << msg;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4 * static_cast<int>(ends[1] - ends[0]));
  // A changed record with both CRCs made to match (a user's edit through the
  // writer) is a valid log again: the check is of the framing, not of the values.
  pb::LogRecord world;
  *world.mutable_world() = toProto(problem_.world);
  world.mutable_world()->set_t_s(42.0);
  LogWriter w(path("edited.hlog"));
  w.write(readLog(file).records[0]);
  w.write(world);
  w.finish();
  EXPECT_EQ(readLog(path("edited.hlog")).records[1].world().t_s(), 42.0);
}

TEST_F(Log, AnyFlippedByteIsAnInputErrorNeverACrash) {
  const std::string file = path("run.hlog");
  LogWriter w(file);
  w.writeHeader({"hypark"}, "0.1.0");
  PlanProblem small = problem_;
  small.world.obstacles.resize(1);
  w.writePlan(small, config_, result_);
  w.finish();
  const std::string bytes = slurp(file);
  int errors = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    for (const unsigned char mask : {0x01, 0x80, 0xFF}) {
      std::string b = bytes;
      b[i] = static_cast<char>(b[i] ^ mask);
      spit(path("flip.hlog"), b);
      try {
        readLog(path("flip.hlog"));
      } catch (const InputError&) {
        ++errors;
      }  // any other exception fails the test
    }
  }
  EXPECT_EQ(errors, 3 * static_cast<int>(bytes.size()));  // the magic and both records are all checked
}

TEST_F(Log, AbsurdSizeIsCorrupt) {
  const std::string file = path("run.hlog");
  const std::vector<std::size_t> ends = writeSample(file);
  std::string bytes = slurp(file).substr(0, ends[0]);
  bytes += std::string("\xFF\xFF\xFF\xFF\x0F", 5);  // 4 GiB - 1
  bytes += "tail";
  spit(path("big.hlog"), bytes);
  const std::string msg = errorOf(path("big.hlog"));
  EXPECT_NE(msg.find("corrupt record at byte " + std::to_string(ends[0])), std::string::npos) << msg;
  bytes = slurp(file).substr(0, ends[0]) + std::string(6, '\x80');  // varint that never ends
  spit(path("big.hlog"), bytes);
  EXPECT_NE(errorOf(path("big.hlog")).find("corrupt record at byte"), std::string::npos);
}

TEST_F(Log, FutureFormatVersionIsRefused) {
  pb::LogRecord header;
  header.mutable_header()->set_format_version(kLogFormatVersion + 1);
  std::ofstream out(path("future.hlog"), std::ios::binary);
  ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToOstream(header, &out));
  out.close();
  EXPECT_EQ(errorOf(path("future.hlog")),
            path("future.hlog") + ": log format version 3 is newer than this hypark supports (2)");
  // A newer framing says so by its magic.
  writeSample(path("v2.hlog"));
  spit(path("future.hlog"), "HYPKLOG3" + slurp(path("v2.hlog")).substr(8));
  EXPECT_EQ(errorOf(path("future.hlog")),
            path("future.hlog") + ": log format version 3 is newer than this hypark supports (2)");
}

TEST_F(Log, FirstRecordMustBeAHeader) {
  pb::LogRecord world;
  *world.mutable_world() = toProto(problem_.world);
  std::ofstream out(path("headless.hlog"), std::ios::binary);
  ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToOstream(world, &out));
  out.close();
  EXPECT_NE(errorOf(path("headless.hlog")).find("header"), std::string::npos);
}

TEST_F(Log, EmptyOrMissingFileIsAnInputError) {
  spit(path("empty.hlog"), "");
  EXPECT_NE(errorOf(path("empty.hlog")).find(path("empty.hlog")), std::string::npos);
  EXPECT_NE(errorOf(path("missing.hlog")).find(path("missing.hlog")), std::string::npos);
}

TEST_F(Log, WritingToAFullDeviceIsAnOutputError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  LogWriter w("/dev/full");
  try {
    w.writeHeader({"hypark"}, "0.1.0");
    FAIL() << "no exception";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write log /dev/full"), std::string::npos) << e.what();
  }
}

TEST_F(Log, UnopenablePathIsAnOutputError) { EXPECT_THROW(LogWriter(path("no/such/dir/run.hlog")), OutputError); }

TEST_F(Log, OnlyAFinishedLogReplacesAnEarlierOne) {
  const std::string file = path("kept.hlog"), partial = LogWriter::partialPath(file);
  {
    LogWriter w(file);
    w.writeHeader({"hypark", "first"}, "0.1.0");
    w.writePlan(problem_, HybridConfig{}, PlanResult{});
    w.finish();
  }
  const std::string first = slurp(file);
  { LogWriter opened_but_unused(file); }  // a run refused before its first record
  EXPECT_EQ(slurp(file), first);
  EXPECT_FALSE(fs::exists(partial));
  {
    LogWriter w(file);  // a run refused after SUMO started: a header, no finish
    w.writeHeader({"hypark", "refused"}, "0.1.0");
    EXPECT_TRUE(fs::exists(partial));
  }
  EXPECT_EQ(slurp(file), first);
  EXPECT_FALSE(fs::exists(partial));  // removed with the writer
  {
    LogWriter w(file);
    w.writeHeader({"hypark", "second"}, "0.1.0");
    w.finish();  // the finished log replaces the old one entirely
    EXPECT_THROW(w.writeWorld(problem_.world), std::logic_error);
  }
  const LogReadResult second = readLog(file);
  ASSERT_EQ(second.records.size(), 1u);
  EXPECT_EQ(second.records[0].header().command_line(1), "second");
  EXPECT_FALSE(second.truncated_tail);
  EXPECT_FALSE(fs::exists(partial));
}

TEST_F(Log, ALogInUseIsRefused) {
  const std::string file = path("busy.hlog");
  writeSample(file);
  const std::string before = slurp(file);
  {
    LogWriter first(file);
    first.writeHeader({"hypark", "first"}, "0.1.0");
    try {
      LogWriter second(file);
      FAIL() << "a second writer of the same log";
    } catch (const OutputError& e) {
      EXPECT_EQ(std::string(e.what()), "cannot write log " + file + ": another hypark is writing it (" +
                                           LogWriter::partialPath(file) + " is locked)");
    }
    EXPECT_EQ(readLog(LogWriter::partialPath(file)).records.size(), 1u);  // the first's log is untouched
    first.finish();
  }
  EXPECT_NE(slurp(file), before);
  LogWriter after(file);  // released with the first writer
}

TEST_F(Log, RecordsBeforeTheHeaderAreAProgrammingError) {
  LogWriter w(path("run.hlog"));
  EXPECT_THROW(w.writeWorld(problem_.world), std::logic_error);
}

TEST_F(Log, NonUtf8ArgumentsKeepTheLogReadable) {
  const std::string file = path("latin1.hlog");
  {
    LogWriter w(file);
    w.writeHeader({"hypark", "plan", "caf\xE9.csv"}, "0.1.0");
    PlanProblem p = problem_;
    p.name = "caf\xE9";
    w.writePlan(p, config_, result_);
    w.finish();
  }
  const LogReadResult log = readLog(file);
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.records[0].header().command_line(2), "caf\xEF\xBF\xBD.csv");
}

TEST_F(Log, JsonRoundTripsAndIsOneLineUnlessPretty) {
  const std::string file = path("run.hlog");
  writeSample(file);
  const LogReadResult log = readLog(file);
  for (const pb::LogRecord& rec : log.records) {
    const std::string line = recordToJson(rec, false);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    const std::string pretty = recordToJson(rec, true);
    EXPECT_NE(pretty.find('\n'), std::string::npos);
    pb::LogRecord back;
    ASSERT_TRUE(google::protobuf::util::JsonStringToMessage(line, &back).ok());
    EXPECT_TRUE(MessageDifferencer::Equals(back, rec));
  }
  const std::string plan = recordToJson(log.records[2], false);
  EXPECT_NE(plan.find("\"plan\""), std::string::npos);
  EXPECT_NE(plan.find("\"length_m\""), std::string::npos);  // .proto names, not lowerCamelCase
  EXPECT_NE(plan.find("\"cusps\""), std::string::npos);
}

TEST_F(Log, JsonWritesInfiniteClearance) {
  PlanResult r = result_;
  r.metrics.min_clearance_m = std::numeric_limits<double>::infinity();
  pb::LogRecord rec;
  *rec.mutable_plan()->mutable_result() = toProto(r);
  const std::string json = recordToJson(rec, false);
  EXPECT_NE(json.find("Infinity"), std::string::npos) << json;
}

TEST_F(Log, SummaryNamesHeaderCountsAndPlans) {
  const std::string file = path("run.hlog");
  const std::vector<std::size_t> ends = writeSample(file);
  spit(path("cut.hlog"), slurp(file).substr(0, ends[2] - 3));
  std::string summary = summarizeLog(readLog(file));
  for (const char* s : {"format 2", "hypark 0.1.0", "sumo 1.15.0", "hypark plan --tpcap Case1.csv",
                        "3 (1 header, 1 world, 1 plan, 0 take_over, 0 trajectory, 0 step, 0 outcome)",
                        "plan Case1: solved", "cusps 1", "plan 12.8 ms"})
    EXPECT_NE(summary.find(s), std::string::npos) << summary << "\nlacks: " << s;
  const std::string length = "length " + std::to_string(result_.metrics.length_m).substr(0, 4) + " m";
  EXPECT_NE(summary.find(length), std::string::npos) << summary;
  PlanResult failed;
  failed.status = PlanStatus::NoPath;
  failed.reason = "roadmap disconnected";
  {
    LogWriter w(path("failed.hlog"));
    w.writeHeader({"hypark"}, "0.1.0");
    w.writePlan(problem_, config_, failed);
    w.finish();
  }
  summary = summarizeLog(readLog(path("failed.hlog")));
  EXPECT_NE(summary.find("plan Case1: no_path, length -, cusps -, plan 0.0 ms (roadmap disconnected)"),
            std::string::npos)
      << summary;
  summary = summarizeLog(readLog(path("cut.hlog")));
  EXPECT_NE(summary.find("2 (1 header, 1 world, 0 plan, 0 take_over"), std::string::npos) << summary;
  EXPECT_NE(summary.find("warning: "), std::string::npos) << summary;
}

}  // namespace
}  // namespace hypark
