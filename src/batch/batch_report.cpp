#include "batch/batch_report.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <locale>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "core/number_format.h"
#include "core/sample_quantile.h"
#include "io/output_file.h"
#include "render/svg_chart.h"
#include "render/svg_draw.h"

namespace hypark {
namespace {

// ---- statistics ------------------------------------------------------------------

bool hasOutcome(const BatchRow& r) { return r.abort == RunAbort::None; }
bool isSuccess(const BatchRow& r) { return hasOutcome(r) && succeeded(r.outcome.status); }
std::string familyOf(const BatchRow& r) { return r.family.empty() ? "scenarios" : r.family; }

std::optional<double> median(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

/// Nearest rank: the ceil(0.95 n)-th smallest value.
std::optional<double> p95(std::vector<double> v) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  // 95 n / 100 in integers, so that n = 20 gives rank 19 exactly.
  const std::size_t rank = (95 * v.size() + 99) / 100;
  return v[std::max<std::size_t>(rank, 1) - 1];
}

/// What one table line aggregates.
struct Stats {
  int runs{0}, successes{0}, solvable{0}, solvable_successes{0}, crashed{0}, timeout{0};
  long collisions_hypark{0}, collisions_sumo{0};
  std::vector<double> plan_ms, length_m, cusps, maneuver_s, yield_s;
  // What the maneuvers cost the traffic: over every run that drove, parked or not.
  std::vector<double> delay_s, vehicles_delayed, max_queue, intrusion_m, longest_live_lane_s;

