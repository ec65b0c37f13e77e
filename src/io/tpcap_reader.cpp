#include "io/tpcap_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <vector>

#include "core/polygon.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/problem_reader.h"

namespace hypark {

namespace {

/// V[1..6] are the two poses, V[7] the obstacle count.
constexpr std::size_t kHeaderCount = 7;
/// The competition grows the start/goal box by this to get the workspace.
constexpr double kBoundsMargin_m = 10.0;

constexpr std::string_view kSpace = " \t\r\n";

std::string_view trim(std::string_view s) {
  const std::size_t b = s.find_first_not_of(kSpace);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kSpace) - b + 1);
}

std::string pos(std::size_t one_based) { return "V[" + std::to_string(one_based) + "]"; }

/// A count for a message: exact when it is an integer a double holds exactly.
std::string count(double v) {
  if (v >= 0.0 && v < 1e15 && v == std::floor(v)) return std::to_string(static_cast<std::uint64_t>(v));
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Splits the line into trimmed tokens; one trailing comma is allowed.
std::vector<std::string_view> tokenize(std::string_view text) {
  std::vector<std::string_view> tokens;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = text.find(',', from);
    tokens.push_back(trim(text.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from)));
    if (comma == std::string_view::npos) break;
    from = comma + 1;
  }
  if (tokens.size() > 1 && tokens.back().empty()) tokens.pop_back();
  return tokens;
}

/// The error for token `i` (0-based): "SRC: V[i+1] 'token' WHY".
InputError badToken(const std::string& src, std::size_t i, std::string_view token, std::string_view why) {
  std::string msg = src;
  msg.append(": ").append(pos(i + 1));
  if (!token.empty()) msg.append(" '").append(token).append("'");
  return InputError(msg.append(" ").append(why));
}

/// Parses every token as a finite double, naming the first bad one.
std::vector<double> parseNumbers(const std::vector<std::string_view>& tokens, const std::string& src) {
  std::vector<double> v;
  v.reserve(tokens.size());
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    const std::string_view token = tokens[i];
    if (token.empty()) throw badToken(src, i, token, "is empty (two commas in a row?)");
    std::string_view t = token;
    // from_chars rejects the '+' that printf-style writers sometimes emit.
    if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') t.remove_prefix(1);
    double x = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), x);
    if (ec == std::errc::result_out_of_range) throw badToken(src, i, token, "is out of the range of a double");
    if (ec != std::errc() || end != t.data() + t.size()) throw badToken(src, i, token, "is not a number");
    if (!std::isfinite(x)) throw badToken(src, i, token, "is not a finite number");
    v.push_back(x);
  }
  return v;
}

/// The error for a bad polygon at 0-based positions [first, end).
InputError badPolygon(const std::string& src, const std::string& id, std::size_t first, std::size_t end,
                      const std::string& defect) {
  return InputError(src + ": " + id + " (V[" + std::to_string(first + 1) + ".." + std::to_string(end) + "]) " + defect);
}

std::string obstacles(std::size_t m) { return std::to_string(m) + (m == 1 ? " obstacle" : " obstacles"); }

bool isCount(double v, double min) { return v >= min && v == std::floor(v); }

/// Names the meaning of coordinate position `one_based` (beyond the counts).
std::string describeCoordinate(std::size_t one_based, std::size_t first_coord, const std::vector<std::size_t>& counts) {
  std::size_t off = one_based - first_coord;  // 0-based among the coordinates
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (off < 2 * counts[i])
      return "obstacle_" + std::to_string(i + 1) + " vertex " + std::to_string(off / 2 + 1) + (off % 2 ? " y" : " x");
    off -= 2 * counts[i];
  }
  return "beyond the last obstacle";
}

}  // namespace

PlanProblem readTpcapFile(const std::string& path, DroppedVertices* dropped) {
  return parseTpcap(readInputFile(path, "TPCAP file"), path, dropped);
}

