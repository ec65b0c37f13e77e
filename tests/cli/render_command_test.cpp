// End-to-end tests of `hypark render`: the real binary on the log of a real
// run of the perpendicular lot (and of a plan), the pictures it writes, and
// its one-line errors.
#include "cli/render_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <pugixml.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/run_log.h"
#include "support/hypark_command.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::fileText;
using test::isOneLine;
using test::runHypark;
using test::tempPath;

pugi::xml_document parseFile(const std::string& path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result ok = doc.load_file(path.c_str());
  EXPECT_TRUE(ok) << path << ": " << ok.description();
  return doc;
}

pugi::xml_node byId(const pugi::xml_document& doc, const std::string& id) {
  return doc.select_node(("//*[@id='" + id + "']").c_str()).node();
}

std::set<std::string> vehicleIds(const pugi::xml_document& doc) {
  std::set<std::string> ids;
  for (const pugi::xpath_node& n : doc.select_nodes("//*[@class='vehicle']/text")) ids.insert(n.node().text().get());
  return ids;
}

std::set<std::string> nearbyIds(const RunStep& step) {
  std::set<std::string> ids;
  for (const NearbyVehicle& v : step.nearby) ids.insert(v.id);
  return ids;
}

std::string seconds(double t_s, int decimals = 3) {
  std::ostringstream o;
  o.precision(decimals);
  o << std::fixed << t_s;
  return o.str();
}

/// One real run of the perpendicular lot, logged, shared by the tests (SUMO
/// is deterministic: the same run every time), and what its log holds.
class RenderCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    log_ = tempPath("render_run.log");
    const auto r = runHypark("run " + test::shippedScenario("perpendicular_lot") + " --log " + log_);
    // Whatever the outcome (parked, or blocked by traffic: exit 2), the log is what is drawn.
    ASSERT_TRUE(r.status == 0 || r.status == 2) << r.err;
    run_ = readRunLog(log_);
    ASSERT_TRUE(run_.outcome);
    ASSERT_FALSE(run_.steps.empty());
    ASSERT_TRUE(run_.take_over);
  }
  static void TearDownTestSuite() { fs::remove(log_); }

  /// The first step with another vehicle near the ego.
  static const RunStep* stepWithTraffic() {
    for (const RunStep& s : run_.steps)
      if (!s.nearby.empty()) return &s;
    return nullptr;
  }
  static double beginS() { return run_.take_over->t_s; }
  static double endS() { return run_.steps.back().t_s; }

  static std::string log_;
  static RunRecord run_;
};

std::string RenderCommand::log_;
RunRecord RenderCommand::run_;

TEST_F(RenderCommand, PictureOfTheWholeRun) {
  const std::string svg = tempPath("render_end.svg");
  const auto r = runHypark("render " + log_ + " --svg " + svg);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("svg: " + svg), std::string::npos);
  const auto doc = parseFile(svg);
  for (const char* id :
       {"world", "input-paths", "hybrid-path", "executed-path", "ego-trail", "ego", "vehicles", "start-goal", "legend"})
    EXPECT_TRUE(byId(doc, id)) << id;
  // The plan in force at the end: its path by gear.
  EXPECT_GE(byId(doc, "hybrid-path").select_nodes("polyline").size(), 2u);
  EXPECT_GT(byId(doc, "input-paths").select_nodes("polyline").size(), 0u);
  // One point of the executed path per commanded step.
  std::istringstream points(byId(doc, "executed-path").attribute("points").value());
  std::size_t count = 0;
  for (std::string p; points >> p;) ++count;
  EXPECT_EQ(count, run_.steps.size());
  // The world's obstacles (parked cars, kerbs) are drawn.
  EXPECT_GT(byId(doc, "world").select_nodes("polygon").size(), 5u);
  const std::string outcome = byId(doc, "outcome").text().get();
  EXPECT_EQ(outcome.find(std::string("perpendicular_lot — ") + toString(run_.outcome->status)), 0u) << outcome;
  const std::string metrics = byId(doc, "metrics").text().get();
  EXPECT_NE(metrics.find(std::to_string(run_.outcome->replans) + " replans"), std::string::npos) << metrics;
  const std::string time = byId(doc, "time").text().get();
  EXPECT_NE(time.find("t = " + seconds(endS(), 2) + " s"), std::string::npos) << time;
  fs::remove(svg);
}

