#include "io/problem_reader.h"

#include <fcntl.h>
#include <google/protobuf/text_format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/number_format.h"
#include "core/polygon.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/proto_convert.h"
#include "io/text_format_errors.h"

namespace hypark {

namespace {

/// The margin the competition grows its bounds by; used when a file has none.
constexpr double kDefaultBoundsMargin_m = 10.0;

bool finitePose(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta); }

std::string obstacleName(const Obstacle& o, std::size_t i) {
  std::string s = "world.obstacles[" + std::to_string(i) + "]";
  if (!o.id.empty()) s += " (id \"" + o.id + "\")";
  return s;
}

/// "N distinct points": what a shape has left after dropRepeatedVertices.
std::string distinctPoints(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " distinct point" : " distinct points");
}

/// Why obstacle `o` is unusable, or "".
std::string obstacleDefect(const Obstacle& o) {
  for (std::size_t k = 0; k < o.points.size(); ++k)
    if (!std::isfinite(o.points[k].x) || !std::isfinite(o.points[k].y))
      return "point " + std::to_string(k) + " (" + shortestNumber(o.points[k].x) + ", " +
             shortestNumber(o.points[k].y) + ") is not finite";
  if (!std::isfinite(o.width_m)) return "width_m " + shortestNumber(o.width_m) + " is not finite";
  switch (o.kind) {
    case ObstacleKind::Polygon:
      return polygonDefect(o.points);
    case ObstacleKind::Wall:
      if (o.points.size() < 2) return "has " + distinctPoints(o.points.size()) + ", a WALL needs at least 2";
      if (!std::isfinite(o.width_m) || o.width_m <= 0.0)
        return "a WALL needs width_m > 0, got " + shortestNumber(o.width_m);
      return "";
    case ObstacleKind::Car:
      if (o.points.size() != 4) return "has " + distinctPoints(o.points.size()) + ", a CAR needs exactly 4";
      return polygonDefect(o.points);
  }
  return "";
}

/// Bounding box of start, goal and every obstacle point, grown by the margin.
Bounds defaultBounds(const PlanProblem& p) {
  Bounds b{p.start.x, p.start.y, p.start.x, p.start.y};
  auto add = [&b](double x, double y) {
    b.min_x = std::min(b.min_x, x);
    b.min_y = std::min(b.min_y, y);
    b.max_x = std::max(b.max_x, x);
    b.max_y = std::max(b.max_y, y);
  };
  add(p.goal.x, p.goal.y);
  for (const Obstacle& o : p.world.obstacles)
    for (const Point2& q : o.points) add(q.x, q.y);
  return {b.min_x - kDefaultBoundsMargin_m, b.min_y - kDefaultBoundsMargin_m, b.max_x + kDefaultBoundsMargin_m,
          b.max_y + kDefaultBoundsMargin_m};
}

/// Puts each innermost message (a point, a pose, the bounds) on one line:
/// TextFormat gives every field its own line, which makes a lot of 50
/// obstacles a file of 1500 lines. Line-based is safe because text format
/// escapes newlines inside strings, so a line that is exactly "}" closes a
/// message and a line ending in " {" opens one.
std::string collapseInnermostMessages(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  auto trimmed = [](const std::string& l) {
    const std::size_t b = l.find_first_not_of(' ');
    return b == std::string::npos ? std::string() : l.substr(b);
  };
  auto opens = [](const std::string& l) { return l.size() >= 2 && l.compare(l.size() - 2, 2, " {") == 0; };
  std::string out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::size_t end = i + 1;
    if (opens(lines[i])) {
      while (end < lines.size() && !opens(lines[end]) && trimmed(lines[end]) != "}") ++end;
      if (end < lines.size() && trimmed(lines[end]) == "}") {
        std::string one = lines[i];
        for (std::size_t k = i + 1; k <= end; ++k) one.append(1, ' ').append(trimmed(lines[k]));
        if (one.size() <= 120) {
          out += one + "\n";
          i = end;
          continue;
        }
      }
    }
    out += lines[i] + "\n";
  }
  return out;
}

}  // namespace

std::string polygonDefect(const std::vector<Point2>& points) {
  const std::size_t n = points.size();
  if (n < 3) return "has " + distinctPoints(n) + ", a polygon needs at least 3";
  // Relative to the first vertex: at 1e9 m the products of the area and the
  // crossing tests would otherwise lose every digit that matters.
  std::vector<Point2> local;
  local.reserve(n);
  double extent = 0.0;
  for (const Point2& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return "a coordinate is not finite";
    local.push_back({p.x - points[0].x, p.y - points[0].y});
    extent = std::max({extent, std::abs(local.back().x), std::abs(local.back().y)});
  }
  // Readers drop repeats before they get here (dropRepeatedVertices): one
  // left is a caller that did not, and the shape has a zero-length edge.
  for (std::size_t i = 0; i < n; ++i)
    if (local[i] == local[(i + 1) % n]) return "repeats vertex " + std::to_string(i + 1) + " (a zero-length edge)";
  // Crossing first: a symmetric bow-tie's two lobes cancel to zero area too.
  if (!isSimplePolygon(local)) return "is self-intersecting";
  // Collinear points give an area of rounding noise, not exactly 0.
  if (std::abs(signedArea(local)) <= 1e-12 * extent * extent) return "has zero area";
  return "";
}

