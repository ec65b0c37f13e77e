#include "render/svg_picture.h"

#include <cmath>
#include <sstream>

#include "render/svg_draw.h"

namespace hypark {

namespace {

using svg::Canvas;

// Faint car outlines along the path, coloured by gear, so the swept area shows.
void drawPathOutlines(std::ostringstream& o, const Canvas& cv, const CarModel& car, const Path& path,
                      double spacing_m) {
  for (const PathSample& s : path.sample(spacing_m))
    o << "<polygon fill='none' stroke='" << (s.gear == Gear::Forward ? svg::kForward : svg::kReverse)
      << "' stroke-opacity='0.25' stroke-width='1' points='" << cv.points(svg::outline(car, s.pose)) << "'/>\n";
}

}  // namespace

std::string renderManeuverSvg(const PlanProblem& problem, const PlanResult& result, const SvgOptions& options) {
  // Frame: the bounds, grown to include everything drawn.
  Bounds b = svg::fitFootprints(problem.world.bounds, problem.car, {problem.start, problem.goal});
  const double legend_h = 90.0 / options.pixels_per_m;  // room for the legend below the scene
  const Bounds scene = b;
  b.min_y -= legend_h;
  const Canvas cv(b, options.pixels_per_m);
  std::ostringstream o;
  o.precision(3);
  o << std::fixed;
  svg::openSvg(o, cv);
  svg::drawWorld(o, cv, problem.world);
  svg::drawInputPaths(o, cv, result.input_paths);
  const Path& path = result.path;
  if (!path.empty()) {
    drawPathOutlines(o, cv, problem.car, path, options.footprint_spacing_m);
    svg::drawGearPath(o, cv, path, 3.5);
    svg::drawCusps(o, cv, path);
  }
  svg::drawStartGoal(o, cv, problem.car, problem.start, problem.goal);

  // Legend.
  const double lx = cv.x(scene.min_x) + 10, ly0 = cv.y(scene.min_y) + 22;
  double ly = ly0;
  auto line = [&](const std::string& text) {
    o << "<text x='" << lx << "' y='" << ly << "' font-size='14'>" << text << "</text>\n";
    ly += 19;
  };
  std::ostringstream head;
  head.precision(2);
  head << std::fixed << svg::escape(options.title.empty() ? problem.name : options.title) << " — "
       << toString(result.status);
  if (result.solved())
    head << ": length " << result.metrics.length_m << " m, " << result.metrics.cusps << " cusps, reverse "
         << result.metrics.reverse_length_m << " m";
  line(head.str());
  if (result.solved()) {
    std::ostringstream m;
    m.precision(3);
    m << std::fixed << "min clearance " << result.metrics.min_clearance_m << " m, max |κ| "
      << result.metrics.max_abs_curvature << " 1/m, smoothness Σ|Δκ| " << result.metrics.smoothness << " 1/m, plan "
      << result.plan_ms << " ms";
    line(m.str());
  } else {
    line(svg::escape(result.reason));
  }
  svg::drawGearKey(o, lx, ly);
  if (!result.input_paths.empty())
    o << "<text x='" << lx + 290 << "' y='" << ly << "' font-size='13'>thin: the " << result.input_paths.size()
      << " C-PRM input paths</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace hypark