  void add(const BatchRow& r) {
    const bool ok = isSuccess(r);
    ++runs;
    successes += ok;
    solvable += r.expected_solvable;
    solvable_successes += r.expected_solvable && ok;
    crashed += r.abort == RunAbort::Crashed;
    timeout += r.abort == RunAbort::Timeout;
    collisions_hypark += r.outcome.collisions_hypark;
    collisions_sumo += r.outcome.collisions_sumo;
    auto put = [](std::vector<double>& v, double x) {
      if (std::isfinite(x)) v.push_back(x);
    };
    if (hasOutcome(r)) put(plan_ms, r.outcome.plan_ms);
    if (hasOutcome(r) && r.outcome.steps > 0) {
      put(delay_s, r.outcome.traffic_delay_s);
      put(vehicles_delayed, r.outcome.vehicles_delayed);
      put(max_queue, r.outcome.max_queue);
      put(intrusion_m, r.outcome.live_lane_intrusion_m);
      put(longest_live_lane_s, r.outcome.longest_live_lane_s);
    }
    if (!ok || r.lot) return;  // a whole lot's run has its own table, not one maneuver's length and cusps
    put(length_m, r.outcome.length_m);
    put(cusps, r.outcome.cusps);
    put(maneuver_s, r.outcome.maneuver_s);
    put(yield_s, r.outcome.yield_s);
  }
};

std::string fixedOrDash(const std::optional<double>& v, int decimals) { return v ? fixedNumber(*v, decimals) : "-"; }

std::string rate(int num, int den) {
  if (den == 0) return "-";
  return std::to_string(num) + "/" + std::to_string(den) + " (" + fixedNumber(100.0 * num / den, 1) + "%)";
}

// ---- markdown ------------------------------------------------------------------------

/// A name in markdown: pipes and '<' escaped, line breaks flattened.
std::string cell(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|' || c == '<')
      out += '\\', out += c;  // CommonMark escapes: no cell break, no HTML tag
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out.empty() ? "(none)" : out;
}

void configTable(std::ostringstream& md, const std::map<std::string, Stats>& by_config) {
  md << "| config | runs | success | success (solvable) | plan ms p50 | plan ms p95 | length m p50 | cusps p50 "
        "| maneuver s p50 | yield s p50 | collisions hypark | collisions SUMO | crashed | timeout |\n"
        "|:--|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const auto& [config, s] : by_config)
    md << "| " << cell(config) << " | " << s.runs << " | " << rate(s.successes, s.runs) << " | "
       << rate(s.solvable_successes, s.solvable) << " | " << fixedOrDash(median(s.plan_ms), 2) << " | "
       << fixedOrDash(p95(s.plan_ms), 2) << " | " << fixedOrDash(median(s.length_m), 2) << " | "
       << fixedOrDash(median(s.cusps), 1) << " | " << fixedOrDash(median(s.maneuver_s), 2) << " | "
       << fixedOrDash(median(s.yield_s), 2) << " | " << s.collisions_hypark << " | " << s.collisions_sumo << " | "
       << s.crashed << " | " << s.timeout << " |\n";
}

std::optional<double> largest(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  return *std::max_element(v.begin(), v.end());
}

void trafficTable(std::ostringstream& md, const std::map<std::string, Stats>& by_config) {
  // Only runs that drove have these figures; a batch of none has no such table.
  if (std::none_of(by_config.begin(), by_config.end(), [](const auto& c) { return !c.second.delay_s.empty(); })) return;
  md << "\nWhat the maneuvers cost the traffic (every run that drove):\n\n"
        "| config | delay caused s p50 | delay caused s max | vehicles delayed p50 | longest queue max "
        "| live-lane intrusion m max | longest in a live lane s max |\n"
        "|:--|--:|--:|--:|--:|--:|--:|\n";
  for (const auto& [config, s] : by_config)
    md << "| " << cell(config) << " | " << fixedOrDash(median(s.delay_s), 2) << " | "
       << fixedOrDash(largest(s.delay_s), 2) << " | " << fixedOrDash(median(s.vehicles_delayed), 1) << " | "
       << fixedOrDash(largest(s.max_queue), 0) << " | " << fixedOrDash(largest(s.intrusion_m), 2) << " | "
       << fixedOrDash(largest(s.longest_live_lane_s), 1) << " |\n";
}

/// Sorted distinct values: numbers by value, text by text (sort key, label).
using ValueSet = std::set<std::pair<double, std::string>>;

struct ParamField {
  const char* name;
  std::function<std::pair<double, std::string>(const LotFamilyParams&)> value;
  bool whole_lot_only{false};  ///< the other maneuvers have only its default: not listed for them
};

const std::vector<ParamField>& paramFields() {
  auto num = [](auto field) {
    return [field](const LotFamilyParams& p) {
      return std::pair<double, std::string>{static_cast<double>(p.*field),
                                            shortestNumber(static_cast<double>(p.*field))};
    };
  };
  auto text = [](std::string LotFamilyParams::*field) {
    return [field](const LotFamilyParams& p) { return std::pair<double, std::string>{0.0, p.*field}; };
  };
  static const std::vector<ParamField> fields{
      {"layout", text(&LotFamilyParams::layout)},
      {"rows", num(&LotFamilyParams::rows)},
      {"spaces_per_row", num(&LotFamilyParams::spaces_per_row)},
      {"space_width_m", num(&LotFamilyParams::space_width_m)},
      {"space_length_m", num(&LotFamilyParams::space_length_m)},
      {"aisle_width_m", num(&LotFamilyParams::aisle_width_m)},
      {"occupancy", num(&LotFamilyParams::occupancy)},
      {"goal_space", num(&LotFamilyParams::goal_space)},
      {"maneuver", text(&LotFamilyParams::maneuver)},
      {"traffic_per_hour", num(&LotFamilyParams::traffic_per_hour)},
      {"traffic_direction", text(&LotFamilyParams::traffic_direction)},
      {"arrivals_per_hour", num(&LotFamilyParams::arrivals_per_hour), true},
      {"simulated_s", num(&LotFamilyParams::simulated_s), true},
      {"mean_stay_s", num(&LotFamilyParams::mean_stay_s), true},
      // A seed beyond 2^53 sorts approximately; its label stays exact.
      {"family_seed",
       [](const LotFamilyParams& p) {
         return std::pair<double, std::string>{static_cast<double>(p.seed), std::to_string(p.seed)};
       }},
  };
  return fields;
}

/// "a, b, c", or "N values from a to z" past ten values.
std::string listValues(const ValueSet& values) {
  if (values.size() > 10)
    return std::to_string(values.size()) + " values from " + values.begin()->second + " to " + values.rbegin()->second;
  std::string out;
  for (const auto& v : values) out += (out.empty() ? "" : ", ") + (v.second.empty() ? "(empty)" : v.second);
  return out;
}

/// A whole-lot run: its row has lot figures, or its family's maneuver is
/// whole_lot (a run of it that crashed or timed out has none).
bool isLotRun(const BatchRow& r) { return r.lot || (r.params && r.params->maneuver == "whole_lot"); }

/// Where a whole-lot run stands in its family: configuration, layout and
/// arrival rate (a listed scenario: its name for the layout, no rate).
struct LotCombination {
  std::string config, layout;
  double arrivals_per_hour{NAN};