void validateProblem(const PlanProblem& p, const std::string& source) {
  auto fail = [&source](const std::string& what) { return InputError(source + ": " + what); };
  try {
    p.car.validate();
  } catch (const std::invalid_argument& e) {
    throw fail(e.what());
  }
  if (!finitePose(p.start))
    throw fail("start (" + shortestNumber(p.start.x) + ", " + shortestNumber(p.start.y) + ", " +
               shortestNumber(p.start.theta) + ") is not finite");
  if (!finitePose(p.goal))
    throw fail("goal (" + shortestNumber(p.goal.x) + ", " + shortestNumber(p.goal.y) + ", " +
               shortestNumber(p.goal.theta) + ") is not finite");
  // Obstacles before the bounds: default bounds are grown around the
  // obstacles, and an infinite vertex would show as "non-finite bounds".
  for (std::size_t i = 0; i < p.world.obstacles.size(); ++i) {
    const Obstacle& o = p.world.obstacles[i];
    if (const std::string d = obstacleDefect(o); !d.empty()) throw fail(obstacleName(o, i) + ": " + d);
  }
  for (std::size_t i = 0; i < p.lazy_obstacles.size(); ++i)
    if (const std::string d = obstacleDefect(p.lazy_obstacles[i]); !d.empty())
      throw fail("lazy_obstacles[" + std::to_string(i) + "]: " + d);
  for (std::size_t i = 0; i < p.live_lanes.size(); ++i) {
    try {
      validate(p.live_lanes[i]);
    } catch (const std::invalid_argument& e) {
      throw fail("live_lanes[" + std::to_string(i) + "]: " + e.what());
    }
  }
  const Bounds& b = p.world.bounds;
  if (!std::isfinite(b.min_x) || !std::isfinite(b.min_y) || !std::isfinite(b.max_x) || !std::isfinite(b.max_y))
    throw fail("world.bounds has a non-finite value");
  if (!(b.min_x < b.max_x) || !(b.min_y < b.max_y))
    throw fail("world.bounds is empty: [" + shortestNumber(b.min_x) + ", " + shortestNumber(b.max_x) + "] x [" +
               shortestNumber(b.min_y) + ", " + shortestNumber(b.max_y) + "]");
  // A footprint that pokes out of the bounds is a plan outcome (start or goal
  // in collision); a reference point outside them is a file that contradicts itself.
  for (const auto& [pose, field] : {std::pair{&p.start, "start"}, {&p.goal, "goal"}})
    if (!b.contains({pose->x, pose->y}))
      throw fail(std::string(field) + " (" + shortestNumber(pose->x) + ", " + shortestNumber(pose->y) +
                 ") is outside world.bounds [" + shortestNumber(b.min_x) + ", " + shortestNumber(b.max_x) + "] x [" +
                 shortestNumber(b.min_y) + ", " + shortestNumber(b.max_y) + "]");
}

PlanProblem readProblemFile(const std::string& path, DroppedVertices* dropped) {
  const std::string text = readInputFile(path, "problem file");
  pb::PlanRequest msg;
  FirstErrorCollector errors;
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, &msg))
    throw InputError(path + ":" + (errors.message().empty() ? std::string("1:1: cannot parse") : errors.message()));

  if (!msg.has_start()) throw InputError(path + ": start is missing");
  if (!msg.has_goal()) throw InputError(path + ": goal is missing");
  PlanProblem p;
  try {
    p = fromProto(msg);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  if (p.name.empty()) p.name = std::filesystem::path(path).stem().string();
  return completedProblem(std::move(p), msg.world().has_bounds(), path, dropped);
}

PlanProblem completedProblem(PlanProblem p, bool has_bounds, const std::string& source, DroppedVertices* dropped) {
  if (finitePose(p.start)) p.start.theta = normalizeAngle(p.start.theta);
  if (finitePose(p.goal)) p.goal.theta = normalizeAngle(p.goal.theta);
  if (!has_bounds) p.world.bounds = defaultBounds(p);
  DroppedVertices repeats;
  for (Obstacle& o : p.world.obstacles) {
    // A shape with a non-finite point stays as written, so that the error
    // validateProblem gives numbers the point as the file does.
    const bool finite = std::all_of(o.points.begin(), o.points.end(),
                                    [](const Point2& q) { return std::isfinite(q.x) && std::isfinite(q.y); });
    if (finite)
      repeats.add(dropRepeatedVertices(o.points, o.kind == ObstacleKind::Wall ? Closure::Open : Closure::Closed));
  }
  validateProblem(p, source);
  if (dropped) *dropped = repeats;
  return p;
}

void writeProblemFile(const std::string& path, const PlanProblem& problem) {
  std::string text =
      "# hypark plan request: message hypark.pb.PlanRequest of proto/hypark.proto, protobuf text format.\n"
      "# Units: metres and radians; poses are of the rear-axle midpoint, heading counter-clockwise from +x.\n";
  std::string body;
  if (!google::protobuf::TextFormat::PrintToString(toProto(problem), &body))
    throw InputError("cannot write problem file " + path + ": text format printing failed");
  text += collapseInnermostMessages(body);

  auto fail = [&path](int err) { return InputError("cannot write problem file " + path + ": " + std::strerror(err)); };
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw fail(errno);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      throw fail(err);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw fail(errno);
}

}  // namespace hypark
