#pragma once

#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

/// The charts of the batch report and the benchmark report: value axes with
/// round ticks, category axes, legends. One module so every chart hypark
/// writes looks alike (fonts, grid, colours) and reads alike to a test (the
/// classes 'title', 'y-axis', 'x-axis', 'axis-label', 'legend', 'legend-entry').
/// Pictures of the world (a plan, a run) are svg_draw's.
namespace hypark::svg {

/// A value axis, linear or base-10 logarithmic, mapped onto pixels p0..p1
/// (p0 is the axis' start: the bottom of a vertical axis).
struct ValueAxis {
  double lo{0}, hi{1};
  bool log{false};
  double p0{0}, p1{1};
  /// Pixels of `v`, clamped to the axis.
  double map(double v) const;
};

/// A linear axis from `lo` to a round number at or above `max`; with
/// `integer_steps` no tick falls between two integers (counts).
ValueAxis linearAxis(double lo, double max, bool integer_steps = false);

/// A base-10 logarithmic axis from the power of ten at or below `lo` (> 0)
/// to the one at or above `hi`, at least one decade.
ValueAxis logAxis(double lo, double hi);

struct Tick {
  double value;
  std::string label;
};

/// Round ticks: 1, 2 or 5 times a power of ten apart on a linear axis; the
/// powers of ten (and 2 and 5 times them over few decades) on a log axis.
std::vector<Tick> ticks(const ValueAxis& a);

/// The colour of series `i` (cycles through eight).
const char* seriesColour(std::size_t i);

/// A chart's `<svg>` (C locale, 2 decimals), its `<title>`, a white
/// background and the title centred at the top.
std::ostringstream openChart(double width, double height, const std::string& title);

/// Grid lines from x0 to x1 at the ticks of `y`, their labels left of x0, the
/// axis line and the rotated `label` at x = label_x.
void drawYAxis(std::ostringstream& o, const ValueAxis& y, double x0, double x1, const std::string& label,
               double label_x = 22);

/// Tick marks and labels of a horizontal value axis along y (pixels).
void drawXTicks(std::ostringstream& o, const ValueAxis& x, double y);

/// The horizontal axis line from x0 to x1 at y and its label below.
void drawXAxisLine(std::ostringstream& o, double x0, double x1, double y, const std::string& label,
                   double label_dy = 50);

/// Category names under columns of width `column_w` starting at x0, slanted
/// by `slant_deg` when there are more than `upright_max` of them.
void drawCategoryLabels(std::ostringstream& o, const std::vector<std::string>& names, double x0, double column_w,
                        double y, std::size_t upright_max = 4, double slant_deg = -25);

struct LegendEntry {
  std::string label;
  const char* colour;
  const char* dash{""};  ///< stroke-dasharray; "" draws a solid line
};

/// "legend" and one line sample per entry from (x, top) down, then `note`.
void drawLegend(std::ostringstream& o, double x, double top, const std::vector<LegendEntry>& entries,
                const std::string& note);

/// About how wide drawLegend's text runs, in pixels.
double legendWidth(const std::vector<LegendEntry>& entries, const std::string& note);

struct SeriesPoint {
  double x_px;
  double y_px;
  std::string tooltip;
};

/// One series of a line chart: a line through its points and a dot with its
/// tooltip at each, in the legend entry's colour and dashes.
void drawPointSeries(std::ostringstream& o, const LegendEntry& e, const std::vector<SeriesPoint>& points);

/// A chart with nothing to show: `message` in a grey box.
std::string emptyChart(const std::string& title, const std::string& message);

}  // namespace hypark::svg
