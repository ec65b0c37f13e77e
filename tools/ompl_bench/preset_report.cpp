#include "ompl_bench/preset_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "core/sample_quantile.h"
#include "render/svg_chart.h"
#include "render/svg_draw.h"

namespace hypark::bench {

namespace {

std::string labelOf(const std::vector<PlannerLabel>& planners, const std::string& id) {
  for (const PlannerLabel& p : planners)
    if (p.id == id) return p.label;
  return id;
}

bool isPreset(const PresetPlanners& presets, const std::string& id) {
  return std::find(presets.all.begin(), presets.all.end(), id) != presets.all.end();
}

}  // namespace

std::string presetReport(const std::vector<RunRow>& rows, const std::vector<PlannerLabel>& planners,
                         const PresetPlanners& presets) {
  std::vector<std::string> problems;
  for (const RunRow& r : rows)
    if (std::find(problems.begin(), problems.end(), r.problem) == problems.end()) problems.push_back(r.problem);
  // (problem, planner) -> successful runs by seed
  std::map<std::pair<std::string, std::string>, std::map<std::uint32_t, const RunRow*>> ok;
  for (const RunRow& r : rows)
    if (r.success()) ok[{r.problem, r.planner}][r.seed] = &r;
  auto median = [&](const std::string& problem, const std::string& planner, auto field) {
    std::vector<double> v;
    for (const auto& [seed, r] : ok[{problem, planner}]) v.push_back(field(*r));
    return sampleQuantile(v, 0.5);
  };
  std::ostringstream md;
  md.imbue(std::locale::classic());
  md << "## Cost presets\n\n"
     << "Per problem, each preset's median length m / cusps / reverse m / duration s over its successful seeds; "
        "`duration` is the path driven at hypark's default speed model (2 m/s forward, 1 m/s reverse, 1 m/s², "
        "0.5 s at each cusp).\n\n| problem |";
  for (const std::string& id : presets.all) md << ' ' << labelOf(planners, id) << " |";
  md << " default vs shortest, seed by seed (len ≤ 1.25×, cusps ≤, reverse ≤ max(8, 1.5×)) | default duration ≤ "
        "1.1 × lowest preset median | shortest length ≤ best of the others |\n|---|";
  for (std::size_t i = 0; i < presets.all.size(); ++i) md << "---|";
  md << "---|---|---|\n";
  int pairs_met = 0, pairs = 0, duration_met = 0, duration_n = 0, length_met = 0, length_n = 0;
  for (const std::string& problem : problems) {
    md << "| " << problem << " |";
    double lowest_duration = std::numeric_limits<double>::infinity();
    for (const std::string& id : presets.all) {
      const auto& runs = ok[{problem, id}];
      if (runs.empty()) {
        md << " — |";
        continue;
      }
      const double d = median(problem, id, [](const RunRow& r) { return r.duration_s; });
      lowest_duration = std::min(lowest_duration, d);
      md << ' ' << tableNumber(median(problem, id, [](const RunRow& r) { return r.length_m; }), 2) << " / "
         << tableNumber(median(problem, id, [](const RunRow& r) { return double(r.cusps); }), 1) << " / "
         << tableNumber(median(problem, id, [](const RunRow& r) { return r.reverse_length_m; }), 2) << " / "
         << tableNumber(d, 1) << " |";
    }
    // Seed by seed.
    int met = 0, n = 0;
    std::string first_miss;
    for (const auto& [seed, d] : ok[{problem, presets.default_preset}]) {
      const auto s = ok[{problem, presets.shortest}].find(seed);
      if (s == ok[{problem, presets.shortest}].end()) continue;
      ++n;
      const RunRow& sh = *s->second;
      const bool len_ok = d->length_m <= 1.25 * sh.length_m + 1e-9;
      const bool cusp_ok = d->cusps <= sh.cusps;
      const bool rev_ok = d->reverse_length_m <= std::max(8.0, 1.5 * sh.reverse_length_m) + 1e-9;
      if (len_ok && cusp_ok && rev_ok) {
        ++met;
      } else if (first_miss.empty()) {
        first_miss = "seed " + std::to_string(seed) + ": " + tableNumber(d->length_m, 1) + " m/" +
                     std::to_string(d->cusps) + " c/" + tableNumber(d->reverse_length_m, 1) + " m rev vs " +
                     tableNumber(sh.length_m, 1) + "/" + std::to_string(sh.cusps) + "/" +
                     tableNumber(sh.reverse_length_m, 1);
      }
    }
    pairs_met += met, pairs += n;
    md << ' ' << met << '/' << n << (first_miss.empty() ? "" : " (" + first_miss + ")") << " |";
    const double def_d = median(problem, presets.default_preset, [](const RunRow& r) { return r.duration_s; });
    if (std::isfinite(def_d) && std::isfinite(lowest_duration)) {
      const bool yes = def_d <= 1.1 * lowest_duration + 1e-9;
      ++duration_n, duration_met += yes;
      md << ' ' << tableNumber(def_d, 1) << " / " << tableNumber(lowest_duration, 1) << (yes ? " yes" : " **no**")
         << " |";
    } else {
      md << " n/a |";
    }
    // The best length any other planner found (OMPL's and the reference included).
    double best_other = std::numeric_limits<double>::infinity();
    for (const RunRow& r : rows)
      if (r.problem == problem && r.success() && r.planner != presets.shortest && !isPreset(presets, r.planner) &&
          r.planner != "hypark_cprm")
        best_other = std::min(best_other, r.length_m);
    const double sh_len = median(problem, presets.shortest, [](const RunRow& r) { return r.length_m; });
    if (std::isfinite(sh_len) && std::isfinite(best_other)) {
      const bool yes = sh_len <= best_other + 1e-9;
      ++length_n, length_met += yes;
      md << ' ' << tableNumber(sh_len, 2) << " / " << tableNumber(best_other, 2) << (yes ? " yes" : " **no**")
         << " |\n";
    } else {
      md << " n/a |\n";
    }
  }
  md << "\n- default vs shortest, seed by seed: " << pairs_met << " of " << pairs << " seeds meet all three bounds\n"
     << "- default median duration within 10 % of the lowest preset median: " << duration_met << " of " << duration_n
     << " problems\n"
     << "- shortest median length ≤ the best any other planner found (OMPL's, the reference): " << length_met << " of "
     << length_n << " problems\n";
  return md.str();
}

std::string tradeoffSvg(const std::vector<RunRow>& rows, const std::string& problem,
                        const std::vector<PlannerLabel>& planners, const PresetPlanners& presets) {
  std::vector<const RunRow*> runs;
  double max_len = 1.0, max_dur = 1.0, min_len = 1e300, min_dur = 1e300;
  for (const RunRow& r : rows)
    if (r.problem == problem && r.success() && isPreset(presets, r.planner)) {
      runs.push_back(&r);
      max_len = std::max(max_len, r.length_m), min_len = std::min(min_len, r.length_m);
      max_dur = std::max(max_dur, r.duration_s), min_dur = std::min(min_dur, r.duration_s);
    }
  if (runs.empty()) min_len = 0, min_dur = 0;
  const double left = 60, top = 56, w = 460, h = 300;
  svg::ValueAxis x = svg::linearAxis(std::floor(min_len * 0.9), max_len * 1.05);
  svg::ValueAxis y = svg::linearAxis(std::floor(min_dur * 0.9), max_dur * 1.05);
  x.p0 = left, x.p1 = left + w;
  y.p0 = top + h, y.p1 = top;
  std::vector<svg::LegendEntry> legend;
  for (std::size_t j = 0; j < presets.all.size(); ++j)
    legend.push_back({labelOf(planners, presets.all[j]), svg::seriesColour(j)});
  const std::string note = "dot size: 3 px + 1.5 px per cusp";
  const double legend_x = left + w + 30;
  std::ostringstream o = svg::openChart(legend_x + svg::legendWidth(legend, note), top + h + 70,
                                        problem + ": length, duration and cusps of every preset's runs");
  svg::drawYAxis(o, y, left, left + w, "duration s (default speed model)", 16);
  svg::drawXTicks(o, x, y.p0);
  svg::drawXAxisLine(o, left, left + w, y.p0, "path length m", 40);
  for (const RunRow* r : runs) {
    const auto j =
        static_cast<std::size_t>(std::find(presets.all.begin(), presets.all.end(), r->planner) - presets.all.begin());
    o << "<circle class='run' data-planner='" << r->planner << "' data-seed='" << r->seed << "' data-cusps='"
      << r->cusps << "' cx='" << x.map(r->length_m) << "' cy='" << y.map(r->duration_s) << "' r='"
      << 3.0 + 1.5 * r->cusps << "' fill='" << svg::seriesColour(j) << "' fill-opacity='0.35' stroke='"
      << svg::seriesColour(j) << "'/>\n";
  }
  svg::drawLegend(o, legend_x, top, legend, note);
  o << "</svg>\n";
  return o.str();
}

}  // namespace hypark::bench
