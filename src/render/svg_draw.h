#pragma once

#include <array>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "collision/obstacle.h"
#include "core/car_model.h"
#include "core/path.h"

/// Drawing pieces shared by the SVG pictures (a planned maneuver, a run):
/// the world-to-picture mapping and the elements both pictures draw alike.
/// Each helper appends SVG text to a stream the caller has set to fixed
/// notation with 3 decimals; coordinates are written with 2.
namespace hypark::svg {

inline constexpr std::array<const char*, 8> kInputColours{"#8e44ad", "#16a085", "#c0392b", "#2c3e50",
                                                          "#d35400", "#27ae60", "#7f8c8d", "#f39c12"};
inline constexpr const char* kForward = "#1f6fd1";
inline constexpr const char* kReverse = "#f08c00";

/// Maps world metres to picture pixels: x to the right, y up (SVG's y grows
/// downwards, so it is flipped), `b`'s top-left corner at the origin.
class Canvas {
 public:
  Canvas(const Bounds& b, double ppm) : b_(b), ppm_(ppm) {}
  double x(double wx) const { return (wx - b_.min_x) * ppm_; }
  double y(double wy) const { return (b_.max_y - wy) * ppm_; }
  double width() const { return b_.width() * ppm_; }
  double height() const { return b_.height() * ppm_; }
  double pixelsPerMetre() const { return ppm_; }
  /// "x,y x,y ..." for a points attribute.
  std::string points(const std::vector<Point2>& pts) const;

 private:
  Bounds b_;
  double ppm_;
};

/// `text` with XML's special characters escaped, for text and attribute values.
std::string escape(std::string_view text);

/// The car's footprint at `pose` as a polygon's points.
std::vector<Point2> outline(const CarModel& car, const Pose2& pose);

/// `b` grown so that every corner of the car's footprint at each pose lies at
/// least 1 m inside it; a degenerate `b` starts from the first pose.
Bounds fitFootprints(Bounds b, const CarModel& car, const std::vector<Pose2>& poses);

/// `<svg>` opening tag sized to the canvas, and a white background.
void openSvg(std::ostringstream& o, const Canvas& cv);

/// The bounds as a dashed rectangle, then the obstacles (walls as thick
/// lines, cars light blue, other polygons grey), each titled with its id.
void drawWorld(std::ostringstream& o, const Canvas& cv, const WorldSpec& world);

/// Samples `from`..`to` (inclusive, clipped to the end) as one polyline.
void drawPolyline(std::ostringstream& o, const Canvas& cv, const std::vector<PathSample>& samples, std::size_t from,
                  std::size_t to, const char* colour, double width_px, double opacity);

/// The hybridization inputs, thin, one colour each.
void drawInputPaths(std::ostringstream& o, const Canvas& cv, const std::vector<Path>& inputs);

/// The path as one polyline per run of equal gear, so the colour says the
/// gear (forward blue, reverse orange).
void drawGearPath(std::ostringstream& o, const Canvas& cv, const Path& path, double width_px);

/// A circle at every gear change of the path.
void drawCusps(std::ostringstream& o, const Canvas& cv, const Path& path);

/// Start (green) and goal (red) footprints.
void drawStartGoal(std::ostringstream& o, const Canvas& cv, const CarModel& car, const Pose2& start, const Pose2& goal);

/// The legend's key of the gear colours and the cusp mark, on the text line
/// whose baseline is at `y` (pixels), starting at `x`.
void drawGearKey(std::ostringstream& o, double x, double y);

}  // namespace hypark::svg