  static LotCombination of(const BatchRow& r) {
    if (!r.params) return {r.config, r.scenario, NAN};
    return {r.config, r.params->layout, r.params->arrivals_per_hour};
  }
  bool operator<(const LotCombination& o) const {
    // NaN (no rate) sorts first, without breaking the strict weak order.
    const auto rank = [](double v) { return std::isnan(v) ? std::pair{0, 0.0} : std::pair{1, v}; };
    return std::tie(config, layout) < std::tie(o.config, o.layout) ||
           (std::tie(config, layout) == std::tie(o.config, o.layout) &&
            rank(arrivals_per_hour) < rank(o.arrivals_per_hour));
  }
};

/// What the whole-lot table takes the medians of, over one LotCombination's runs.
struct LotStats {
  int runs{0}, without_figures{0};
  long collisions_hypark{0}, collisions_sumo{0};
  std::vector<double> done, failed, completion_pct, aisle_blocked_s, max_queue, through_delay_s, longest_hold_s,
      real_time_factor;

  void add(const BatchRow& r) {
    ++runs;
    collisions_hypark += r.outcome.collisions_hypark;
    collisions_sumo += r.outcome.collisions_sumo;
    if (!r.lot || !hasOutcome(r)) {
      ++without_figures;
      return;
    }
    const LotOutcome& lot = *r.lot;
    auto put = [](std::vector<double>& v, double x) {
      if (std::isfinite(x)) v.push_back(x);
    };
    put(done, lot.maneuvers_done);
    put(failed, lot.maneuvers_failed);
    if (const int n = lot.maneuvers_done + lot.maneuvers_failed; n > 0)
      put(completion_pct, 100.0 * lot.maneuvers_done / n);
    put(aisle_blocked_s, lot.aisle_blocked_s);
    put(max_queue, lot.max_queue);
    put(through_delay_s, lot.through_delay_s);
    put(longest_hold_s, lot.longest_hold_s);
    if (r.wall_s > 0) put(real_time_factor, lot.simulated_s / r.wall_s);
  }
};

/// The whole-lot runs (generated or listed), by configuration, layout and
/// arrival rate.
std::map<LotCombination, LotStats> lotStats(const std::vector<const BatchRow*>& rows) {
  std::map<LotCombination, LotStats> out;
  for (const BatchRow* r : rows)
    if (isLotRun(*r)) out[LotCombination::of(*r)].add(*r);
  return out;
}

void lotTable(std::ostringstream& md, const std::vector<const BatchRow*>& rows) {
  const std::map<LotCombination, LotStats> stats = lotStats(rows);
  if (stats.empty()) return;
  md << "\nWhole lot (medians over the seeds):\n\n"
        "| config | layout | arrivals/h | runs | no figures | maneuvers done | maneuvers failed | completed % "
        "| aisle blocked s | longest queue | through delay s | longest hold s | collisions hypark | collisions SUMO "
        "| sim s / wall s |\n"
        "|:--|:--|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const auto& [k, s] : stats)
    md << "| " << cell(k.config) << " | " << cell(k.layout) << " | "
       << (std::isnan(k.arrivals_per_hour) ? "-" : shortestNumber(k.arrivals_per_hour)) << " | " << s.runs << " | "
       << s.without_figures << " | " << fixedOrDash(median(s.done), 1) << " | " << fixedOrDash(median(s.failed), 1)
       << " | " << fixedOrDash(median(s.completion_pct), 1) << " | " << fixedOrDash(median(s.aisle_blocked_s), 1)
       << " | " << fixedOrDash(median(s.max_queue), 1) << " | " << fixedOrDash(median(s.through_delay_s), 1) << " | "
       << fixedOrDash(median(s.longest_hold_s), 1) << " | " << s.collisions_hypark << " | " << s.collisions_sumo
       << " | " << fixedOrDash(median(s.real_time_factor), 1) << " |\n";
}

bool anyLotRun(const std::vector<BatchRow>& rows) { return std::any_of(rows.begin(), rows.end(), isLotRun); }

void familySection(std::ostringstream& md, const std::string& family, const std::vector<const BatchRow*>& rows) {
  md << "## Family " << cell(family) << "\n\n";
  ValueSet scenarios, seeds;
  std::map<std::string, Stats> by_config;
  std::vector<ValueSet> params(paramFields().size());
  bool any_params = false;
  for (const BatchRow* r : rows) {
    scenarios.insert({0.0, r->scenario});
    seeds.insert({static_cast<double>(r->seed), std::to_string(r->seed)});
    by_config[r->config].add(*r);
    if (!r->params) continue;
    any_params = true;
    for (std::size_t i = 0; i < params.size(); ++i)
      if (!paramFields()[i].whole_lot_only || r->params->maneuver == "whole_lot")
        params[i].insert(paramFields()[i].value(*r->params));
  }
  md << "- runs: " << rows.size() << " over " << scenarios.size() << " scenario" << (scenarios.size() == 1 ? "" : "s")
     << " and " << seeds.size() << " seed" << (seeds.size() == 1 ? "" : "s") << "\n";
  if (any_params) {
    std::string varying, fixed_values;
    for (std::size_t i = 0; i < params.size(); ++i) {
      if (params[i].empty()) continue;  // a whole-lot parameter in a family of other maneuvers
      const std::string item = std::string(paramFields()[i].name) + " " + listValues(params[i]);
      std::string& into = params[i].size() > 1 ? varying : fixed_values;
      into += (into.empty() ? "" : "; ") + item;
    }
    md << "- varying: " << (varying.empty() ? "none" : varying) << "\n";
    md << "- fixed: " << (fixed_values.empty() ? "none" : fixed_values) << "\n";
  } else {
    md << "- scenarios: " << listValues(scenarios) << "\n";
  }
  md << "\n";
  configTable(md, by_config);
  trafficTable(md, by_config);
  lotTable(md, rows);
  md << "\n";
}

// ---- SVG charts ------------------------------------------------------------------------

constexpr double kLeft = 80, kTop = 56, kPlotH = 300;
const std::array<const char*, 4> kDashes{"", "8,4", "2,3", "10,3,2,3"};

using svg::LegendEntry;
using svg::seriesColour;
using svg::ValueAxis;

/// Values by configuration, configurations sorted.
std::map<std::string, std::vector<double>> byConfig(const std::vector<BatchRow>& rows,
                                                    const std::function<bool(const BatchRow&)>& keep,
                                                    const std::function<double(const BatchRow&)>& value) {
  std::map<std::string, std::vector<double>> out;
  for (const BatchRow& r : rows) {
    std::vector<double>& v = out[r.config];  // every configuration gets a series, even an empty one
    if (keep(r) && std::isfinite(value(r))) v.push_back(value(r));
  }
  for (auto& [c, v] : out) std::sort(v.begin(), v.end());
  return out;
}

std::vector<std::string> keys(const std::map<std::string, std::vector<double>>& m) {
  std::vector<std::string> k;
  for (const auto& [name, v] : m) k.push_back(name);
  return k;
}

}  // namespace

std::string summaryMarkdown(const std::vector<BatchRow>& rows, const std::string& title, int runs_planned) {
  std::ostringstream md;
  md.imbue(std::locale::classic());
  md << "# " << title << "\n\n## Totals\n\n";
  std::map<std::string, int> by_status;
  std::map<std::string, Stats> by_config;
  std::map<std::string, std::vector<const BatchRow*>> by_family;
  Stats all;
  for (const BatchRow& r : rows) {
    ++by_status[r.status()];
    by_config[r.config].add(r);
    by_family[familyOf(r)].push_back(&r);
    all.add(r);
  }
  auto names = [](const auto& m) {
    std::string s;
    for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + cell(k);
    return s;
  };
  if (runs_planned > static_cast<int>(rows.size()))
    md << "- partial: " << rows.size() << " of " << runs_planned << " runs (the others are in no table)\n";
  md << "- runs: " << all.runs << "\n";
  md << "- succeeded (parked or exited): " << rate(all.successes, all.runs) << "\n";
  md << "- succeeded among expected-solvable runs: " << rate(all.solvable_successes, all.solvable) << "\n";
  md << "- crashed: " << all.crashed << "\n";
  md << "- timeout: " << all.timeout << "\n";
  md << "- configurations: " << by_config.size() << (by_config.empty() ? "" : " (" + names(by_config) + ")") << "\n";
  md << "- families: " << by_family.size() << (by_family.empty() ? "" : " (" + names(by_family) + ")") << "\n\n";
  md << "| status | runs |\n|:--|--:|\n";
  for (const auto& [status, n] : by_status) md << "| " << cell(status) << " | " << n << " |\n";
  md << "\n## All families\n\n";
  configTable(md, by_config);
  trafficTable(md, by_config);
  md << "\n";
  for (const auto& [family, family_rows] : by_family) familySection(md, family, family_rows);
  md << "## Plots\n\n"
        "![Plan time per configuration](plot_plan_time.svg)\n\n"
        "![Cusps per configuration](plot_cusps.svg)\n\n"
        "![Success rate against occupancy](plot_success_vs_occupancy.svg)\n\n";
  const bool lots = anyLotRun(rows);
  if (lots) md << "![Aisle blocked time against arrival rate](plot_aisle_blocked_vs_arrivals.svg)\n\n";
  md << "## Definitions\n\n"
        "- success: status parked or exited; \"success (solvable)\" counts only runs whose scenario is expected "
        "to be solvable.\n"
        "- plan ms: over runs with an outcome (not crashed, not timeout); length, cusps, maneuver and yield: over "
        "successful runs.\n"
        "- p50: the median, the mean of the two middle values for an even count; p95: nearest rank, the "
        "ceil(0.95 n)-th smallest of n values.\n"
        "- collisions: summed over the runs, hypark's checker and SUMO's reports separately.\n"
        "- listed scenarios form the family \"scenarios\"; \"-\": no run to take the value over.\n";
  if (lots)
    md << "- whole lot: a run is parked when it reached its end and every maneuver succeeded with no collision; "
          "else collision, or the status of the first maneuver that failed; cars refused for want of a free space "
          "are no failure. Its plan ms and collisions are the whole lot's; it has no length, cusps or maneuver "
          "time of its own.\n"
          "- whole-lot table: per configuration, layout and arrival rate, the median over the runs with lot figures "
          "(\"no figures\": crashed, timed out or unreadable) of maneuvers done and failed, completed % (done over "
          "done + failed), aisle blocked time (at least one maneuvering car on a lane of the lot), the longest "
          "queue, the time through traffic lost, the longest hold of a car and simulated seconds per wall second "
          "(the run's process, start-up included); collisions summed.\n";
  return md.str();
}

namespace {

/// The frame of a plot with one column per configuration: axes, column
/// labels and the legend, shared by the plan-time and the cusps plot.
struct CategoryPlot {
  double column_w, plot_w, legend_x;
  std::vector<LegendEntry> legend;
  std::string note;
  std::ostringstream svg;