TEST_F(RenderCommand, AtChangesWhichVehiclesAppear) {
  const RunStep* busy = stepWithTraffic();
  ASSERT_TRUE(busy) << "no other vehicle ever came near the ego";
  const RunStep* other = nullptr;  // a step with other vehicles around (the first step has none, usually)
  for (const RunStep& s : run_.steps)
    if (!other && nearbyIds(s) != nearbyIds(*busy)) other = &s;
  ASSERT_TRUE(other);
  auto drawnAt = [&](const RunStep& step) {
    const std::string svg = tempPath("render_at.svg");
    const auto r = runHypark("render " + log_ + " --svg " + svg + " --at " + seconds(step.t_s));
    EXPECT_EQ(r.status, 0) << r.err;
    const auto ids = vehicleIds(parseFile(svg));
    fs::remove(svg);
    return ids;
  };
  EXPECT_EQ(drawnAt(*busy), nearbyIds(*busy));
  EXPECT_EQ(drawnAt(*other), nearbyIds(*other));
  // Without --at: the end of the run.
  const std::string svg = tempPath("render_at_end.svg");
  ASSERT_EQ(runHypark("render " + log_ + " --svg " + svg).status, 0);
  EXPECT_EQ(vehicleIds(parseFile(svg)), nearbyIds(run_.steps.back()));
  fs::remove(svg);
}

TEST_F(RenderCommand, AnimateLastsTheRun) {
  const std::string svg = tempPath("render_anim.svg");
  const auto r = runHypark("render " + log_ + " --svg " + svg + " --animate");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = parseFile(svg);
  const auto animations = doc.select_nodes("//*[local-name()='animate']");
  ASSERT_GT(animations.size(), 10u);
  const std::string dur = seconds(endS() - beginS()) + "s";
  for (const pugi::xpath_node& a : animations) EXPECT_EQ(a.node().attribute("dur").value(), dur);
  const pugi::xml_node ego_moves = byId(doc, "ego").select_node("animate[@attributeName='points']").node();
  ASSERT_TRUE(ego_moves);
  const std::string values = ego_moves.attribute("values").value();
  EXPECT_EQ(static_cast<std::size_t>(std::count(values.begin(), values.end(), ';')), run_.steps.size());
  // Every vehicle that came near has its moving group.
  std::set<std::string> ever;
  for (const RunStep& s : run_.steps)
    for (const NearbyVehicle& v : s.nearby) ever.insert(v.id);
  EXPECT_EQ(vehicleIds(doc), ever);
  fs::remove(svg);
}

TEST_F(RenderCommand, FramesEveryHalfSecond) {
  const std::string dir = tempPath("render_frames");
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir + "/frame_9999.svg") << "stale";
  std::ofstream(dir + "/notes.txt") << "mine";
  const auto r = runHypark("render " + log_ + " --frames " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const double span = endS() - beginS();
  const auto whole = static_cast<std::size_t>(std::floor(span / 0.5 + 1e-6));
  const bool end_between = span - 0.5 * static_cast<double>(whole) > 1e-6;
  const std::size_t expected = whole + 1 + (end_between ? 1 : 0);
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(dir)) frames += e.path().extension() == ".svg";
  EXPECT_EQ(frames, expected);
  char last[32];
  std::snprintf(last, sizeof last, "/frame_%04zu.svg", expected - 1);
  EXPECT_TRUE(fs::exists(dir + "/frame_0000.svg"));
  EXPECT_TRUE(fs::exists(dir + last));
  EXPECT_FALSE(fs::exists(dir + "/frame_9999.svg"));  // left by a longer run: gone
  EXPECT_TRUE(fs::exists(dir + "/notes.txt"));        // not a frame: kept
  // The first frame is the take-over: the ego at its start, nothing executed yet.
  const auto first = parseFile(dir + "/frame_0000.svg");
  EXPECT_TRUE(byId(first, "ego"));
  EXPECT_STREQ(byId(first, "executed-path").attribute("points").value(), "");
  fs::remove_all(dir);
}

