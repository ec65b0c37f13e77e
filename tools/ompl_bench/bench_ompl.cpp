// hypark against OMPL, side by side in one run: the same problems, the same
// car, the same collision world (OmplCarSpace wraps hypark's CollisionWorld
// as OMPL's validity checker and motion validator), every path judged by
// hypark's independent path checker.
//
//   bench_ompl [--seeds 20] [--output DIR] [--family tpcap --family scenario --family generated]
//              [--only NAME ...] [--planner ID ...] [--reference-ms 10000] [--reference-seeds N]
//
// Writes DIR/runs.csv (one row per run, appended as it goes), DIR/results.md
// (targets and the full table), DIR/length.svg and DIR/cusps.svg, one picture
// per problem in DIR/pictures/ (their paths in DIR/best_paths.tsv), and the problems themselves (snapshots of
// the SUMO scenarios included) as plan requests in DIR/problems/, which
// `hypark plan --problem` and `bench_ompl --problem` read back.
// `--planner ID --reuse OLD_DIR` runs only those planners and takes every other
// planner's rows and paths from OLD_DIR (e.g. the 10 s reference).
#include <ompl/config.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "collision/collision_world.h"
#include "core/path_metrics.h"
#include "core/sample_quantile.h"
#include "core/version.h"
#include "io/problem_reader.h"
#include "ompl_bench/bench_problems.h"
#include "ompl_bench/bench_report.h"
#include "ompl_bench/bench_rows.h"
#include "ompl_bench/best_paths.h"
#include "ompl_bench/isolated_run.h"
#include "ompl_bench/ompl_planners.h"
#include "ompl_bench/preset_report.h"
#include "plan/maneuver_planner.h"
#include "plan/reeds_shepp.h"
#include "plan/trajectory.h"
#include "problems/problem_classes.h"
#include "support/path_checker.h"

namespace fs = std::filesystem;
using namespace hypark;
using namespace hypark::bench;