  CategoryPlot(const std::vector<std::string>& configs, const ValueAxis& y, const std::string& title,
               const std::string& y_label, const std::string& x_label, std::string legend_note)
      : column_w(std::max(90.0, 420.0 / std::max<double>(1, configs.size()))),
        plot_w(column_w * std::max<double>(1, configs.size())),
        legend_x(kLeft + plot_w + 30),
        note(std::move(legend_note)) {
    for (std::size_t i = 0; i < configs.size(); ++i) legend.push_back({configs[i], seriesColour(i), ""});
    svg = svg::openChart(legend_x + svg::legendWidth(legend, note), kTop + kPlotH + 80, title);
    svg::drawYAxis(svg, y, kLeft, kLeft + plot_w, y_label);
    svg::drawXAxisLine(svg, kLeft, kLeft + plot_w, y.p0, x_label);
    svg::drawCategoryLabels(svg, configs, kLeft, column_w, y.p0);
  }
  std::string finish() {
    svg::drawLegend(svg, legend_x, kTop, legend, note);
    svg << "</svg>\n";
    return svg.str();
  }
};

}  // namespace

std::string planTimePlotSvg(const std::vector<BatchRow>& rows) {
  const auto data = byConfig(rows, hasOutcome, [](const BatchRow& r) { return r.outcome.plan_ms; });
  const std::vector<std::string> configs = keys(data);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& [c, v] : data)
    if (!v.empty()) lo = std::min(lo, v.front()), hi = std::max(hi, v.back());
  const bool any = lo <= hi;
  ValueAxis y;
  if (any && lo > 0 && hi / lo >= 10) {
    y = svg::logAxis(lo, hi);
  } else {
    y = svg::linearAxis(any ? std::min(lo, 0.0) : 0.0, any ? hi : 1.0);
  }
  y.p0 = kTop + kPlotH, y.p1 = kTop;

