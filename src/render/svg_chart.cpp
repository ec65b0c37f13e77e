#include "render/svg_chart.h"

#include <algorithm>
#include <cmath>
#include <locale>

#include "core/number_format.h"
#include "render/svg_draw.h"

namespace hypark::svg {

namespace {

// Exact for the few decades a chart spans, unlike std::pow's last bit.
double pow10(int k) {
  double p = 1;
  for (int i = 0; i < std::abs(k); ++i) p *= 10;
  return k >= 0 ? p : 1 / p;
}

/// 1, 2 or 5 times a power of ten, at least `raw`.
double niceStep(double raw) {
  const int k = static_cast<int>(std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * pow10(k) >= raw * (1 - 1e-12)) return m * pow10(k);
  return 10 * pow10(k);
}

}  // namespace

double ValueAxis::map(double v) const {
  const double t = log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
  return p0 + std::clamp(t, 0.0, 1.0) * (p1 - p0);
}

ValueAxis linearAxis(double lo, double max, bool integer_steps) {
  ValueAxis a;
  a.lo = lo;
  double step = niceStep(std::max(max - lo, 1e-9) / 5);
  if (integer_steps) step = std::max(step, 1.0);
  a.hi = lo + std::ceil((max - lo) / step - 1e-9) * step;
  if (a.hi <= a.lo) a.hi = a.lo + step;
  return a;
}

ValueAxis logAxis(double lo, double hi) {
  ValueAxis a;
  a.log = true;
  a.lo = pow10(static_cast<int>(std::floor(std::log10(lo))));
  a.hi = pow10(static_cast<int>(std::ceil(std::log10(hi))));
  if (a.hi <= a.lo) a.hi = a.lo * 10;
  return a;
}

std::vector<Tick> ticks(const ValueAxis& a) {
  std::vector<Tick> out;
  if (a.log) {
    const int k0 = static_cast<int>(std::lround(std::log10(a.lo))),
              k1 = static_cast<int>(std::lround(std::log10(a.hi)));
    for (int k = k0; k <= k1; ++k)
      for (const double m : {1.0, 2.0, 5.0}) {
        if (m != 1 && k1 - k0 > 2) continue;  // intermediate ticks only over a few decades
        const double v = k >= 0 ? m * pow10(k) : m / pow10(-k);
        if (v >= a.lo * (1 - 1e-9) && v <= a.hi * (1 + 1e-9)) out.push_back({v, shortestNumber(v)});
      }
    return out;
  }
  const double step = niceStep((a.hi - a.lo) / 5);
  const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
  for (int i = 0;; ++i) {
    const double v = a.lo + i * step;
    if (v > a.hi + step * 1e-9) break;
    out.push_back({v, fixedNumber(v, decimals)});
  }
  return out;
}

const char* seriesColour(std::size_t i) { return kInputColours[i % kInputColours.size()]; }

std::ostringstream openChart(double width, double height, const std::string& title) {
  std::ostringstream o;
  o.imbue(std::locale::classic());
  o.precision(2);
  o << std::fixed;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height << "' viewBox='0 0 "
    << width << ' ' << height << "' font-family='sans-serif' font-size='12'>\n";
  o << "<title>" << escape(title) << "</title>\n";
  o << "<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text class='title' x='" << width / 2 << "' y='28' text-anchor='middle' font-size='16' font-weight='bold'>"
    << escape(title) << "</text>\n";
  return o;
}

void drawYAxis(std::ostringstream& o, const ValueAxis& y, double x0, double x1, const std::string& label,
               double label_x) {
  o << "<g class='y-axis'>\n";
  for (const Tick& t : ticks(y)) {
    const double py = y.map(t.value);
    o << "<line x1='" << x0 << "' y1='" << py << "' x2='" << x1 << "' y2='" << py << "' stroke='#e3e3e3'/>\n";
    o << "<text x='" << x0 - 6 << "' y='" << py + 4 << "' text-anchor='end'>" << t.label << "</text>\n";
  }
  o << "<line x1='" << x0 << "' y1='" << y.p0 << "' x2='" << x0 << "' y2='" << y.p1 << "' stroke='#333'/>\n</g>\n";
  const double cy = (y.p0 + y.p1) / 2;
  o << "<text class='axis-label' x='" << label_x << "' y='" << cy << "' text-anchor='middle' transform='rotate(-90 "
    << label_x << ' ' << cy << ")'>" << escape(label) << "</text>\n";
}

void drawXTicks(std::ostringstream& o, const ValueAxis& x, double y) {
  o << "<g class='x-axis'>\n";
  for (const Tick& t : ticks(x))
    o << "<line x1='" << x.map(t.value) << "' y1='" << y << "' x2='" << x.map(t.value) << "' y2='" << y + 5
      << "' stroke='#333'/>\n<text x='" << x.map(t.value) << "' y='" << y + 18 << "' text-anchor='middle'>" << t.label
      << "</text>\n";
  o << "</g>\n";
}

void drawXAxisLine(std::ostringstream& o, double x0, double x1, double y, const std::string& label, double label_dy) {
  o << "<line x1='" << x0 << "' y1='" << y << "' x2='" << x1 << "' y2='" << y << "' stroke='#333'/>\n";
  o << "<text class='axis-label' x='" << (x0 + x1) / 2 << "' y='" << y + label_dy << "' text-anchor='middle'>"
    << escape(label) << "</text>\n";
}

void drawCategoryLabels(std::ostringstream& o, const std::vector<std::string>& names, double x0, double column_w,
                        double y, std::size_t upright_max, double slant_deg) {
  const bool slant = names.size() > upright_max;
  o << "<g class='x-axis'>\n";
  for (std::size_t i = 0; i < names.size(); ++i) {
    const double cx = x0 + column_w * (static_cast<double>(i) + 0.5);
    o << "<text x='" << cx << "' y='" << y + 18 << "' text-anchor='" << (slant ? "end" : "middle") << "'";
    if (slant) o << " transform='rotate(" << slant_deg << ' ' << cx << ' ' << y + 18 << ")'";
    o << ">" << escape(names[i]) << "</text>\n";
  }
  o << "</g>\n";
}

void drawLegend(std::ostringstream& o, double x, double top, const std::vector<LegendEntry>& entries,
                const std::string& note) {
  o << "<g class='legend'>\n<text x='" << x << "' y='" << top << "' font-weight='bold'>legend</text>\n";
  double y = top + 20;
  for (const LegendEntry& e : entries) {
    o << "<g class='legend-entry'><line x1='" << x << "' y1='" << y - 4 << "' x2='" << x + 24 << "' y2='" << y - 4
      << "' stroke='" << e.colour << "' stroke-width='3'";
    if (*e.dash) o << " stroke-dasharray='" << e.dash << "'";
    o << "/><text x='" << x + 30 << "' y='" << y << "'>" << escape(e.label) << "</text></g>\n";
    y += 18;
  }
  if (!note.empty())
    o << "<text x='" << x << "' y='" << y + 8 << "' fill='#555' font-size='11'>" << escape(note) << "</text>\n";
  o << "</g>\n";
}

double legendWidth(const std::vector<LegendEntry>& entries, const std::string& note) {
  std::size_t chars = note.size() * 11 / 12;
  for (const LegendEntry& e : entries) chars = std::max(chars, e.label.size() + 5);
  return 24 + 6.5 * static_cast<double>(chars);
}

void drawPointSeries(std::ostringstream& o, const LegendEntry& e, const std::vector<SeriesPoint>& points) {
  std::ostringstream line;
  line.imbue(std::locale::classic());
  line.precision(2);
  line << std::fixed;
  for (const SeriesPoint& p : points) line << p.x_px << ',' << p.y_px << ' ';
  o << "<polyline fill='none' stroke='" << e.colour << "' stroke-width='2'";
  if (*e.dash) o << " stroke-dasharray='" << e.dash << "'";
  o << " points='" << line.str() << "'/>\n";
  for (const SeriesPoint& p : points)
    o << "<circle cx='" << p.x_px << "' cy='" << p.y_px << "' r='3.5' fill='" << e.colour << "'><title>" << p.tooltip
      << "</title></circle>\n";
}

std::string emptyChart(const std::string& title, const std::string& message) {
  std::ostringstream o = openChart(640, 200, title);
  o << "<rect x='40' y='50' width='560' height='120' fill='#f6f6f6' stroke='#bbb'/>\n"
       "<text class='empty' x='320' y='115' text-anchor='middle' font-size='14'>"
    << message << "</text>\n</svg>\n";
  return o.str();
}

}  // namespace hypark::svg
