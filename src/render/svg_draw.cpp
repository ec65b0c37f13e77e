#include "render/svg_draw.h"

#include <algorithm>

namespace hypark::svg {

std::string Canvas::points(const std::vector<Point2>& pts) const {
  std::ostringstream o;
  o.precision(2);
  o << std::fixed;
  for (const Point2& p : pts) o << x(p.x) << ',' << y(p.y) << ' ';
  return o.str();
}

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::vector<Point2> outline(const CarModel& car, const Pose2& pose) {
  const auto fp = car.footprint(pose);
  return {fp.begin(), fp.end()};
}

Bounds fitFootprints(Bounds b, const CarModel& car, const std::vector<Pose2>& poses) {
  if (!(b.width() > 0 && b.height() > 0) && !poses.empty())
    b = {poses.front().x, poses.front().y, poses.front().x, poses.front().y};
  for (const Pose2& p : poses)
    for (const Point2& c : car.footprint(p)) {
      b.min_x = std::min(b.min_x, c.x - 1), b.max_x = std::max(b.max_x, c.x + 1);
      b.min_y = std::min(b.min_y, c.y - 1), b.max_y = std::max(b.max_y, c.y + 1);
    }
  return b;
}

void openSvg(std::ostringstream& o, const Canvas& cv) {
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << cv.width() << "' height='" << cv.height()
    << "' viewBox='0 0 " << cv.width() << ' ' << cv.height() << "' font-family='sans-serif'>\n";
  o << "<rect width='100%' height='100%' fill='white'/>\n";
}

void drawWorld(std::ostringstream& o, const Canvas& cv, const WorldSpec& world) {
  const Bounds& wb = world.bounds;
  const double ppm = cv.pixelsPerMetre();
  o << "<rect x='" << cv.x(wb.min_x) << "' y='" << cv.y(wb.max_y) << "' width='" << wb.width() * ppm << "' height='"
    << wb.height() * ppm << "' fill='#fbfbf8' stroke='#999' stroke-dasharray='6,4'/>\n";
  for (const Obstacle& ob : world.obstacles) {
    if (ob.kind == ObstacleKind::Wall)
      o << "<polyline fill='none' stroke='#555' stroke-linecap='square' stroke-width='" << ob.width_m * ppm
        << "' points='" << cv.points(ob.points) << "'><title>" << escape(ob.id) << "</title></polyline>\n";
    else
      o << "<polygon fill='" << (ob.kind == ObstacleKind::Car ? "#b8c4d6" : "#9a9a9a")
        << "' stroke='#444' stroke-width='1' points='" << cv.points(ob.points) << "'><title>" << escape(ob.id)
        << "</title></polygon>\n";
  }
}

void drawPolyline(std::ostringstream& o, const Canvas& cv, const std::vector<PathSample>& samples, std::size_t from,
                  std::size_t to, const char* colour, double width_px, double opacity) {
  std::vector<Point2> pts;
  for (std::size_t i = from; i <= to && i < samples.size(); ++i) pts.push_back({samples[i].pose.x, samples[i].pose.y});
  o << "<polyline fill='none' stroke='" << colour << "' stroke-width='" << width_px << "' stroke-opacity='" << opacity
    << "' stroke-linejoin='round' points='" << cv.points(pts) << "'/>\n";
}

void drawInputPaths(std::ostringstream& o, const Canvas& cv, const std::vector<Path>& inputs) {
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const auto smp = inputs[i].sample(0.1);
    drawPolyline(o, cv, smp, 0, smp.size(), kInputColours[i % kInputColours.size()], 1.5, 0.8);
  }
}

void drawGearPath(std::ostringstream& o, const Canvas& cv, const Path& path, double width_px) {
  const auto smp = path.sample(0.1);
  std::size_t run = 0;
  for (std::size_t i = 1; i <= smp.size(); ++i)
    if (i == smp.size() || smp[i].gear != smp[run].gear) {
      drawPolyline(o, cv, smp, run, i - 1, smp[run].gear == Gear::Forward ? kForward : kReverse, width_px, 1.0);
      run = i;
    }
}

void drawCusps(std::ostringstream& o, const Canvas& cv, const Path& path) {
  const auto& segs = path.segments();
  for (std::size_t i = 1; i < segs.size(); ++i)
    if (segs[i].gear != segs[i - 1].gear)
      o << "<circle cx='" << cv.x(segs[i].start.x) << "' cy='" << cv.y(segs[i].start.y)
        << "' r='5' fill='white' stroke='#c0392b' stroke-width='2.5'><title>cusp</title></circle>\n";
}

void drawStartGoal(std::ostringstream& o, const Canvas& cv, const CarModel& car, const Pose2& start,
                   const Pose2& goal) {
  o << "<polygon fill='#2ecc7133' stroke='#27ae60' stroke-width='2' points='" << cv.points(outline(car, start))
    << "'><title>start</title></polygon>\n";
  o << "<polygon fill='#e74c3c33' stroke='#c0392b' stroke-width='2' points='" << cv.points(outline(car, goal))
    << "'><title>goal</title></polygon>\n";
}

void drawGearKey(std::ostringstream& o, double x, double y) {
  o << "<line x1='" << x << "' y1='" << y - 5 << "' x2='" << x + 30 << "' y2='" << y - 5 << "' stroke='" << kForward
    << "' stroke-width='4'/><text x='" << x + 36 << "' y='" << y << "' font-size='13'>forward</text>\n";
  o << "<line x1='" << x + 110 << "' y1='" << y - 5 << "' x2='" << x + 140 << "' y2='" << y - 5 << "' stroke='"
    << kReverse << "' stroke-width='4'/><text x='" << x + 146 << "' y='" << y << "' font-size='13'>reverse</text>\n";
  o << "<circle cx='" << x + 225 << "' cy='" << y - 5
    << "' r='5' fill='white' stroke='#c0392b' stroke-width='2.5'/><text x='" << x + 236 << "' y='" << y
    << "' font-size='13'>cusp</text>\n";
}

}  // namespace hypark::svg