  CategoryPlot frame(configs, y, "Plan time per configuration", y.log ? "plan time [ms] (log scale)" : "plan time [ms]",
                     "configuration (runs with an outcome)", "box: quartiles, whiskers: min to max");
  std::ostringstream& o = frame.svg;
  const double cw = frame.column_w, plot_w = frame.plot_w;
  if (!any)
    o << "<text x='" << kLeft + plot_w / 2 << "' y='" << kTop + kPlotH / 2
      << "' text-anchor='middle' fill='#555'>no run reported a plan time</text>\n";
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const std::vector<double>& v = data.at(configs[i]);
    const double cx = kLeft + cw * (static_cast<double>(i) + 0.5), bw = std::min(40.0, cw * 0.5);
    o << "<g class='series' data-config='" << svg::escape(configs[i]) << "'>\n<title>" << svg::escape(configs[i])
      << ": " << v.size() << " runs";
    if (!v.empty()) o << ", median " << fixedOrDash(median(v), 2) << " ms, p95 " << fixedOrDash(p95(v), 2) << " ms";
    o << "</title>\n";
    if (v.empty()) {
      o << "<text x='" << cx << "' y='" << y.p0 - 8 << "' text-anchor='middle' fill='#555'>no data</text>\n</g>\n";
      continue;
    }
    const double q1 = y.map(sampleQuantile(v, 0.25)), q2 = y.map(sampleQuantile(v, 0.5)),
                 q3 = y.map(sampleQuantile(v, 0.75));
    o << "<line x1='" << cx << "' y1='" << y.map(v.front()) << "' x2='" << cx << "' y2='" << y.map(v.back())
      << "' stroke='" << seriesColour(i) << "'/>\n";
    o << "<rect x='" << cx - bw / 2 << "' y='" << q3 << "' width='" << bw << "' height='" << q1 - q3 << "' fill='"
      << seriesColour(i) << "' fill-opacity='0.2' stroke='" << seriesColour(i) << "'/>\n";
    o << "<line x1='" << cx - bw / 2 << "' y1='" << q2 << "' x2='" << cx + bw / 2 << "' y2='" << q2 << "' stroke='"
      << seriesColour(i) << "' stroke-width='3'/>\n";
    for (std::size_t k = 0; k < v.size(); ++k) {
      // Deterministic jitter by rank (golden-ratio sequence), so points of equal value stay apart.
      const double jitter = std::fmod(static_cast<double>(k) * 0.6180339887, 1.0) - 0.5;
      o << "<circle cx='" << cx + jitter * bw * 0.8 << "' cy='" << y.map(v[k]) << "' r='2.5' fill='" << seriesColour(i)
        << "' fill-opacity='0.6'/>\n";
    }
    o << "</g>\n";
  }
  return frame.finish();
}

