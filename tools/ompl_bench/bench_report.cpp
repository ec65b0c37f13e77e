#include "ompl_bench/bench_report.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "core/number_format.h"
#include "core/sample_quantile.h"
#include "render/svg_chart.h"
#include "render/svg_draw.h"

namespace hypark::bench {

std::string tableNumber(double v, int decimals) { return std::isfinite(v) ? fixedNumber(v, decimals) : "—"; }

namespace {

const PlannerSummary* find(const std::vector<PlannerSummary>& all, const std::string& problem,
                           const std::string& planner) {
  for (const PlannerSummary& s : all)
    if (s.problem == problem && s.planner == planner) return &s;
  return nullptr;
}

std::vector<std::string> problemsOf(const std::vector<PlannerSummary>& all) {
  std::vector<std::string> out;
  for (const PlannerSummary& s : all)
    if (std::find(out.begin(), out.end(), s.problem) == out.end()) out.push_back(s.problem);
  return out;
}

// A target's verdict: met, missed, or not decidable (a side has no solution).
enum class Verdict { Met, Missed, Undecided };
const char* mark(Verdict v) { return v == Verdict::Met ? "yes" : v == Verdict::Missed ? "**no**" : "n/a"; }

struct Tally {
  int met{0}, missed{0}, undecided{0};
  void add(Verdict v) { (v == Verdict::Met ? met : v == Verdict::Missed ? missed : undecided) += 1; }
  std::string text() const {
    return std::to_string(met) + " met, " + std::to_string(missed) + " missed" +
           (undecided ? ", " + std::to_string(undecided) + " n/a" : "");
  }
};

}  // namespace

std::string markdownReport(const std::vector<PlannerSummary>& all, const std::vector<PlannerLabel>& planners,
                           const TargetPlanners& t, const std::string& preamble) {
  std::ostringstream md;
  md.imbue(std::locale::classic());
  md << preamble << "\n";
  const auto problems = problemsOf(all);
  Tally solves, cusps, vs_rrt_star, vs_reference, speed;
  std::ostringstream rows;
  for (const std::string& p : problems) {
    const PlannerSummary* h = find(all, p, t.hybrid);
    const PlannerSummary* hs = find(all, p, t.hybrid_shortest);
    const PlannerSummary* rc = find(all, p, t.rrt_connect);
    const PlannerSummary* rs = find(all, p, t.rrt_star_equal_time);
    const PlannerSummary* ref = find(all, p, t.reference);
    if (!h) continue;
    // 1. solves every problem RRTConnect solves, at least as often
    const Verdict v1 = !rc ? Verdict::Undecided : h->successes >= rc->successes ? Verdict::Met : Verdict::Missed;
    // 2. median cusps at most the lowest median of the OMPL planners
    double ompl_cusps = std::nan("");
    for (const std::string& id : t.ompl)
      if (const PlannerSummary* o = find(all, p, id); o && o->successes > 0)
        ompl_cusps = std::isfinite(ompl_cusps) ? std::min(ompl_cusps, o->median_cusps) : o->median_cusps;
    const Verdict v2 = h->successes == 0               ? Verdict::Missed
                       : !std::isfinite(ompl_cusps)    ? Verdict::Undecided
                       : h->median_cusps <= ompl_cusps ? Verdict::Met
                                                       : Verdict::Missed;
    // 3. median length ≤ 0.9 × RRT* at equal time and ≤ 1.15 × the long-budget reference
    auto lengthTarget = [&](const PlannerSummary* other, double factor) {
      if (h->successes == 0) return Verdict::Missed;
      if (!other || other->successes == 0) return Verdict::Undecided;
      return h->median_length_m <= factor * other->median_length_m ? Verdict::Met : Verdict::Missed;
    };
    const Verdict v3a = lengthTarget(rs, 0.9), v3b = lengthTarget(ref, 1.15);
    // 4. median wall time below RRTConnect + simplifier
    const Verdict v4 = h->successes == 0              ? Verdict::Missed
                       : !rc || rc->successes == 0    ? Verdict::Undecided
                       : h->median_ms < rc->median_ms ? Verdict::Met
                                                      : Verdict::Missed;
    solves.add(v1), cusps.add(v2), vs_rrt_star.add(v3a), vs_reference.add(v3b), speed.add(v4);
    auto succ = [](const PlannerSummary* s) {
      return s ? std::to_string(s->successes) + "/" + std::to_string(s->runs) : std::string("—");
    };
    auto len = [](const PlannerSummary* s) { return s && s->successes ? tableNumber(s->median_length_m, 2) : "—"; };
    auto ms = [](const PlannerSummary* s) { return s && s->successes ? tableNumber(s->median_ms, 0) : "—"; };
    rows << "| " << p << " | " << succ(h) << " / " << succ(rc) << " " << mark(v1) << " | "
         << (h->successes ? tableNumber(h->median_cusps, 1) : "—") << " / " << tableNumber(ompl_cusps, 1) << " "
         << mark(v2) << " | " << len(h) << " (" << len(hs) << ") / " << len(rs) << " " << mark(v3a) << " | " << len(ref)
         << " " << mark(v3b) << " | " << ms(h) << " / " << ms(rc) << " " << mark(v4) << " |\n";
  }
  md << "## Targets\n\n"
     << "hypark hybrid = k = 6, `fewest-reversals` (its `shortest` preset's length in brackets); each cell gives "
        "hypark / OMPL and whether the target is met.\n\n"
     << "| problem | solved: hybrid / RRTConnect (≥) | median cusps: hybrid / lowest OMPL (≤) | median length m: "
        "hybrid / RRT* equal time (≤ 0.9×) | long-budget reference m (hybrid ≤ 1.15×) | median ms: hybrid / "
        "RRTConnect+simplify (<) |\n"
     << "|---|---|---|---|---|---|\n"
     << rows.str() << "\n"
     << "- solves at least as often as RRTConnect: " << solves.text() << "\n"
     << "- median cusps ≤ lowest OMPL: " << cusps.text() << "\n"
     << "- median length ≤ 0.9 × RRT* at equal time: " << vs_rrt_star.text() << "\n"
     << "- median length ≤ 1.15 × long-budget reference: " << vs_reference.text() << "\n"
     << "- median wall time < RRTConnect + simplifier: " << speed.text() << "\n\n";

  md << "## Length and cusps at a glance\n\n"
     << "Median length m / median cusps over each planner's successes, and its successes out of its runs.\n\n"
     << "| problem | RS bound m |";
  for (const PlannerLabel& pl : planners) md << ' ' << pl.label << " |";
  md << "\n|---|---:|";
  for (std::size_t i = 0; i < planners.size(); ++i) md << "---:|";
  md << "\n";
  for (const std::string& p : problems) {
    const PlannerSummary* any = nullptr;
    for (const PlannerLabel& pl : planners)
      if (!any) any = find(all, p, pl.id);
    md << "| " << p << " | " << (any ? tableNumber(any->rs_bound_m, 2) : "—") << " |";
    for (const PlannerLabel& pl : planners) {
      const PlannerSummary* s = find(all, p, pl.id);
      if (!s)
        md << " — |";
      else if (s->successes == 0)
        md << " 0/" << s->runs << " |";
      else
        md << ' ' << tableNumber(s->median_length_m, 2) << " / " << tableNumber(s->median_cusps, 1) << " ("
           << s->successes << '/' << s->runs << ") |";
    }
    md << "\n";
  }
  md << "\n## Every planner on every problem\n\n"
     << "Successes are returned paths that also passed hypark's independent path checker; `checker fails` counts "
        "returned paths that did not. Medians and p95 are over the successes.\n\n"
     << "| problem | planner | success | checker fails | median ms | p95 ms | median length m | length / RS | "
        "cusps | reverse m | min clearance m |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const std::string& p : problems)
    for (const PlannerLabel& pl : planners) {
      const PlannerSummary* s = find(all, p, pl.id);
      if (!s) continue;
      const bool any = s->successes > 0;
      md << "| " << p << " | " << pl.label << " | " << s->successes << "/" << s->runs << " | " << s->checker_failures
         << " | " << (any ? tableNumber(s->median_ms, 0) : "—") << " | " << (any ? tableNumber(s->p95_ms, 0) : "—")
         << " | " << (any ? tableNumber(s->median_length_m, 2) : "—") << " | "
         << (any ? tableNumber(s->median_length_ratio, 2) : "—") << " | "
         << (any ? tableNumber(s->median_cusps, 1) : "—") << " | " << (any ? tableNumber(s->median_reverse_m, 2) : "—")
         << " | " << (any ? tableNumber(s->median_clearance_m, 2) : "—") << " |\n";
    }
  return md.str();
}

std::string metricPlotSvg(const std::vector<RunRow>& rows, const std::vector<PlannerLabel>& planners,
                          const std::string& metric) {
  std::vector<std::string> problems;
  for (const RunRow& r : rows)
    if (std::find(problems.begin(), problems.end(), r.problem) == problems.end()) problems.push_back(r.problem);
  auto value = [&](const RunRow& r) {
    return metric == "cusps" ? static_cast<double>(r.cusps) : r.length_m / r.rs_bound_m;
  };
  struct Mark {
    double q1, q2, q3;
  };
  std::vector<std::vector<std::optional<Mark>>> marks(problems.size(),
                                                      std::vector<std::optional<Mark>>(planners.size()));
  double y_max = metric == "cusps" ? 1.0 : 1.25;
  for (std::size_t i = 0; i < problems.size(); ++i)
    for (std::size_t j = 0; j < planners.size(); ++j) {
      std::vector<double> v;
      for (const RunRow& r : rows)
        if (r.problem == problems[i] && r.planner == planners[j].id && r.success() && r.rs_bound_m > 0)
          v.push_back(value(r));
      if (v.empty()) continue;
      marks[i][j] = Mark{sampleQuantile(v, 0.25), sampleQuantile(v, 0.5), sampleQuantile(v, 0.75)};
      y_max = std::max(y_max, marks[i][j]->q3);
    }
  const bool cusps = metric == "cusps";
  svg::ValueAxis y = cusps ? svg::linearAxis(0.0, y_max, true) : svg::linearAxis(1.0, y_max);
  const double left = 70, top = 56, plot_h = 300, band = std::max(56.0, 9.0 * planners.size());
  const double plot_w = band * problems.size();
  y.p0 = top + plot_h, y.p1 = top;
  std::vector<svg::LegendEntry> legend;
  for (std::size_t j = 0; j < planners.size(); ++j) legend.push_back({planners[j].label, svg::seriesColour(j)});
  const std::string note = "dot: median, bar: interquartile range";
  const double legend_x = left + plot_w + 30;
  std::ostringstream o =
      svg::openChart(legend_x + svg::legendWidth(legend, note), top + plot_h + 140,
                     cusps ? "Cusps (gear changes) per planner" : "Path length / Reeds–Shepp bound per planner");
  svg::drawYAxis(o, y, left, left + plot_w, cusps ? "cusps per path" : "length / RS bound", 18);
  svg::drawCategoryLabels(o, problems, left, band, y.p0, 0, -45);
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const double x0 = left + band * i;
    for (std::size_t j = 0; j < planners.size(); ++j) {
      if (!marks[i][j]) continue;
      const double x = x0 + band * (j + 1) / (planners.size() + 1);
      const char* c = svg::seriesColour(j);
      o << "<g class='mark' data-problem='" << svg::escape(problems[i]) << "' data-planner='" << planners[j].id
        << "'><line x1='" << x << "' x2='" << x << "' y1='" << y.map(marks[i][j]->q1) << "' y2='"
        << y.map(marks[i][j]->q3) << "' stroke='" << c << "' stroke-width='2'/><circle cx='" << x << "' cy='"
        << y.map(marks[i][j]->q2) << "' r='3.5' fill='" << c << "'/></g>\n";
    }
  }
  svg::drawLegend(o, legend_x, top, legend, note);
  o << "</svg>\n";
  return o.str();
}

