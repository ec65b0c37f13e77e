#include "core/path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hypark {

Path::Path(std::vector<Segment> segments) {
  for (const Segment& s : segments) append(s);
}

void Path::append(const Segment& s) {
  if (!(s.length_m >= 0.0)) throw std::invalid_argument("Path::append: segment length must be >= 0");
  if (s.length_m == 0.0) return;
  segments_.push_back(s);
}

void Path::append(const Path& other) {
  for (const Segment& s : other.segments_) append(s);
}

Pose2 Path::start() const { return segments_.empty() ? Pose2{} : segments_.front().start; }
Pose2 Path::end() const { return segments_.empty() ? Pose2{} : segments_.back().end(); }

double Path::length() const {
  double sum = 0.0;
  for (const Segment& s : segments_) sum += s.length_m;
  return sum;
}

std::vector<PathSample> Path::sample(double spacing_m) const {
  if (!(spacing_m > 0.0)) throw std::invalid_argument("Path::sample: spacing must be > 0");
  std::vector<PathSample> out;
  double s0 = 0.0;
  for (const Segment& seg : segments_) {
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length_m / spacing_m)));
    for (int i = 0; i <= n; ++i) {
      const double s = seg.length_m * i / n;
      out.push_back({seg.poseAt(s), seg.gear, seg.curvature, s0 + s});
    }
    s0 += seg.length_m;
  }
  return out;
}

Path pathFrom(const Path& p, double s_m) {
  Path out;
  double s0 = 0.0;
  for (const Segment& seg : p.segments()) {
    const double cut = std::clamp(s_m - s0, 0.0, seg.length_m);
    if (cut < seg.length_m) {
      Segment rest = seg;
      rest.start = seg.poseAt(cut);
      rest.length_m = seg.length_m - cut;
      out.append(rest);
    }
    s0 += seg.length_m;
  }
  return out;
}

Path reversed(const Path& p) {
  std::vector<Segment> segs;
  segs.reserve(p.size());
  for (auto it = p.segments().rbegin(); it != p.segments().rend(); ++it) segs.push_back(reversed(*it));
  return Path(std::move(segs));
}

Path mergeContinuations(const Path& p) {
  std::vector<Segment> out;
  for (const Segment& s : p.segments()) {
    if (!out.empty()) {
      Segment& b = out.back();
      const Pose2 e = b.end();
      if (b.gear == s.gear && b.curvature == s.curvature && std::hypot(e.x - s.start.x, e.y - s.start.y) < 1e-9 &&
          std::abs(normalizeAngle(e.theta - s.start.theta)) < 1e-9) {
        b.length_m += s.length_m;
        continue;
      }
    }
    out.push_back(s);
  }
  return Path(std::move(out));
}

}  // namespace hypark
