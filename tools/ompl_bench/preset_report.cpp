#include "ompl_bench/preset_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

#include "core/sample_quantile.h"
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
         << tableNumber(median(problem, id, [](const RunRow& r) { return r.reverse_length_m; }), 2) << " / " << tableNumber(d, 1)
         << " |";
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
        first_miss = "seed " + std::to_string(seed) + ": " + tableNumber(d->length_m, 1) + " m/" + std::to_string(d->cusps) +
                     " c/" + tableNumber(d->reverse_length_m, 1) + " m rev vs " + tableNumber(sh.length_m, 1) + "/" +
                     std::to_string(sh.cusps) + "/" + tableNumber(sh.reverse_length_m, 1);
      }
    }
    pairs_met += met, pairs += n;
    md << ' ' << met << '/' << n << (first_miss.empty() ? "" : " (" + first_miss + ")") << " |";
    const double def_d = median(problem, presets.default_preset, [](const RunRow& r) { return r.duration_s; });
    if (std::isfinite(def_d) && std::isfinite(lowest_duration)) {
      const bool yes = def_d <= 1.1 * lowest_duration + 1e-9;
      ++duration_n, duration_met += yes;
      md << ' ' << tableNumber(def_d, 1) << " / " << tableNumber(lowest_duration, 1) << (yes ? " yes" : " **no**") << " |";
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
      md << ' ' << tableNumber(sh_len, 2) << " / " << tableNumber(best_other, 2) << (yes ? " yes" : " **no**") << " |\n";
    } else {
      md << " n/a |\n";
    }
  }
  md << "\n- default vs shortest, seed by seed: " << pairs_met << " of " << pairs << " seeds meet all three bounds\n"
     << "- default median duration within 10 % of the lowest preset median: " << duration_met << " of " << duration_n
     << " problems\n"
     << "- shortest median length ≤ the best any other planner found (OMPL's, the reference): " << length_met
     << " of " << length_n << " problems\n";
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
  const double x0 = std::floor(min_len * 0.9), x1 = std::ceil(max_len * 1.05 + 0.5);
  const double y0 = std::floor(min_dur * 0.9), y1 = std::ceil(max_dur * 1.05 + 0.5);
  const double left = 60, top = 40, w = 460, h = 300, legend = 270;
  auto px = [&](double v) { return left + w * (v - x0) / (x1 - x0); };
  auto py = [&](double v) { return top + h * (1 - (v - y0) / (y1 - y0)); };
  std::ostringstream o;
  o.imbue(std::locale::classic());
  o << std::fixed << std::setprecision(2);
  const double width = left + w + 30 + legend, height = top + h + 50;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height << "' viewBox='0 0 "
    << width << ' ' << height << "' font-family='sans-serif' font-size='11'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n"
    << "<text x='" << left + w / 2 << "' y='22' text-anchor='middle' font-size='14' font-weight='bold'>"
    << svg::escape(problem) << ": length, duration and cusps of every preset's runs</text>\n"
    << "<rect x='" << left << "' y='" << top << "' width='" << w << "' height='" << h
    << "' fill='none' stroke='#999'/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double xv = x0 + (x1 - x0) * k / 4, yv = y0 + (y1 - y0) * k / 4;
    o << "<text x='" << px(xv) << "' y='" << top + h + 14 << "' text-anchor='middle'>" << tableNumber(xv, 1) << "</text>"
      << "<text x='" << left - 6 << "' y='" << py(yv) + 4 << "' text-anchor='end'>" << tableNumber(yv, 1) << "</text>\n";
  }
  o << "<text x='" << left + w / 2 << "' y='" << top + h + 32 << "' text-anchor='middle'>path length m</text>\n"
    << "<text x='16' y='" << top + h / 2 << "' transform='rotate(-90 16 " << top + h / 2
    << ")' text-anchor='middle'>duration s (default speed model)</text>\n";
  for (const RunRow* r : runs) {
    const auto j = static_cast<std::size_t>(
        std::find(presets.all.begin(), presets.all.end(), r->planner) - presets.all.begin());
    o << "<circle class='run' data-planner='" << r->planner << "' data-seed='" << r->seed << "' data-cusps='"
      << r->cusps << "' cx='" << px(r->length_m) << "' cy='" << py(r->duration_s) << "' r='" << 3.0 + 1.5 * r->cusps
      << "' fill='" << svg::kInputColours[j % svg::kInputColours.size()] << "' fill-opacity='0.35' stroke='"
      << svg::kInputColours[j % svg::kInputColours.size()] << "'/>\n";
  }
  const double lx = left + w + 30;
  for (std::size_t j = 0; j < presets.all.size(); ++j)
    o << "<circle cx='" << lx << "' cy='" << top + 8 + 16 * j << "' r='4' fill='"
      << svg::kInputColours[j % svg::kInputColours.size()] << "'/><text x='" << lx + 10 << "' y='"
      << top + 12 + 16 * j << "'>" << svg::escape(labelOf(planners, presets.all[j])) << "</text>\n";
  o << "<text x='" << lx << "' y='" << top + 20 + 16 * presets.all.size() << "'>dot size: 3 px + 1.5 px per cusp</text>\n"
    << "</svg>\n";
  return o.str();
}

}  // namespace hypark::bench
