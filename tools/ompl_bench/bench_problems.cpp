#include "ompl_bench/bench_problems.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "generate/lot_generator.h"
#include "io/scenario_reader.h"
#include "io/tpcap_reader.h"
#include "sumo/scenario_run.h"

namespace hypark::bench {

namespace fs = std::filesystem;

std::vector<BenchProblem> tpcapProblems(const std::string& dir) {
  std::vector<BenchProblem> out;
  for (const auto& [n, path] : tpcapCaseFiles(dir)) {
    BenchProblem p{"tpcap", readTpcapFile(path)};
    p.problem.name = "Case" + std::to_string(n);
    out.push_back(std::move(p));
  }
  return out;
}

namespace {

// Keeps the first planning query of a run; the rest of the run is not needed.
class FirstPlanQuery : public RunObserver {
 public:
  void onPlan(double, const PlanProblem& problem, const HybridConfig&, const PlanResult&) override {
    if (!problem_) problem_ = problem;
  }
  const std::optional<PlanProblem>& problem() const { return problem_; }

 private:
  std::optional<PlanProblem> problem_;
};

}  // namespace

BenchProblem scenarioSnapshot(const std::string& scenario_path, const std::string& name) {
  const ScenarioSpec spec = readScenarioFile(scenario_path);
  FirstPlanQuery first;
  const RunOutcome outcome = runScenario(spec, RunOutputs{}, first);
  if (!first.problem())
    throw std::runtime_error(scenario_path + ": the run ended without a planning query (" + outcome.reason + ")");
  BenchProblem p{"scenario", *first.problem()};
  p.problem.name = name;
  return p;
}

std::vector<BenchProblem> shippedScenarioSnapshots(const std::string& scenarios_dir) {
  std::vector<fs::path> folders;
  for (const auto& e : fs::directory_iterator(scenarios_dir))
    if (e.is_directory() && fs::exists(e.path() / "scenario.pbtxt")) folders.push_back(e.path());
  std::sort(folders.begin(), folders.end());
  std::vector<BenchProblem> out;
  for (const fs::path& folder : folders) {
    std::vector<fs::path> variants;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".pbtxt") variants.push_back(e.path());
    std::sort(variants.begin(), variants.end());
    for (const fs::path& v : variants) {
      const std::string name =
          folder.filename().string() + (v.filename() == "scenario.pbtxt" ? "" : "/" + v.stem().string());
      BenchProblem p = scenarioSnapshot(v.string(), name);
      p.family = "scenario";
      out.push_back(std::move(p));
    }
  }
  return out;
}

std::vector<BenchProblem> generatedLotSnapshots(const std::string& work_dir) {
  struct Lot {
    const char* name;
    LotFamilyParams params;
  };
  auto lot = [](const char* layout, double occupancy, double aisle_m, double space_w_m, double space_l_m,
                std::uint64_t seed) {
    LotFamilyParams p;
    p.layout = layout;
    p.occupancy = occupancy;
    p.aisle_width_m = aisle_m;
    p.space_width_m = space_w_m;
    p.space_length_m = space_l_m;
    p.seed = seed;
    return p;
  };
  // Rising difficulty: fuller lots, then narrower aisles and spaces.
  const std::vector<Lot> lots{
      {"lot_perp_occ30_aisle7.0", lot("perpendicular", 0.3, 7.0, 2.6, 5.3, 1)},
      {"lot_perp_occ70_aisle6.0", lot("perpendicular", 0.7, 6.0, 2.5, 5.3, 2)},
      {"lot_perp_occ90_aisle5.0", lot("perpendicular", 0.9, 5.0, 2.4, 5.3, 3)},
      {"lot_angled_occ80_aisle4.5", lot("angled", 0.8, 4.5, 2.6, 5.3, 4)},
      {"lot_parallel_occ90_len6.4", lot("parallel", 0.9, 6.5, 6.4, 2.2, 5)},
  };
  std::vector<BenchProblem> out;
  for (const Lot& l : lots) {
    const GeneratedScenario g = generateLotScenario(l.params, (fs::path(work_dir) / l.name).string());
    if (!g.expected_solvable)
      throw std::runtime_error(std::string(l.name) + " is not solvable by construction: " + g.why_unsolvable);
    BenchProblem p = scenarioSnapshot((fs::path(g.dir) / "scenario.pbtxt").string(), l.name);
    p.family = "generated";
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace hypark::bench