std::string cuspsPlotSvg(const std::vector<BatchRow>& rows) {
  const auto data = byConfig(rows, isSuccess, [](const BatchRow& r) { return static_cast<double>(r.outcome.cusps); });
  const std::vector<std::string> configs = keys(data);
  double hi = 0;
  for (const auto& [c, v] : data)
    if (!v.empty()) hi = std::max(hi, v.back());
  ValueAxis y = svg::linearAxis(0, std::max(hi, 1.0), true);
  y.p0 = kTop + kPlotH, y.p1 = kTop;

  CategoryPlot frame(configs, y, "Cusps per configuration", "cusps (gear changes) per run",
                     "configuration (successful runs)", "bar: mean, whisker: min to max, black: median");
  std::ostringstream& o = frame.svg;
  const double cw = frame.column_w;
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const std::vector<double>& v = data.at(configs[i]);
    const double cx = kLeft + cw * (static_cast<double>(i) + 0.5), bw = std::min(48.0, cw * 0.5);
    double mean = 0;
    for (const double c : v) mean += c / static_cast<double>(v.size());
    o << "<g class='series' data-config='" << svg::escape(configs[i]) << "'>\n<title>" << svg::escape(configs[i])
      << ": " << v.size() << " successful runs";
    if (!v.empty())
      o << ", mean " << fixedNumber(mean, 2) << ", median " << fixedOrDash(median(v), 1) << ", min "
        << fixedNumber(v.front(), 0) << ", max " << fixedNumber(v.back(), 0);
    o << "</title>\n";
    if (v.empty()) {
      o << "<text x='" << cx << "' y='" << y.p0 - 8 << "' text-anchor='middle' fill='#555'>no successful run</text>\n"
        << "</g>\n";
      continue;
    }
    const double top = y.map(mean);
    o << "<rect x='" << cx - bw / 2 << "' y='" << top << "' width='" << bw << "' height='" << y.p0 - top << "' fill='"
      << seriesColour(i) << "' fill-opacity='0.7'/>\n";
    o << "<line x1='" << cx << "' y1='" << y.map(v.front()) << "' x2='" << cx << "' y2='" << y.map(v.back())
      << "' stroke='#333'/>\n";
    for (const double w : {v.front(), v.back()})
      o << "<line x1='" << cx - 6 << "' y1='" << y.map(w) << "' x2='" << cx + 6 << "' y2='" << y.map(w)
        << "' stroke='#333'/>\n";
    o << "<line x1='" << cx - bw / 2 << "' y1='" << y.map(*median(v)) << "' x2='" << cx + bw / 2 << "' y2='"
      << y.map(*median(v)) << "' stroke='black' stroke-width='2'/>\n";
    o << "<text x='" << cx << "' y='" << std::min(top, y.map(v.back())) - 6 << "' text-anchor='middle'>"
      << fixedNumber(mean, 2) << " (n=" << v.size() << ")</text>\n</g>\n";
  }
  return frame.finish();
}

