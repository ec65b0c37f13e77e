// Benchmark: plans the public TPCAP cases over several seeds and prints, per
// case, success rate, median and p95 plan time, median length, cusps and
// minimum clearance. Usage: bench_tpcap [--dir DIR] [--seeds N] [--k K] [--objective P]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "io/input_error.h"
#include "app/example_problems.h"
#include "io/tpcap_reader.h"
#include "plan/maneuver_planner.h"

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hypark TPCAP benchmark"};
  std::string dir = std::getenv("HYPARK_TPCAP_DIR") ? std::getenv("HYPARK_TPCAP_DIR") : HYPARK_DEFAULT_TPCAP_DIR;
  int seeds = 10;
  int first = 1, last = 10;
  app.add_option("--dir", dir, "folder of CaseN.csv");
  app.add_option("--seeds", seeds, "seeds per case")->check(CLI::PositiveNumber);
  app.add_option("--first", first, "first case");
  app.add_option("--last", last, "last case");
  hypark::CprmConfig base;
  app.add_option("--density", base.control_nodes_per_100m2, "control nodes per 100 m²");
  app.add_option("--radius", base.connect_radius_m, "control edge radius, m");
  app.add_option("--neighbours", base.max_neighbours, "control neighbours per node");
  app.add_option("--candidates", base.start_goal_candidates, "start/goal connection candidates");
  std::vector<std::string> examples;
  app.add_option("--example", examples, "also plan these built-in examples");
  CLI11_PARSE(app, argc, argv);

  std::printf("# hypark C-PRM on TPCAP cases %d-%d, %d seeds, 1 thread, %u hardware threads\n", first, last, seeds,
              std::thread::hardware_concurrency());
  std::printf("| case | solved | median ms | p95 ms | median length m | median cusps | median min clearance m |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|\n");
  std::vector<hypark::PlanProblem> problems;
  try {
    for (int c = first; c <= last; ++c) problems.push_back(hypark::readTpcapFile(dir + "/Case" + std::to_string(c) + ".csv"));
    for (const std::string& e : examples) problems.push_back(hypark::exampleProblem(e));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_tpcap: %s\n", e.what());
    return 1;
  }
  for (const hypark::PlanProblem& problem : problems) {
    std::vector<double> ms, len, cusps, clr;
    int solved = 0;
    for (int s = 1; s <= seeds; ++s) {
      hypark::HybridConfig cfg;
      cfg.cprm = base;
      cfg.k = 1;
      cfg.cprm.seed = static_cast<std::uint64_t>(s);
      const hypark::PlanResult r = hypark::planManeuver(problem, cfg);
      ms.push_back(r.plan_ms);
      if (!r.solved()) {
        std::fprintf(stderr, "%s seed %d: %s: %s\n", problem.name.c_str(), s, hypark::toString(r.status).c_str(),
                     r.reason.c_str());
        continue;
      }
      ++solved;
      len.push_back(r.metrics.length_m);
      cusps.push_back(r.metrics.cusps);
      clr.push_back(r.metrics.min_clearance_m);
    }
    std::printf("| %s | %d/%d | %.1f | %.1f | %.2f | %.1f | %.3f |\n", problem.name.c_str(), solved, seeds, quantile(ms, 0.5),
                quantile(ms, 0.95), quantile(len, 0.5), quantile(cusps, 0.5), quantile(clr, 0.5));
    std::fflush(stdout);
  }
  return 0;
}
