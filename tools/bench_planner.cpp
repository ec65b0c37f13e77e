// hypark's planner benchmark: plans the public TPCAP cases (and optionally the
// built-in examples) over several seeds and prints a markdown table per run.
//
//   bench_planner [--seeds 10] [--k 1] [--objective fewest-reversals] [--threads 1] [--reuse]
//
// With --k 1 (plain C-PRM): per case the success rate, median and p95 plan
// time, median length, cusps and minimum clearance. With --k > 1 the table
// adds, as medians over the seeds, the best input path (lowest cost) and the
// mean input path next to the hybrid, and the hybridization time. With
// --reuse: per case the plan that builds its roadmaps (cold) next to the same
// query again on them (reused, as a replan or the next car in the lot).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "core/sample_quantile.h"
#include "io/tpcap_reader.h"
#include "plan/maneuver_planner.h"
#include "plan/roadmap_library.h"
#include "problems/example_problems.h"
#include "problems/problem_classes.h"

namespace {

double median(const std::vector<double>& v) { return hypark::sampleQuantile(v, 0.5); }

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

// CPU time of the whole process (every thread): unlike the wall clock, it
// hardly moves when other work shares the machine.
double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double timing(const hypark::PlanResult& r, const std::string& phase) {
  for (const auto& t : r.timings)
    if (t.phase == phase) return t.ms;
  return 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hypark planner benchmark on the public TPCAP cases"};
  std::string dir = std::getenv("HYPARK_TPCAP_DIR") ? std::getenv("HYPARK_TPCAP_DIR") : HYPARK_DEFAULT_TPCAP_DIR;
  int seeds = 10, first = 1, last = -1;
  hypark::HybridConfig base;
  base.k = 1;
  base.threads = 1;
  std::string objective{hypark::kDefaultCostPreset};
  std::vector<std::string> examples;
  app.add_option("--tpcap-dir,--dir", dir,
                 "folder of CaseN.csv, every case in it (default $HYPARK_TPCAP_DIR or ../shared/benchmarks/tpcap)");
  app.add_option("--seeds", seeds, "seeds per case")->check(CLI::PositiveNumber);
  app.add_option("--first", first, "first case");
  app.add_option("--last", last, "last case (default: the highest in the folder)");
  app.add_option("--example", examples, "also plan these built-in examples");
  std::vector<std::string> classes;
  app.add_option("--class", classes, "also plan instances 1-3 of these generated problem classes")
      ->check(CLI::IsMember(hypark::problemClassNames()));
  app.add_option("--k", base.k, "C-PRM paths to hybridize (1 = plain C-PRM)")->check(CLI::Range(1, 64));
  app.add_option("--threads", base.threads, "worker threads for the k runs")->check(CLI::Range(1, 64));
  app.add_option("--objective", objective, "cost preset")->check(CLI::IsMember(hypark::costPresetNames()));
  app.add_option("--density", base.cprm.control_nodes_per_100m2, "control nodes per 100 m²");
  app.add_option("--candidates", base.cprm.start_goal_candidates, "roadmap states a start or goal connects to");
  app.add_option("--crossover-radius", base.crossover_radius_m, "hybridization crossover radius, m");
  app.add_option("--crossovers", base.crossovers_per_path, "crossovers per state and path");
  app.add_option("--hybrid-rounds", base.hybrid_rounds, "hybridization rounds");
  app.add_option("--state-spacing", base.state_spacing_m, "hybridization state spacing, m");
  app.add_option("--run-noise", base.run_cost_noise, "edge-cost noise of runs 1..k-1 on the shared roadmap");
  app.add_flag("--shared-roadmap", base.shared_roadmap, "the k runs share one roadmap (edge-cost noise for diversity)");
  bool reuse = false;
  app.add_flag("--reuse", reuse, "cold plan (builds the roadmaps) vs the same query on the reused roadmaps");
  bool phase_timings = false;
  app.add_flag("--timings", phase_timings,
               "also print each case's median time per planner phase (ms, summed over runs)");
  CLI11_PARSE(app, argc, argv);
  base.cprm.weights = hypark::costPreset(objective);

  std::vector<hypark::PlanProblem> problems;
  try {
    for (const auto& [n, path] : hypark::tpcapCaseFiles(dir))
      if (n >= first && (last < 0 || n <= last)) problems.push_back(hypark::readTpcapFile(path));
    for (const std::string& e : classes)
      for (int instance = 1; instance <= 3; ++instance)
        problems.push_back(hypark::generatedProblem(e, static_cast<std::uint64_t>(instance)));
    for (const std::string& e : examples) problems.push_back(hypark::exampleProblem(e));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_planner: %s\n", e.what());
    return 1;
  }
  std::printf("# hypark, k = %d, objective %s, %d seeds, %d thread(s); %s, %u hardware threads\n\n", base.k,
              objective.c_str(), seeds, base.threads, cpuModel().c_str(), std::thread::hardware_concurrency());
  if (reuse) {
    std::printf(
        "| case | solved | cold median ms | cold median CPU ms | reused median ms | reused p95 ms |"
        " reused median CPU ms | reused p95 CPU ms |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
    std::vector<double> all_reused, all_reused_cpu;
    for (const hypark::PlanProblem& problem : problems) {
      std::vector<double> cold, cold_cpu, warm, warm_cpu;
      int solved = 0;
      for (int s = 1; s <= seeds; ++s) {
        hypark::HybridConfig cfg = base;
        cfg.cprm.seed = static_cast<std::uint64_t>(s);
        hypark::RoadmapLibrary roadmaps;
        double cpu0 = processCpuMs();
        const hypark::PlanResult c = hypark::planManeuver(problem, cfg, nullptr, &roadmaps);
        cold_cpu.push_back(processCpuMs() - cpu0);
        cold.push_back(c.plan_ms);
        cpu0 = processCpuMs();
        const hypark::PlanResult r = hypark::planManeuver(problem, cfg, nullptr, &roadmaps);
        warm_cpu.push_back(processCpuMs() - cpu0);
        warm.push_back(r.plan_ms);
        if (r.solved()) ++solved;
      }
      all_reused.push_back(median(warm));
      all_reused_cpu.push_back(median(warm_cpu));
      std::printf("| %s | %d/%d | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n", problem.name.c_str(), solved, seeds,
                  median(cold), median(cold_cpu), median(warm), hypark::sampleQuantile(warm, 0.95), median(warm_cpu),
                  hypark::sampleQuantile(warm_cpu, 0.95));
      std::fflush(stdout);
    }
    std::printf("\nmedian over cases of the reused query's median: %.1f ms wall, %.1f ms CPU\n", median(all_reused),
                median(all_reused_cpu));
    return 0;
  }
  if (base.k == 1) {
    std::printf(
        "| case | solved | median ms | p95 ms | median CPU ms | p95 CPU ms | median length m | median cusps |"
        " median min clearance m |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  } else {
    std::printf(
        "| case | solved | best input length m | mean input length m | hybrid length m | best input cusps |"
        " hybrid cusps | best input cost | hybrid cost | hybridization ms | median plan ms | p95 plan ms |"
        " median CPU ms | p95 CPU ms |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  }
  for (const hypark::PlanProblem& problem : problems) {
    std::vector<double> cpu_ms;
    std::map<std::string, std::vector<double>> phases;
    hypark::RoadmapStats last_stats;
    std::vector<double> ms, len, cusps, clr, best_len, mean_len, best_cusps, best_cost, cost, hyb_ms;
    int solved = 0;
    for (int s = 1; s <= seeds; ++s) {
      hypark::HybridConfig cfg = base;
      cfg.cprm.seed = static_cast<std::uint64_t>(s);
      const double cpu0 = processCpuMs();
      const hypark::PlanResult r = hypark::planManeuver(problem, cfg);
      cpu_ms.push_back(processCpuMs() - cpu0);
      ms.push_back(r.plan_ms);
      for (const auto& t : r.timings) phases[t.phase].push_back(t.ms);
      last_stats = r.roadmap;
      if (!r.solved()) {
        std::fprintf(stderr, "%s seed %d: %s: %s\n", problem.name.c_str(), s, hypark::toString(r.status).c_str(),
                     r.reason.c_str());
        continue;
      }
      ++solved;
      len.push_back(r.metrics.length_m);
      cusps.push_back(r.metrics.cusps);
      clr.push_back(r.metrics.min_clearance_m);
      cost.push_back(r.cost);
      if (!r.input_costs.empty()) {
        const auto best = static_cast<std::size_t>(std::min_element(r.input_costs.begin(), r.input_costs.end()) -
                                                   r.input_costs.begin());
        best_len.push_back(r.input_metrics[best].length_m);
        best_cusps.push_back(r.input_metrics[best].cusps);
        best_cost.push_back(r.input_costs[best]);
        double sum = 0;
        for (const auto& m : r.input_metrics) sum += m.length_m;
        mean_len.push_back(sum / static_cast<double>(r.input_metrics.size()));
        hyb_ms.push_back(timing(r, "hybrid_graph") + timing(r, "hybrid_search") + timing(r, "hybrid_checks"));
      }
    }
    if (base.k == 1)
      std::printf("| %s | %d/%d | %.1f | %.1f | %.1f | %.1f | %.2f | %.1f | %.3f |\n", problem.name.c_str(), solved,
                  seeds, median(ms), hypark::sampleQuantile(ms, 0.95), median(cpu_ms),
                  hypark::sampleQuantile(cpu_ms, 0.95), median(len), median(cusps), median(clr));
    else
      std::printf(
          "| %s | %d/%d | %.2f | %.2f | %.2f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n",
          problem.name.c_str(), solved, seeds, median(best_len), median(mean_len), median(len), median(best_cusps),
          median(cusps), median(best_cost), median(cost), median(hyb_ms), median(ms), hypark::sampleQuantile(ms, 0.95),
          median(cpu_ms), hypark::sampleQuantile(cpu_ms, 0.95));
    if (phase_timings) {
      std::printf("|   %s phases:", problem.name.c_str());
      for (const auto& [phase, v] : phases) std::printf(" %s %.1f", phase.c_str(), median(v));
      std::printf("; run 0: %d states, %d edges, %d lazy iterations, %d edges checked", last_stats.nodes,
                  last_stats.edges, last_stats.lazy_iterations, last_stats.edges_checked);
      std::printf(" |\n");
    }
    std::fflush(stdout);
  }
  return 0;
}
