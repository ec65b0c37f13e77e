// The OMPL benchmark's own pieces: OMPL sees exactly hypark's collision
// world, its Reeds–Shepp motions convert to hypark segments that OMPL's
// interpolation agrees with, isolated runs repeat per seed and survive
// crashes, and bench_ompl writes every output for a small real run.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "io/problem_reader.h"
#include "io/tpcap_reader.h"
#include "ompl_bench/bench_rows.h"
#include "ompl_bench/best_paths.h"
#include "ompl_bench/isolated_run.h"
#include "ompl_bench/ompl_car_space.h"
#include "ompl_bench/ompl_planners.h"
#include "ompl_bench/preset_report.h"
#include "support/path_checker.h"
#include "support/tpcap_dir.h"

namespace hypark::bench {
namespace {

namespace fs = std::filesystem;

PlanProblem case1() { return readTpcapFile(test::tpcapCase(1)); }

TEST(OmplCarSpace, ValidityIsHyparksCollisionWorldIncludingHeadingPi) {
  const PlanProblem p = case1();
  const OmplCarSpace space(p);
  std::mt19937 rng(7);
  const Bounds& b = p.world.bounds;
  std::uniform_real_distribution<double> x(b.min_x, b.max_x), y(b.min_y, b.max_y), th(-3.14159, 3.14159);
  int valid = 0, invalid = 0;
  for (int i = 0; i < 2000; ++i) {
    // Every tenth pose faces exactly west: hypark's θ = π is OMPL's −π.
    const Pose2 pose{x(rng), y(rng), i % 10 == 0 ? std::numbers::pi : th(rng)};
    const auto s = space.state(pose);
    const bool ompl_valid =
        space.spaceInformation()->isValid(s.get()) && space.spaceInformation()->satisfiesBounds(s.get());
    ASSERT_EQ(ompl_valid, !space.world().collides(pose)) << pose.x << ", " << pose.y << ", " << pose.theta;
    (ompl_valid ? valid : invalid) += 1;
  }
  EXPECT_GT(valid, 100);
  EXPECT_GT(invalid, 100);
}

TEST(OmplCarSpace, MotionSegmentsFollowOmplsInterpolation) {
  const PlanProblem p = case1();
  const OmplCarSpace space(p);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-12, 12), th(-3.14159, 3.14159);
  auto tmp = space.state(p.start);
  for (int i = 0; i < 300; ++i) {
    const Pose2 a{p.start.x + d(rng), p.start.y + d(rng), th(rng)};
    const Pose2 b{p.start.x + d(rng), p.start.y + d(rng), th(rng)};
    const auto sa = space.state(a), sb = space.state(b);
    const Path path(space.motion(sa.get(), sb.get()));
    ASSERT_NEAR(path.length(), space.stateSpace().distance(sa.get(), sb.get()), 1e-9);
    for (const double t : {0.0, 0.3, 0.5, 0.8, 1.0}) {
      space.stateSpace().interpolate(sa.get(), sb.get(), t, tmp.get());
      const Pose2 ompl_pose = poseOf(tmp.get());
      const auto samples = path.sample(0.001);
      // The sample nearest to arc length t·L is at most 0.5 mm away along the path.
      const PathSample* nearest = &samples.front();
      for (const PathSample& s : samples)
        if (std::abs(s.s_m - t * path.length()) < std::abs(nearest->s_m - t * path.length())) nearest = &s;
      EXPECT_NEAR(nearest->pose.x, ompl_pose.x, 2e-3);
      EXPECT_NEAR(nearest->pose.y, ompl_pose.y, 2e-3);
      EXPECT_NEAR(std::abs(normalizeAngle(nearest->pose.theta - ompl_pose.theta)), 0.0, 2e-3);
    }
    for (const Segment& s : path.segments()) EXPECT_LE(std::abs(s.curvature), p.car.maxCurvature() + 1e-9);
  }
}

TEST(OmplPlanners, RrtConnectOnCase1IsCheckedAndRepeatsPerSeed) {
  const PlanProblem p = case1();
  auto run = [&](std::uint32_t seed) {
    return runIsolated([&] { return runOmplPlanner(p, OmplPlanner::RrtConnectSimplified, 5000, seed); }, 60);
  };
  const PlannerRun a = run(1), b = run(1), c = run(2);
  ASSERT_TRUE(a.solved) << a.note;
  const test::PathCheck check = test::checkPath(a.path, p, 0.005);
  EXPECT_TRUE(check.ok) << check.failure;
  EXPECT_EQ(a.path.segments(), b.path.segments()) << "same seed, same OMPL path";
  ASSERT_TRUE(c.solved) << c.note;
  EXPECT_NE(a.path.segments(), c.path.segments()) << "another seed, another path";
}

// An open 40 m × 24 m yard with a 4 m × 4 m block between start and goal:
// easy enough that every configuration solves it within its budget.
PlanProblem yard() {
  PlanProblem p;
  p.name = "yard";
  p.start = {5.0, 12.0, 0.0};
  p.goal = {33.0, 12.0, std::numbers::pi};
  p.world.bounds = {0.0, 0.0, 40.0, 24.0};
  p.world.obstacles.push_back({ObstacleKind::Polygon, "block", {{18, 10}, {22, 10}, {22, 14}, {18, 14}}, 0.0});
  return p;
}

TEST(OmplPlanners, EveryConfigurationReturnsACheckedPath) {
  const PlanProblem p = yard();
  for (const OmplPlanner which : {OmplPlanner::RrtConnectSimplified, OmplPlanner::RrtConnectHybridized,
                                  OmplPlanner::RrtStar, OmplPlanner::BitStar}) {
    const PlannerRun r = runIsolated([&] { return runOmplPlanner(p, which, 1000, 4); }, 60);
    ASSERT_TRUE(r.solved) << static_cast<int>(which) << ": " << r.note;
    const test::PathCheck check = test::checkPath(r.path, p, 0.005);
    EXPECT_TRUE(check.ok) << static_cast<int>(which) << ": " << check.failure;
  }
}

TEST(IsolatedRun, ReportsACrashAndAnOverrunInsteadOfDying) {
  const PlannerRun crashed = runIsolated(
      []() -> PlannerRun {
        std::raise(SIGSEGV);
        return {};
      },
      10);
  EXPECT_FALSE(crashed.solved);
  EXPECT_NE(crashed.note.find("crashed"), std::string::npos) << crashed.note;
  const PlannerRun slow = runIsolated(
      []() -> PlannerRun {
        ::sleep(30);
        return {};
      },
      0.5);
  EXPECT_FALSE(slow.solved);
  EXPECT_NE(slow.note.find("killed"), std::string::npos) << slow.note;
}

TEST(BenchRows, SummaryCountsCheckerFailuresApartAndTakesMediansOverSuccesses) {
  std::vector<RunRow> rows;
  for (int i = 0; i < 4; ++i) {
    RunRow r;
    r.problem = "P", r.planner = "X", r.seed = i, r.solved = i != 3, r.checker_ok = i < 2;
    r.wall_ms = 10.0 * (i + 1), r.length_m = 5.0 + i, r.cusps = i, r.rs_bound_m = 5.0;
    rows.push_back(r);
  }
  const auto s = summarize(rows);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].runs, 4);
  EXPECT_EQ(s[0].solved, 3);
  EXPECT_EQ(s[0].checker_failures, 1);
  EXPECT_EQ(s[0].successes, 2);
  EXPECT_DOUBLE_EQ(s[0].median_ms, 15.0);
  EXPECT_DOUBLE_EQ(s[0].median_length_m, 5.5);
  EXPECT_DOUBLE_EQ(s[0].median_length_ratio, 1.1);
}

