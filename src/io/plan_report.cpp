#include "io/plan_report.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace hypark {

std::string planJsonLine(const PlanResult& r, const HybridConfig& cfg) {
  nlohmann::json j;
  j["solved"] = r.solved();
  j["status"] = toString(r.status);
  j["reason"] = r.reason;
  j["plan_ms"] = r.plan_ms;
  j["length_m"] = r.metrics.length_m;
  j["cusps"] = r.metrics.cusps;
  j["reverse_length_m"] = r.metrics.reverse_length_m;
  // JSON has no infinity: nothing measured (no path) is reported as null.
  j["min_clearance_m"] =
      std::isfinite(r.metrics.min_clearance_m) ? nlohmann::json(r.metrics.min_clearance_m) : nlohmann::json(nullptr);
  j["max_curvature"] = r.metrics.max_abs_curvature;
  j["smoothness"] = r.metrics.smoothness;
  j["duration_s"] = r.metrics.duration_s;
  j["min_stroke_m"] = r.metrics.min_stroke_m;
  j["live_lane_intrusion_m"] = r.metrics.live_lane_intrusion_m;
  j["cost"] = r.cost;
  j["collision_margin_m"] = r.collision_margin_m;
  j["seed"] = cfg.cprm.seed;
  j["k"] = cfg.k;
  if (!r.input_paths.empty()) {
    nlohmann::json lengths = nlohmann::json::array(), cusps = nlohmann::json::array();
    for (const PathMetrics& m : r.input_metrics) {
      lengths.push_back(m.length_m);
      cusps.push_back(m.cusps);
    }
    j["input_lengths_m"] = lengths;
    j["input_cusps"] = cusps;
    j["best_input_cost"] = *std::min_element(r.input_costs.begin(), r.input_costs.end());
    j["hybrid_cost"] = r.cost;
    j["shortcut"] = {{"cost_before", r.shortcut.cost_before},
                     {"improvements", r.shortcut.improvements},
                     {"candidates", r.shortcut.candidates},
                     {"checks", r.shortcut.checks}};
    j["hybrid"] = {{"states", r.hybrid.states},
                   {"edges", r.hybrid.edges},
                   {"crossovers_checked", r.hybrid.crossovers_checked},
                   {"crossovers_rejected", r.hybrid.crossovers_rejected},
                   {"lazy_iterations", r.hybrid.lazy_iterations}};
  }
  nlohmann::json timings = nlohmann::json::object();
  for (const PhaseTiming& t : r.timings) timings[t.phase] = t.ms;
  j["timings_ms"] = timings;
  j["roadmap"] = {{"control_nodes", r.roadmap.control_nodes},
                  {"control_edges", r.roadmap.control_edges},
                  {"states", r.roadmap.nodes},
                  {"edges", r.roadmap.edges},
                  {"lazy_iterations", r.roadmap.lazy_iterations},
                  {"search_expansions", r.roadmap.search_expansions},
                  {"edges_checked", r.roadmap.edges_checked},
                  {"edges_rejected", r.roadmap.edges_rejected}};
  return j.dump();
}

std::string planSummaryLine(const std::string& problem_name, const PlanResult& r) {
  std::ostringstream o;
  o << problem_name << ": " << toString(r.status);
  if (r.solved())
    o << ", length " << r.metrics.length_m << " m, " << r.metrics.cusps << " cusps, " << r.plan_ms << " ms";
  else
    o << " (" << r.reason << ")";
  return o.str();
}

}  // namespace hypark
