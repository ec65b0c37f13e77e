#pragma once

#include <vector>

#include "core/segment.h"

namespace hypark {

/// A pose on a path together with the gear driven there and the arc length
/// from the path start.
struct PathSample {
  Pose2 pose;
  Gear gear{Gear::Forward};
  double curvature{0.0};
  double s_m{0.0};
};

/// A car path: a sequence of segments, each starting where the previous ends.
class Path {
 public:
  Path() = default;
  explicit Path(std::vector<Segment> segments);

  const std::vector<Segment>& segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }
  std::size_t size() const { return segments_.size(); }

  /// Appends a segment (zero-length segments are dropped).
  void append(const Segment& s);
  /// Appends all segments of `other`.
  void append(const Path& other);

  Pose2 start() const;
  Pose2 end() const;
  double length() const;

  /// Poses every `spacing_m` or closer along every segment, including each
  /// segment's two end poses, so no sample interval spans a joint.
  std::vector<PathSample> sample(double spacing_m) const;

 private:
  std::vector<Segment> segments_;
};

/// The rest of `p` after driving `s_m` along it: the segment that holds s_m is
/// cut there (s_m is clamped to [0, length]; at the end the result is empty).
/// Used to re-time what is left of a maneuver after the car had to stop.
Path pathFrom(const Path& p, double s_m);

/// The path driven backwards: reversed order, each segment reversed.
Path reversed(const Path& p);

/// The same path with every segment that merely continues its predecessor
/// (same gear and curvature, starting where it ends, to 1e-9) folded into it:
/// pieces cut from one segment become that segment again.
Path mergeContinuations(const Path& p);

}  // namespace hypark