TEST(PresetReport, JudgesTheDefaultSeedBySeedAgainstShortest) {
  auto row = [](const std::string& planner, std::uint32_t seed, double len, int cusps, double rev, double dur) {
    RunRow r;
    r.problem = "p", r.family = "tpcap", r.planner = planner, r.seed = seed, r.solved = true, r.checker_ok = true;
    r.length_m = len, r.cusps = cusps, r.reverse_length_m = rev, r.duration_s = dur;
    return r;
  };
  const std::vector<RunRow> rows{
      row("hypark_hybrid_fr", 1, 20.0, 1, 5.0, 16.0),  // within every bound
      row("hypark_hybrid_short", 1, 19.0, 1, 5.0, 16.5),
      row("hypark_hybrid_fr", 2, 30.0, 0, 30.0, 33.0),  // the reverse loop: too long, too much reverse
      row("hypark_hybrid_short", 2, 19.0, 1, 5.0, 16.5),
      row("ompl_rrtc6_ph", 1, 18.5, 1, 5.0, 16.0),
  };
  const std::string md = presetReport(rows, {});
  EXPECT_NE(md.find("| 1/2 (seed 2: 30.0 m/0 c/30.0 m rev vs 19.0/1/5.0) |"), std::string::npos) << md;
  EXPECT_NE(md.find("1 of 2 seeds meet all three bounds"), std::string::npos) << md;
  // shortest's median 19.0 against the best other planner's 18.5.
  EXPECT_NE(md.find("19.00 / 18.50 **no**"), std::string::npos) << md;
  const std::string svg = tradeoffSvg(rows, "p", {});
  EXPECT_EQ(std::count(svg.begin(), svg.end(), '\n') > 0, true);
  EXPECT_NE(svg.find("data-seed='2' data-cusps='0'"), std::string::npos);
}