namespace {

struct Options {
  std::string tpcap_dir;
  std::string scenarios_dir{HYPARK_SCENARIOS_DIR};
  std::string output{"bench_ompl_results"};
  std::vector<std::string> families{"tpcap", "scenario", "generated", "classes"};
  std::vector<std::string> only;
  std::vector<std::string> problem_files;
  std::vector<std::string> planners;
  std::string reuse;
  int hypark_threads{1};
  int seeds{20};
  int first_seed{1};
  int reference_seeds{-1};
  double budget_ms{5000.0};
  double reference_ms{10000.0};
  std::string reference{"bitstar"};
  double checker_spacing_m{0.005};
};

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

std::string fileName(std::string name) {
  for (char& c : name)
    if (c == '/' || c == ' ') c = '_';
  return name;
}

double medianWallMs(const std::vector<RunRow>& rows, const std::string& problem, const std::string& planner) {
  std::vector<double> ok, all;
  for (const RunRow& r : rows)
    if (r.problem == problem && r.planner == planner) (r.success() ? ok : all).push_back(r.wall_ms);
  return sampleQuantile(ok.empty() ? all : ok, 0.5);
}

// hypark counts its work; its wall-clock limit is only a safety stop (its default).
PlannerRun runHypark(const PlanProblem& problem, int k, const std::string& preset, std::uint32_t seed, int threads) {
  HybridConfig config;
  config.k = k;
  config.threads = threads;  // 1 by default: OMPL's planners use one core
  config.cprm.seed = seed;
  config.cprm.weights = costPreset(preset);
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult result = planManeuver(problem, config);
  PlannerRun run;
  run.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  run.solved = result.solved();
  run.path = result.path;
  run.note = result.solved() ? std::string() : toString(result.status) + ": " + result.reason;
  return run;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  o.tpcap_dir = std::getenv("HYPARK_TPCAP_DIR") ? std::getenv("HYPARK_TPCAP_DIR") : HYPARK_DEFAULT_TPCAP_DIR;
  std::vector<PlannerLabel> all_planners{
      {"hypark_cprm", "hypark C-PRM (k = 1)"},
      {"hypark_hybrid_fr", "hypark hybrid k = 6 fewest-reversals"},
      {"hypark_hybrid_short", "hypark hybrid k = 6 shortest"},
      {"hypark_hybrid_smooth", "hypark hybrid k = 6 smooth"},
      {"hypark_hybrid_safe", "hypark hybrid k = 6 safe"},
      {"ompl_rrtc_simplify", "OMPL RRTConnect + simplifyMax"},
      {"ompl_rrtstar_eqtime", "OMPL RRT* (hybrid's median time)"},
      {"ompl_rrtc6_ph", "OMPL 6 × RRTConnect + PathHybridization"},
      {"ompl_bitstar_10s", "OMPL long-budget reference"},
  };
  CLI::App app{"hypark against OMPL on the same problems, car and collision world"};
  app.add_option("--tpcap-dir", o.tpcap_dir, "folder of the TPCAP cases (default $HYPARK_TPCAP_DIR)");
  app.add_option("--scenarios", o.scenarios_dir, "folder of the SUMO scenarios to snapshot");
  app.add_option("--output", o.output, "results folder");
  app.add_option("--family", o.families, "problem families: tpcap, scenario, generated, classes")
      ->check(CLI::IsMember({"tpcap", "scenario", "generated", "classes"}));
  app.add_option("--problem", o.problem_files, "also these plan requests (.pbtxt, as DIR/problems/ holds)");
  app.add_option("--only", o.only, "only the problems with these names");
  std::vector<std::string> ids;
  for (const auto& p : all_planners) ids.push_back(p.id);
  app.add_option("--planner", o.planners, "run only these planners")->check(CLI::IsMember(ids));
  app.add_option("--reuse", o.reuse, "take the other planners' runs and paths from this earlier results folder");
  app.add_option("--hypark-threads", o.hypark_threads, "threads of hypark's k runs (OMPL's planners use one)")
      ->check(CLI::Range(1, 64));
  app.add_option("--seeds", o.seeds, "seeds per planner and problem")->check(CLI::PositiveNumber);
  app.add_option("--first-seed", o.first_seed, "first seed");
  app.add_option("--reference-seeds", o.reference_seeds, "seeds of the long-budget reference (default --seeds)");
  app.add_option("--budget-ms", o.budget_ms, "time budget of OMPL's first-solution planners (hypark counts work)")
      ->check(CLI::PositiveNumber);
  app.add_option("--reference-ms", o.reference_ms, "budget of the long-budget reference")->check(CLI::PositiveNumber);
  app.add_option("--reference", o.reference, "the long-budget reference planner")
      ->check(CLI::IsMember({"bitstar", "rrtstar"}));
  app.add_option("--checker-spacing-m", o.checker_spacing_m, "footprint spacing of the independent path checker")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  if (o.reference_seeds < 0) o.reference_seeds = o.seeds;
  for (PlannerLabel& p : all_planners)
    if (p.id == "ompl_bitstar_10s")
      p.label = std::string("OMPL ") + (o.reference == "bitstar" ? "BIT*" : "RRT*") + " " +
                std::to_string(static_cast<int>(o.reference_ms / 1000)) + " s (reference)";
  auto runs = [&](const std::string& id) {
    return o.planners.empty() || std::find(o.planners.begin(), o.planners.end(), id) != o.planners.end();
  };
  auto wanted = [&](const std::string& family) {
    return std::find(o.families.begin(), o.families.end(), family) != o.families.end();
  };

  std::vector<BenchProblem> problems;
  try {
    fs::create_directories(fs::path(o.output) / "problems");
    fs::create_directories(fs::path(o.output) / "pictures");
    if (wanted("tpcap"))
      for (auto& p : tpcapProblems(o.tpcap_dir)) problems.push_back(std::move(p));
    if (wanted("scenario"))
      for (auto& p : shippedScenarioSnapshots(o.scenarios_dir)) problems.push_back(std::move(p));
    if (wanted("generated"))
      for (auto& p : generatedLotSnapshots((fs::path(o.output) / "lots").string())) problems.push_back(std::move(p));
    if (wanted("classes"))
      for (const std::string& cls : problemClassNames())
        for (std::uint64_t instance = 1; instance <= 3; ++instance)
          problems.push_back({"classes", generatedProblem(cls, instance)});
    for (const std::string& f : o.problem_files) problems.push_back({"file", readProblemFile(f)});
  } catch (const std::exception& e) {
    std::cerr << "bench_ompl: " << e.what() << "\n";
    return 1;
  }
  if (!o.only.empty())
    std::erase_if(problems, [&](const BenchProblem& p) {
      return std::find(o.only.begin(), o.only.end(), p.problem.name) == o.only.end();
    });
  if (problems.empty()) {
    std::cerr << "bench_ompl: no problem left to run\n";
    return 1;
  }

  // Rows and pictures of planners not run now come from --reuse DIR.
  std::vector<RunRow> reused;
  BestPaths reused_best;
  if (!o.reuse.empty()) {
    try {
      reused = readCsvRows((fs::path(o.reuse) / "runs.csv").string());
      reused_best = readBestPaths((fs::path(o.reuse) / "best_paths.tsv").string());
    } catch (const std::exception& e) {
      std::cerr << "bench_ompl: --reuse: " << e.what() << "\n";
      return 1;
    }
  }
  const std::string csv_path = (fs::path(o.output) / "runs.csv").string();
  std::ofstream csv(csv_path, std::ios::trunc);
  csv << csvHeader() << "\n";
  std::vector<RunRow> rows;
  BestPaths best;
  for (const BenchProblem& bp : problems) {
    const PlanProblem& problem = bp.problem;
    writeProblemFile((fs::path(o.output) / "problems" / (fileName(problem.name) + ".pbtxt")).string(), problem);
    const CollisionWorld metrics_world(problem.world, problem.car);
    const double rs_bound = reedsSheppLength(problem.start, problem.goal, problem.car.minTurningRadius_m());
    for (const PlannerLabel& pl : all_planners) {
      if (!runs(pl.id)) {
        int taken = 0;
        for (const RunRow& r : reused)
          if (r.problem == problem.name && r.planner == pl.id) csv << csvLine(r) << "\n", rows.push_back(r), ++taken;
        if (taken > 0 && reused_best[problem.name].count(pl.id))
          best[problem.name][pl.id] = reused_best[problem.name][pl.id];
        if (taken > 0)
          std::fprintf(stderr, "%-28s %-22s %d rows from %s\n", problem.name.c_str(), pl.id.c_str(), taken,
                       o.reuse.c_str());
        continue;
      }
      const bool reference = pl.id == "ompl_bitstar_10s";
      double budget = o.budget_ms;
      if (pl.id == "ompl_rrtstar_eqtime") {
        budget = medianWallMs(rows, problem.name, "hypark_hybrid_fr");
        if (!std::isfinite(budget)) {
          std::cerr << "bench_ompl: " << problem.name << ": RRT* at equal time needs hypark_hybrid_fr's runs\n";
          continue;
        }
      }
      if (reference) budget = o.reference_ms;
      const int seeds = reference ? o.reference_seeds : o.seeds;
      int successes = 0;
      for (int i = 0; i < seeds; ++i) {
        const auto seed = static_cast<std::uint32_t>(o.first_seed + i);
        PlannerRun run;
        if (pl.id == "hypark_cprm")
          run = runHypark(problem, 1, "fewest-reversals", seed, o.hypark_threads);
        else if (pl.id == "hypark_hybrid_fr")
          run = runHypark(problem, 6, "fewest-reversals", seed, o.hypark_threads);
        else if (pl.id == "hypark_hybrid_short")
          run = runHypark(problem, 6, "shortest", seed, o.hypark_threads);
        else if (pl.id == "hypark_hybrid_smooth")
          run = runHypark(problem, 6, "smooth", seed, o.hypark_threads);
        else if (pl.id == "hypark_hybrid_safe")
          run = runHypark(problem, 6, "safe", seed, o.hypark_threads);
        else {
          const OmplPlanner which = pl.id == "ompl_rrtc_simplify"    ? OmplPlanner::RrtConnectSimplified
                                    : pl.id == "ompl_rrtstar_eqtime" ? OmplPlanner::RrtStar
                                    : pl.id == "ompl_rrtc6_ph"       ? OmplPlanner::RrtConnectHybridized
                                    : o.reference == "bitstar"       ? OmplPlanner::BitStar
                                                                     : OmplPlanner::RrtStar;
          run = runIsolated([&] { return runOmplPlanner(problem, which, budget, seed); }, budget / 1000.0 * 3 + 60);
        }
        RunRow r;
        r.problem = problem.name, r.family = bp.family, r.planner = pl.id, r.seed = seed, r.budget_ms = budget;
        r.solved = run.solved, r.wall_ms = run.wall_ms, r.rs_bound_m = rs_bound, r.note = run.note;
        if (run.solved) {
          const test::PathCheck check = test::checkPath(run.path, problem, o.checker_spacing_m);
          r.checker_ok = check.ok;
          r.checker_failure = check.failure;
          const PathMetrics m = computeMetrics(
              run.path, [&](const Pose2& p) { return metrics_world.clearance(p); }, 0.05);
          r.length_m = m.length_m, r.cusps = m.cusps, r.reverse_length_m = m.reverse_length_m;
          r.min_clearance_m = m.min_clearance_m;
          r.duration_s = maneuverDuration_s(run.path, TrajectoryLimits{}), r.min_stroke_m = m.min_stroke_m;
          if (r.checker_ok) {
            ++successes;
            const auto known = best[problem.name].find(pl.id);
            if (known == best[problem.name].end() || r.length_m < known->second.path.length()) {
              std::ostringstream c;
              c.imbue(std::locale::classic());
              c.precision(2);
              c << std::fixed << r.length_m << " m, " << r.cusps << " cusps (seed " << seed << ")";
              best[problem.name][pl.id] = BestPath{c.str(), run.path};
            }
          }
        }
        csv << csvLine(r) << "\n" << std::flush;
        rows.push_back(std::move(r));
      }
      std::fprintf(stderr, "%-28s %-22s %2d/%2d  median %.0f ms\n", problem.name.c_str(), pl.id.c_str(), successes,
                   seeds, medianWallMs(rows, problem.name, pl.id));
    }
  }
  // The report's columns: every planner that has rows, in the fixed order.
  std::vector<PlannerLabel> planners;
  for (const PlannerLabel& pl : all_planners)
    if (std::any_of(rows.begin(), rows.end(), [&](const RunRow& r) { return r.planner == pl.id; }))
      planners.push_back(pl);
  for (const BenchProblem& bp : problems)
    std::ofstream(fs::path(o.output) / "pictures" / (fileName(bp.problem.name) + ".svg"))
        << problemPictureSvg(bp.problem, planners, best[bp.problem.name]);
  writeBestPaths((fs::path(o.output) / "best_paths.tsv").string(), best);

  std::ostringstream pre;
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d", std::gmtime(&now));
  pre << "# hypark against OMPL\n\n"
      << "- machine: " << cpuModel() << ", " << std::thread::hardware_concurrency() << " cores; one run at a time; "
      << "OMPL single-threaded, hypark's k runs on " << o.hypark_threads << " thread(s)\n"
      << "- hypark " << hyparkVersion() << ", OMPL " << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.'
      << OMPL_PATCH_VERSION << " (Debian libompl-dev), " << date << "\n"
      << "- seeds " << o.first_seed << "–" << o.first_seed + o.seeds - 1
      << " per planner and problem (reference: " << o.reference_seeds << "); first-solution budget " << o.budget_ms
      << " ms; reference budget " << o.reference_ms << " ms\n"
      << "- every path checked by hypark's independent checker, footprint every " << o.checker_spacing_m << " m\n"
      << "- command:";
  for (int i = 0; i < argc; ++i) pre << ' ' << argv[i];
  pre << "\n";
  const auto summaries = summarize(rows);
  std::ofstream(fs::path(o.output) / "results.md")
      << markdownReport(summaries, planners, TargetPlanners{}, pre.str()) << "\n"
      << presetReport(rows, planners);
  fs::create_directories(fs::path(o.output) / "tradeoff");
  for (const BenchProblem& bp : problems)
    std::ofstream(fs::path(o.output) / "tradeoff" / (fileName(bp.problem.name) + ".svg"))
        << tradeoffSvg(rows, bp.problem.name, planners);
  std::ofstream(fs::path(o.output) / "length.svg") << metricPlotSvg(rows, planners, "length_ratio");
  std::ofstream(fs::path(o.output) / "cusps.svg") << metricPlotSvg(rows, planners, "cusps");
  std::cout << "bench_ompl: " << rows.size() << " runs; " << csv_path << ", "
            << (fs::path(o.output) / "results.md").string() << ", length.svg, cusps.svg, pictures/, tradeoff/\n";
  return 0;
}