namespace {

/// Where `k` stands in `set`: a series' colour or dash by its name's rank.
std::size_t indexIn(const std::set<std::string>& set, const std::string& k) {
  return static_cast<std::size_t>(std::distance(set.begin(), set.find(k)));
}

}  // namespace

std::string successVsOccupancySvg(const std::vector<BatchRow>& rows) {
  // (family, config) -> occupancy -> (successes, runs)
  std::map<std::pair<std::string, std::string>, std::map<double, std::pair<int, int>>> series;
  std::set<std::string> families, configs;
  for (const BatchRow& r : rows) {
    if (!r.params || !std::isfinite(r.params->occupancy)) continue;
    auto& point = series[{familyOf(r), r.config}][r.params->occupancy];
    point.first += isSuccess(r);
    ++point.second;
    families.insert(familyOf(r));
    configs.insert(r.config);
  }
  const std::string title = "Success rate against occupancy";
  if (series.empty()) return svg::emptyChart(title, "no generated scenarios in this batch");
  double lo = 0, hi = 1;
  for (const auto& [key, pts] : series) lo = std::min(lo, pts.begin()->first), hi = std::max(hi, pts.rbegin()->first);
  ValueAxis x = svg::linearAxis(lo, hi);
  const double plot_w = 460;
  x.p0 = kLeft, x.p1 = kLeft + plot_w;
  ValueAxis y = svg::linearAxis(0, 100);
  y.p0 = kTop + kPlotH, y.p1 = kTop;

  std::vector<LegendEntry> legend;
  for (const auto& [key, pts] : series)
    legend.push_back({key.first + " / " + key.second, seriesColour(indexIn(configs, key.second)),
                      kDashes[indexIn(families, key.first) % kDashes.size()]});
  const std::string note = "colour: configuration, dashes: family";
  const double legend_x = kLeft + plot_w + 30;
  const double width = legend_x + svg::legendWidth(legend, note), height = kTop + kPlotH + 80;
  std::ostringstream o = svg::openChart(width, height, title);
  svg::drawYAxis(o, y, kLeft, kLeft + plot_w, "success rate [%]");
  svg::drawXTicks(o, x, y.p0);
  svg::drawXAxisLine(o, kLeft, kLeft + plot_w, y.p0, "occupancy (fraction of the other spaces taken)");
  std::size_t i = 0;
  for (const auto& [key, pts] : series) {
    const LegendEntry& e = legend[i++];
    o << "<g class='series' data-family='" << svg::escape(key.first) << "' data-config='" << svg::escape(key.second)
      << "'>\n<title>" << svg::escape(e.label) << "</title>\n";
    std::vector<svg::SeriesPoint> points;
    for (const auto& [occ, sr] : pts)
      points.push_back({x.map(occ), y.map(100.0 * sr.first / sr.second),
                        "occupancy " + shortestNumber(occ) + ": " + std::to_string(sr.first) + "/" +
                            std::to_string(sr.second) + " succeeded"});
    svg::drawPointSeries(o, e, points);
    o << "</g>\n";
  }
  svg::drawLegend(o, legend_x, kTop, legend, note);
  o << "</svg>\n";
  return o.str();
}