TEST_F(RenderCommand, PngIsAPng) {
  const std::string png = tempPath("render.png");
  const auto r = runHypark("render " + log_ + " --png " + png);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(fileText(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  fs::remove(png);
}

TEST_F(RenderCommand, MissingConverterNamesThePackageAndWritesNothing) {
  RenderOptions o;
  o.log_file = log_;
  o.svg_file = tempPath("render_noconv.svg");
  o.png_file = tempPath("render_noconv.png");
  o.rsvg_convert = "hypark-test-no-such-converter";
  ::testing::internal::CaptureStderr();
  const int status = runRenderCommand(o);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 1);
  EXPECT_TRUE(isOneLine(err)) << err;
  EXPECT_NE(err.find("librsvg2-bin"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(o.svg_file));
  EXPECT_FALSE(fs::exists(o.png_file));
}

TEST_F(RenderCommand, AtOutsideTheRunIsAOneLineError) {
  const std::string svg = tempPath("render_outside.svg");
  for (const std::string& at : {seconds(endS() + 1.0), seconds(beginS() - 1.0), std::string("-5")}) {
    const auto r = runHypark("render " + log_ + " --svg " + svg + " --at " + at);
    EXPECT_EQ(r.status, 1) << at << ": " << r.err;
    EXPECT_TRUE(isOneLine(r.err)) << r.err;
    EXPECT_NE(r.err.find("--at"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(svg));
  }
}

TEST_F(RenderCommand, UnwritableOutputsNameTheFile) {
  auto r = runHypark("render " + log_ + " --svg /nonexistent_dir/run.svg");
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("/nonexistent_dir/run.svg"), std::string::npos) << r.err;

  const std::string file = tempPath("render_not_a_dir");
  std::ofstream(file) << "x";
  r = runHypark("render " + log_ + " --frames " + file + "/frames");
  EXPECT_EQ(r.status, 3);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find(file + "/frames"), std::string::npos) << r.err;
  fs::remove(file);

  r = runHypark("render " + log_ + " --png /nonexistent_dir/run.png");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("/nonexistent_dir/run.png"), std::string::npos) << r.err;
}

TEST(RenderCommandErrors, MissingOrCorruptLogIsTheReadersMessage) {
  const std::string svg = tempPath("render_nolog.svg");
  auto r = runHypark("render /nonexistent/run.log --svg " + svg);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("cannot read log /nonexistent/run.log"), std::string::npos) << r.err;

  const std::string corrupt = tempPath("render_corrupt.log");
  std::ofstream(corrupt) << "this is no hypark log, just some text that goes on for a while";
  r = runHypark("render " + corrupt + " --svg " + svg);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find(corrupt), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(svg));
  fs::remove(corrupt);
}

TEST(RenderCommandErrors, NothingToWrite) {
  const auto r = runHypark("render /nonexistent/run.log");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("--svg"), std::string::npos) << r.err;
}

TEST(RenderCommandPlanLog, RendersThePlanButDoesNotAnimate) {
  const std::string log = tempPath("render_plan.log"), svg = tempPath("render_plan.svg");
  auto r = runHypark("plan --example parallel --log " + log);
  ASSERT_EQ(r.status, 0) << r.err;
  r = runHypark("render " + log + " --svg " + svg);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = parseFile(svg);
  EXPECT_GE(byId(doc, "hybrid-path").select_nodes("polyline").size(), 1u);
  EXPECT_FALSE(byId(doc, "ego"));
  EXPECT_TRUE(vehicleIds(doc).empty());
  fs::remove(svg);
  r = runHypark("render " + log + " --svg " + svg + " --animate");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(isOneLine(r.err)) << r.err;
  EXPECT_FALSE(fs::exists(svg));
  fs::remove(log);
}

}  // namespace
}  // namespace hypark