std::string problemPictureSvg(const PlanProblem& problem, const std::vector<PlannerLabel>& planners,
                              const std::map<std::string, BestPath>& best) {
  std::vector<Pose2> poses{problem.start, problem.goal};
  Bounds b = svg::fitFootprints(problem.world.bounds, problem.car, poses);
  const double ppm = std::clamp(360.0 / std::max(b.width(), b.height()), 4.0, 30.0);
  const svg::Canvas cv(b, ppm);
  const int columns = 4;
  const int rows = static_cast<int>((planners.size() + columns - 1) / columns);
  const double title_h = 34, caption_h = 22, pad = 10;
  const double panel_w = cv.width() + pad, panel_h = cv.height() + caption_h + pad;
  const double width = columns * panel_w + pad, height = title_h + rows * panel_h + 24;
  std::ostringstream o;
  o.imbue(std::locale::classic());
  o << std::fixed << std::setprecision(3);
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height << "' viewBox='0 0 "
    << width << ' ' << height << "' font-family='sans-serif' font-size='12'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n"
    << "<text x='" << pad << "' y='22' font-size='15' font-weight='bold'>" << svg::escape(problem.name)
    << ": each planner's shortest checked path</text>\n";
  for (std::size_t j = 0; j < planners.size(); ++j) {
    const double x0 = pad + panel_w * (j % columns), y0 = title_h + panel_h * (j / columns);
    o << "<g class='panel' data-planner='" << planners[j].id << "' transform='translate(" << x0 << ' ' << y0 << ")'>\n";
    const auto b = best.find(planners[j].id);
    o << "<text x='0' y='14' font-weight='bold'>" << svg::escape(planners[j].label)
      << "</text>\n"
      // A nested <svg> clips what lies outside the panel (obstacles beyond the area).
      << "<svg x='0' y='" << caption_h << "' width='" << cv.width() << "' height='" << cv.height()
      << "' overflow='hidden'>\n";
    svg::drawWorld(o, cv, problem.world);
    if (b != best.end()) {
      svg::drawGearPath(o, cv, b->second.path, 2.0);
      svg::drawCusps(o, cv, b->second.path);
    }
    svg::drawStartGoal(o, cv, problem.car, problem.start, problem.goal);
    o << "<text x='6' y='" << cv.height() - 8 << "' font-size='12' fill='#222'>"
      << svg::escape(b != best.end() ? b->second.caption : "no checked path") << "</text>\n";
    o << "</svg></g>\n";
  }
  svg::drawGearKey(o, pad, height - 8);
  o << "</svg>\n";
  return o.str();
}

}  // namespace hypark::bench
