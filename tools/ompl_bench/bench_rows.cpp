#include "ompl_bench/bench_rows.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/sample_quantile.h"

namespace hypark::bench {

std::vector<PlannerSummary> summarize(const std::vector<RunRow>& rows) {
  std::vector<PlannerSummary> out;
  std::map<std::pair<std::string, std::string>, std::vector<const RunRow*>> groups;
  for (const RunRow& r : rows) {
    auto& g = groups[{r.problem, r.planner}];
    if (g.empty()) {
      PlannerSummary s;
      s.problem = r.problem, s.family = r.family, s.planner = r.planner, s.rs_bound_m = r.rs_bound_m;
      out.push_back(s);
    }
    g.push_back(&r);
  }
  for (PlannerSummary& s : out) {
    std::vector<double> ms, len, cusps, rev, clr, ratio, dur;
    for (const RunRow* r : groups[{s.problem, s.planner}]) {
      ++s.runs;
      s.solved += r->solved;
      s.checker_failures += r->solved && !r->checker_ok;
      if (!r->success()) continue;
      ++s.successes;
      ms.push_back(r->wall_ms), len.push_back(r->length_m), cusps.push_back(r->cusps);
      rev.push_back(r->reverse_length_m), clr.push_back(r->min_clearance_m), dur.push_back(r->duration_s);
      ratio.push_back(r->rs_bound_m > 0 ? r->length_m / r->rs_bound_m : std::nan(""));
    }
    s.median_ms = sampleQuantile(ms, 0.5), s.p95_ms = sampleQuantile(ms, 0.95);
    s.median_length_m = sampleQuantile(len, 0.5), s.median_cusps = sampleQuantile(cusps, 0.5);
    s.median_reverse_m = sampleQuantile(rev, 0.5), s.median_clearance_m = sampleQuantile(clr, 0.5);
    s.median_length_ratio = sampleQuantile(ratio, 0.5);
    s.median_duration_s = sampleQuantile(dur, 0.5);
    s.best_length_m = len.empty() ? std::nan("") : *std::min_element(len.begin(), len.end());
  }
  return out;
}

std::string csvHeader() {
  return "problem,family,planner,seed,budget_ms,solved,checker_ok,wall_ms,length_m,cusps,reverse_length_m,"
         "min_clearance_m,rs_bound_m,length_over_rs,duration_s,min_stroke_m,checker_failure,note";
}

namespace {
std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

std::string csvLine(const RunRow& r) {
  std::ostringstream o;
  o.imbue(std::locale::classic());
  o << std::setprecision(10) << quoted(r.problem) << ',' << r.family << ',' << r.planner << ',' << r.seed << ','
    << r.budget_ms << ',' << r.solved << ',' << r.checker_ok << ',' << r.wall_ms << ',';
  if (r.solved)
    o << r.length_m << ',' << r.cusps << ',' << r.reverse_length_m << ',' << r.min_clearance_m << ',';
  else
    o << ",,,,";
  o << r.rs_bound_m << ',';
  if (r.solved && r.rs_bound_m > 0) o << r.length_m / r.rs_bound_m;
  o << ',';
  if (r.solved)
    o << r.duration_s << ',' << r.min_stroke_m;
  else
    o << ',';
  o << ',' << quoted(r.checker_failure) << ',' << quoted(r.note);
  return o.str();
}

namespace {

// Splits one CSV line, undoing csvLine's quoting (no field spans lines).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted_field = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted_field) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        out.back() += '"', ++i;
      else if (c == '"')
        quoted_field = false;
      else
        out.back() += c;
    } else if (c == '"') {
      quoted_field = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

double number(const std::string& s) { return s.empty() ? 0.0 : std::stod(s); }

}  // namespace

std::vector<RunRow> readCsvRows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  if (!std::getline(in, line) || line != csvHeader())
    throw std::runtime_error(path + ":1: not a bench_ompl runs.csv (header differs)");
  std::vector<RunRow> rows;
  for (int n = 2; std::getline(in, line); ++n) {
    const auto f = csvFields(line);
    if (f.size() != 18) throw std::runtime_error(path + ":" + std::to_string(n) + ": expected 18 fields");
    try {
      RunRow r;
      r.problem = f[0], r.family = f[1], r.planner = f[2], r.seed = static_cast<std::uint32_t>(std::stoul(f[3]));
      r.budget_ms = number(f[4]), r.solved = f[5] == "1", r.checker_ok = f[6] == "1", r.wall_ms = number(f[7]);
      r.length_m = number(f[8]), r.cusps = static_cast<int>(number(f[9])), r.reverse_length_m = number(f[10]);
      r.min_clearance_m = number(f[11]), r.rs_bound_m = number(f[12]);
      r.duration_s = number(f[14]), r.min_stroke_m = number(f[15]), r.checker_failure = f[16], r.note = f[17];
      rows.push_back(std::move(r));
    } catch (const std::logic_error&) {
      throw std::runtime_error(path + ":" + std::to_string(n) + ": a number field is not a number");
    }
  }
  return rows;
}

}  // namespace hypark::bench