PlanProblem parseTpcap(std::string_view text, const std::string& src, DroppedVertices* dropped) {
  // Spreadsheet programs on Windows save CSV with a UTF-8 byte order mark.
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  if (trim(text).empty()) throw InputError(src + ": TPCAP file is empty");
  const std::vector<double> v = parseNumbers(tokenize(trim(text)), src);
  const std::size_t n = v.size();
  if (n < kHeaderCount)
    throw InputError(src + ": expected at least " + std::to_string(kHeaderCount) +
                     " numbers (start pose, goal pose, obstacle count), found " + std::to_string(n) + "; " +
                     pos(n + 1) + " is missing");

  const double m_raw = v[kHeaderCount - 1];
  if (!isCount(m_raw, 0.0))
    throw InputError(src + ": " + pos(kHeaderCount) + " (obstacle count) must be a non-negative integer, got " +
                     count(m_raw));
  // Every obstacle needs its vertex count in the file, so more than n is impossible.
  if (m_raw > static_cast<double>(n - kHeaderCount))
    throw InputError(src + ": expected at least " + count(kHeaderCount + m_raw) + " numbers (" + pos(kHeaderCount) +
                     " declares " + count(m_raw) + (m_raw == 1.0 ? " obstacle" : " obstacles") + "), found " +
                     std::to_string(n) + "; " + pos(n + 1) + " (vertex count of obstacle_" +
                     std::to_string(n - kHeaderCount + 1) + ") is missing");
  const auto m = static_cast<std::size_t>(m_raw);

  std::vector<std::size_t> counts(m);
  double expected = static_cast<double>(kHeaderCount + m);
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t at = kHeaderCount + i;  // 0-based index of the count
    const double c = v[at];
    if (!isCount(c, 3.0))
      throw InputError(src + ": " + pos(at + 1) + " (vertex count of obstacle_" + std::to_string(i + 1) +
                       ") must be an integer >= 3, got " + count(c));
    expected += 2.0 * c;
    counts[i] = c > static_cast<double>(n) ? n : static_cast<std::size_t>(c);  // capped: the total is checked next
  }
  const std::size_t first_coord = kHeaderCount + m + 1;  // 1-based position of the first vertex x
  if (expected > static_cast<double>(n))
    throw InputError(src + ": expected " + count(expected) + " numbers for " + obstacles(m) + ", found " +
                     std::to_string(n) + "; " + pos(n + 1) + " (" + describeCoordinate(n + 1, first_coord, counts) +
                     ") is missing");
  if (expected < static_cast<double>(n))
    throw InputError(src + ": expected " + count(expected) + " numbers for " + obstacles(m) + ", found " +
                     std::to_string(n) + "; " + pos(static_cast<std::size_t>(expected) + 1) + " onwards is extra");

  PlanProblem p;
  p.name = std::filesystem::path(src).stem().string();
  p.start = {v[0], v[1], normalizeAngle(v[2])};
  p.goal = {v[3], v[4], normalizeAngle(v[5])};
  p.world.bounds = {std::min(p.start.x, p.goal.x) - kBoundsMargin_m, std::min(p.start.y, p.goal.y) - kBoundsMargin_m,
                    std::max(p.start.x, p.goal.x) + kBoundsMargin_m, std::max(p.start.y, p.goal.y) + kBoundsMargin_m};
  // Far from the origin (|coordinate| ≳ 1e17 m) adding the margin rounds back
  // to the coordinate itself, and the workspace would be a line or a point
  // that every pose lies on the edge of.
  const Bounds& b = p.world.bounds;
  if (!(b.min_x < std::min(p.start.x, p.goal.x) && b.max_x > std::max(p.start.x, p.goal.x) &&
        b.min_y < std::min(p.start.y, p.goal.y) && b.max_y > std::max(p.start.y, p.goal.y)))
    throw InputError(src + ": " + pos(1) + ".." + pos(5) +
                     " (the start and goal positions) are too far from the origin: " + "the " + count(kBoundsMargin_m) +
                     " m workspace margin around them is lost to rounding");
  std::size_t at = first_coord - 1;  // 0-based cursor
  DroppedVertices repeats;
  for (std::size_t i = 0; i < m; ++i) {
    Obstacle o;
    o.kind = ObstacleKind::Polygon;
    o.id = "obstacle_" + std::to_string(i + 1);
    const std::size_t first = at;
    for (std::size_t k = 0; k < counts[i]; ++k, at += 2) o.points.push_back({v[at], v[at + 1]});
    repeats.add(dropRepeatedVertices(o.points, Closure::Closed));
    if (const std::string d = polygonDefect(o.points); !d.empty()) throw badPolygon(src, o.id, first, at, d);
    p.world.obstacles.push_back(std::move(o));
  }
  if (dropped) *dropped = repeats;
  return p;
}

std::vector<std::pair<int, std::string>> tpcapCaseFiles(const std::string& dir) {
  std::vector<std::pair<int, std::string>> cases;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= 8 || name.rfind("Case", 0) != 0 || it->path().extension() != ".csv") continue;
    const std::string n = name.substr(4, name.size() - 8);
    if (n.size() > 9 || n.find_first_not_of("0123456789") != std::string::npos) continue;
    cases.emplace_back(std::stoi(n), it->path().string());
  }
  if (ec) throw InputError(dir + ": cannot list the folder (" + ec.message() + ")");
  if (cases.empty()) throw InputError(dir + ": no TPCAP case (CaseN.csv) in this folder");
  std::sort(cases.begin(), cases.end());
  return cases;
}

}  // namespace hypark
