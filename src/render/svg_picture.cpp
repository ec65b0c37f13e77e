#include "render/svg_picture.h"

#include <array>
#include <cmath>
#include <sstream>

namespace hypark {

namespace {

constexpr std::array<const char*, 8> kInputColours{"#8e44ad", "#16a085", "#c0392b", "#2c3e50",
                                                   "#d35400", "#27ae60", "#7f8c8d", "#f39c12"};
constexpr const char* kForward = "#1f6fd1";
constexpr const char* kReverse = "#f08c00";

class Canvas {
 public:
  Canvas(const Bounds& b, double ppm) : b_(b), ppm_(ppm) {}
  double x(double wx) const { return (wx - b_.min_x) * ppm_; }
  double y(double wy) const { return (b_.max_y - wy) * ppm_; }  // SVG's y grows downwards
  double width() const { return b_.width() * ppm_; }
  double height() const { return b_.height() * ppm_; }
  std::string points(const std::vector<Point2>& pts) const {
    std::ostringstream o;
    o.precision(2);
    o << std::fixed;
    for (const Point2& p : pts) o << x(p.x) << ',' << y(p.y) << ' ';
    return o.str();
  }

 private:
  Bounds b_;
  double ppm_;
};

std::vector<Point2> outline(const CarModel& car, const Pose2& p) {
  const auto fp = car.footprint(p);
  return {fp.begin(), fp.end()};
}

void polyline(std::ostringstream& o, const Canvas& cv, const std::vector<PathSample>& smp, std::size_t from,
              std::size_t to, const char* colour, double width_px, double opacity) {
  std::vector<Point2> pts;
  for (std::size_t i = from; i <= to && i < smp.size(); ++i) pts.push_back({smp[i].pose.x, smp[i].pose.y});
  o << "<polyline fill='none' stroke='" << colour << "' stroke-width='" << width_px << "' stroke-opacity='" << opacity
    << "' stroke-linejoin='round' points='" << cv.points(pts) << "'/>\n";
}

// One polyline per run of equal gear, so the colour says the gear.
void gearPath(std::ostringstream& o, const Canvas& cv, const Path& p, double width_px) {
  const auto smp = p.sample(0.1);
  std::size_t run = 0;
  for (std::size_t i = 1; i <= smp.size(); ++i)
    if (i == smp.size() || smp[i].gear != smp[run].gear) {
      polyline(o, cv, smp, run, i - 1, smp[run].gear == Gear::Forward ? kForward : kReverse, width_px, 1.0);
      run = i;
    }
}

}  // namespace

std::string renderManeuverSvg(const PlanProblem& problem, const PlanResult& result, const SvgOptions& options) {
  // Frame: the bounds, grown to include everything drawn.
  Bounds b = problem.world.bounds;
  auto grow = [&](double x, double y) {
    b.min_x = std::min(b.min_x, x - 1), b.max_x = std::max(b.max_x, x + 1);
    b.min_y = std::min(b.min_y, y - 1), b.max_y = std::max(b.max_y, y + 1);
  };
  if (!(b.width() > 0 && b.height() > 0)) b = {problem.start.x, problem.start.y, problem.start.x, problem.start.y};
  for (const Pose2& p : {problem.start, problem.goal})
    for (const Point2& c : problem.car.footprint(p)) grow(c.x, c.y);
  const double legend_h = 90.0 / options.pixels_per_m;  // room for the legend below the scene
  const Bounds scene = b;
  b.min_y -= legend_h;
  const Canvas cv(b, options.pixels_per_m);
  std::ostringstream o;
  o.precision(3);
  o << std::fixed;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << cv.width() << "' height='" << cv.height()
    << "' viewBox='0 0 " << cv.width() << ' ' << cv.height() << "' font-family='sans-serif'>\n";
  o << "<rect width='100%' height='100%' fill='white'/>\n";
  const Bounds& wb = problem.world.bounds;
  o << "<rect x='" << cv.x(wb.min_x) << "' y='" << cv.y(wb.max_y) << "' width='" << wb.width() * options.pixels_per_m
    << "' height='" << wb.height() * options.pixels_per_m
    << "' fill='#fbfbf8' stroke='#999' stroke-dasharray='6,4'/>\n";
  for (const Obstacle& ob : problem.world.obstacles) {
    if (ob.kind == ObstacleKind::Wall)
      o << "<polyline fill='none' stroke='#555' stroke-linecap='square' stroke-width='"
        << ob.width_m * options.pixels_per_m << "' points='" << cv.points(ob.points) << "'><title>" << ob.id
        << "</title></polyline>\n";
    else
      o << "<polygon fill='" << (ob.kind == ObstacleKind::Car ? "#b8c4d6" : "#9a9a9a")
        << "' stroke='#444' stroke-width='1' points='" << cv.points(ob.points) << "'><title>" << ob.id
        << "</title></polygon>\n";
  }
  for (std::size_t i = 0; i < result.input_paths.size(); ++i) {
    const auto smp = result.input_paths[i].sample(0.1);
    polyline(o, cv, smp, 0, smp.size(), kInputColours[i % kInputColours.size()], 1.5, 0.8);
  }
  const Path& path = result.path;
  if (!path.empty()) {
    for (const PathSample& s : path.sample(options.footprint_spacing_m))
      o << "<polygon fill='none' stroke='" << (s.gear == Gear::Forward ? kForward : kReverse)
        << "' stroke-opacity='0.25' stroke-width='1' points='" << cv.points(outline(problem.car, s.pose)) << "'/>\n";
    gearPath(o, cv, path, 3.5);
    const auto& segs = path.segments();
    for (std::size_t i = 1; i < segs.size(); ++i)
      if (segs[i].gear != segs[i - 1].gear)
        o << "<circle cx='" << cv.x(segs[i].start.x) << "' cy='" << cv.y(segs[i].start.y)
          << "' r='5' fill='white' stroke='#c0392b' stroke-width='2.5'><title>cusp</title></circle>\n";
  }
  o << "<polygon fill='#2ecc7133' stroke='#27ae60' stroke-width='2' points='"
    << cv.points(outline(problem.car, problem.start)) << "'><title>start</title></polygon>\n";
  o << "<polygon fill='#e74c3c33' stroke='#c0392b' stroke-width='2' points='"
    << cv.points(outline(problem.car, problem.goal)) << "'><title>goal</title></polygon>\n";

  // Legend.
  const double lx = cv.x(scene.min_x) + 10, ly0 = cv.y(scene.min_y) + 22;
  double ly = ly0;
  auto line = [&](const std::string& text) {
    o << "<text x='" << lx << "' y='" << ly << "' font-size='14'>" << text << "</text>\n";
    ly += 19;
  };
  std::ostringstream head;
  head.precision(2);
  head << std::fixed << (options.title.empty() ? problem.name : options.title) << " — " << toString(result.status);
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
    line(result.reason);
  }
  o << "<line x1='" << lx << "' y1='" << ly - 5 << "' x2='" << lx + 30 << "' y2='" << ly - 5 << "' stroke='" << kForward
    << "' stroke-width='4'/><text x='" << lx + 36 << "' y='" << ly << "' font-size='13'>forward</text>\n";
  o << "<line x1='" << lx + 110 << "' y1='" << ly - 5 << "' x2='" << lx + 140 << "' y2='" << ly - 5 << "' stroke='"
    << kReverse << "' stroke-width='4'/><text x='" << lx + 146 << "' y='" << ly << "' font-size='13'>reverse</text>\n";
  o << "<circle cx='" << lx + 225 << "' cy='" << ly - 5
    << "' r='5' fill='white' stroke='#c0392b' stroke-width='2.5'/><text x='" << lx + 236 << "' y='" << ly
    << "' font-size='13'>cusp</text>\n";
  if (!result.input_paths.empty())
    o << "<text x='" << lx + 290 << "' y='" << ly << "' font-size='13'>thin: the " << result.input_paths.size()
      << " C-PRM input paths</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace hypark