std::string aisleBlockedVsArrivalsSvg(const std::vector<BatchRow>& rows) {
  // (family, config, layout) -> arrival rate -> the runs' aisle blocked times
  using SeriesKey = std::tuple<std::string, std::string, std::string>;
  std::map<SeriesKey, std::map<double, std::vector<double>>> series;
  std::set<std::string> families, configs, layouts;
  for (const BatchRow& r : rows) {
    if (!r.lot || !r.params || !hasOutcome(r) || !std::isfinite(r.params->arrivals_per_hour) ||
        !std::isfinite(r.lot->aisle_blocked_s))
      continue;
    series[{familyOf(r), r.config, r.params->layout}][r.params->arrivals_per_hour].push_back(r.lot->aisle_blocked_s);
    families.insert(familyOf(r));
    configs.insert(r.config);
    layouts.insert(r.params->layout);
  }
  const std::string title = "Aisle blocked time against arrival rate";
  if (series.empty()) return svg::emptyChart(title, "no whole-lot runs with lot figures in this batch");
  double lo = INFINITY, hi = -INFINITY, top = 0;
  for (const auto& [key, pts] : series)
    for (const auto& [rate, v] : pts) lo = std::min(lo, rate), hi = std::max(hi, rate), top = std::max(top, *median(v));
  ValueAxis x = svg::linearAxis(std::min(lo, 0.0), hi);
  const double plot_w = 460;
  x.p0 = kLeft, x.p1 = kLeft + plot_w;
  ValueAxis y = svg::linearAxis(0, std::max(top, 1.0));
  y.p0 = kTop + kPlotH, y.p1 = kTop;

  std::vector<LegendEntry> legend;
  for (const auto& [key, pts] : series) {
    const auto& [family, config, layout] = key;
    std::string label = layout;
    if (configs.size() > 1) label += " / " + config;
    if (families.size() > 1) label = family + " / " + label;
    legend.push_back({label, seriesColour(indexIn(layouts, layout)),
                      kDashes[(indexIn(configs, config) + indexIn(families, family)) % kDashes.size()]});
  }
  const std::string note = "median over the seeds; colour: layout";
  const double legend_x = kLeft + plot_w + 30;
  const double width = legend_x + svg::legendWidth(legend, note), height = kTop + kPlotH + 80;
  std::ostringstream o = svg::openChart(width, height, title);
  svg::drawYAxis(o, y, kLeft, kLeft + plot_w, "aisle blocked [s]");
  svg::drawXTicks(o, x, y.p0);
  svg::drawXAxisLine(o, kLeft, kLeft + plot_w, y.p0, "arrivals per hour");
  std::size_t i = 0;
  for (const auto& [key, pts] : series) {
    const auto& [family, config, layout] = key;
    const LegendEntry& e = legend[i++];
    o << "<g class='series' data-family='" << svg::escape(family) << "' data-config='" << svg::escape(config)
      << "' data-layout='" << svg::escape(layout) << "'>\n<title>" << svg::escape(e.label) << "</title>\n";
    std::vector<svg::SeriesPoint> points;
    for (const auto& [rate, v] : pts)
      points.push_back({x.map(rate), y.map(*median(v)),
                        shortestNumber(rate) + " arrivals/h: " + fixedNumber(*median(v), 1) + " s over " +
                            std::to_string(v.size()) + " run" + (v.size() == 1 ? "" : "s")});
    svg::drawPointSeries(o, e, points);
    o << "</g>\n";
  }
  svg::drawLegend(o, legend_x, kTop, legend, note);
  o << "</svg>\n";
  return o.str();
}

void writeBatchReport(const std::vector<BatchRow>& rows, const std::string& out_dir, const std::string& title,
                      int runs_planned) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);  // a failure shows as writeOutputFile's error, naming the file
  const std::string dir = out_dir.empty() ? "." : out_dir;
  writeOutputFile(dir + "/summary.md", summaryMarkdown(rows, title, runs_planned));
  writeOutputFile(dir + "/plot_plan_time.svg", planTimePlotSvg(rows));
  writeOutputFile(dir + "/plot_cusps.svg", cuspsPlotSvg(rows));
  writeOutputFile(dir + "/plot_success_vs_occupancy.svg", successVsOccupancySvg(rows));
  writeOutputFile(dir + "/plot_aisle_blocked_vs_arrivals.svg", aisleBlockedVsArrivalsSvg(rows));
}

}  // namespace hypark