TEST(BenchRows, CsvAndBestPathsReadBackExactly) {
  const fs::path dir = fs::temp_directory_path() / ("bench_rows_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  RunRow r;
  r.problem = "lot \"a\", b", r.family = "generated", r.planner = "ompl_rrtc6_ph", r.seed = 7, r.budget_ms = 5000;
  r.solved = true, r.checker_ok = false, r.checker_failure = "collides at s = 3.2 m, pose (1, 2, 0.5)";
  r.wall_ms = 12.345678, r.length_m = 11.25, r.cusps = 3, r.reverse_length_m = 4.5, r.min_clearance_m = 0.03125;
  r.rs_bound_m = 5.75, r.note = "6/6 inputs", r.duration_s = 9.875, r.min_stroke_m = 0.625;
  std::ofstream(dir / "runs.csv") << csvHeader() << "\n" << csvLine(r) << "\n";
  const auto rows = readCsvRows((dir / "runs.csv").string());
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(csvLine(rows[0]), csvLine(r));
  EXPECT_EQ(rows[0].duration_s, 9.875);
  EXPECT_EQ(rows[0].min_stroke_m, 0.625);
  EXPECT_EQ(rows[0].problem, r.problem);
  EXPECT_EQ(rows[0].checker_failure, r.checker_failure);

  const PlannerRun run =
      runIsolated([] { return runOmplPlanner(case1(), OmplPlanner::RrtConnectSimplified, 5000, 1); }, 60);
  ASSERT_TRUE(run.solved);
  BestPaths best;
  best["Case1"]["ompl_rrtc_simplify"] = BestPath{"13.84 m, 2 cusps (seed 1)", run.path};
  writeBestPaths((dir / "best_paths.tsv").string(), best);
  const BestPaths back = readBestPaths((dir / "best_paths.tsv").string());
  EXPECT_EQ(back.at("Case1").at("ompl_rrtc_simplify").caption, "13.84 m, 2 cusps (seed 1)");
  EXPECT_EQ(back.at("Case1").at("ompl_rrtc_simplify").path.segments(), run.path.segments());

  std::ofstream(dir / "bad.csv") << "problem,planner\nx,y\n";
  EXPECT_THROW(readCsvRows((dir / "bad.csv").string()), std::runtime_error);
  fs::remove_all(dir);
}

TEST(BenchOmpl, SmallRunWritesEveryOutput) {
  const fs::path out = fs::temp_directory_path() / ("bench_ompl_test_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = std::string(BENCH_OMPL_BINARY) + " --family tpcap --only Case1 --seeds 2 --budget-ms 3000" +
                          " --reference-ms 400 --output " + out.string() + " 2>/dev/null >/dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  std::ifstream csv(out / "runs.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, csvHeader());
  std::map<std::string, int> per_planner;
  while (std::getline(csv, line)) per_planner[line.substr(6, line.find(',', 13) - 6)]++;
  ASSERT_EQ(per_planner.size(), 9u);  // four hypark presets, C-PRM and four OMPL pipelines
  for (const auto& [planner, n] : per_planner) EXPECT_EQ(n, 2) << planner;
  std::stringstream md;
  md << std::ifstream(out / "results.md").rdbuf();
  EXPECT_NE(md.str().find("## Targets"), std::string::npos);
  EXPECT_NE(md.str().find("| Case1 | OMPL RRTConnect + simplifyMax | "), std::string::npos);
  // The presets section: the default against shortest seed by seed, and its verdicts.
  EXPECT_NE(md.str().find("## Cost presets"), std::string::npos);
  EXPECT_NE(md.str().find("seeds meet all three bounds"), std::string::npos);
  for (const char* f : {"length.svg", "cusps.svg", "pictures/Case1.svg", "tradeoff/Case1.svg"}) {
    std::stringstream svg;
    svg << std::ifstream(out / f).rdbuf();
    EXPECT_EQ(svg.str().rfind("<svg", 0), 0u) << f;
  }
  const PlanProblem snapshot = readProblemFile((out / "problems/Case1.pbtxt").string());
  EXPECT_EQ(snapshot.start, case1().start);
  EXPECT_EQ(snapshot.world.obstacles.size(), case1().world.obstacles.size());

  // Rerun only C-PRM and take the rest from the first run: same rows for them.
  const fs::path again = out.string() + "_reuse";
  const std::string cmd2 = std::string(BENCH_OMPL_BINARY) + " --family tpcap --only Case1 --seeds 2 --planner" +
                           " hypark_cprm --reuse " + out.string() + " --output " + again.string() +
                           " 2>/dev/null >/dev/null";
  ASSERT_EQ(std::system(cmd2.c_str()), 0) << cmd2;
  const auto first = readCsvRows((out / "runs.csv").string()), second = readCsvRows((again / "runs.csv").string());
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (first[i].planner == "hypark_cprm") continue;  // the one planner run again
    EXPECT_EQ(csvLine(first[i]), csvLine(second[i]));
  }
  std::stringstream picture;
  picture << std::ifstream(again / "pictures/Case1.svg").rdbuf();
  EXPECT_NE(picture.str().find("data-planner='ompl_bitstar_10s'"), std::string::npos);
  fs::remove_all(out);
  fs::remove_all(again);
}

}  // namespace
}  // namespace hypark::bench
