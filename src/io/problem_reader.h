#pragma once

#include <string>
#include <vector>

#include "core/polygon.h"
#include "core/pose2.h"
#include "plan/plan_problem.h"

namespace hypark {

/// Reads a plan request in protobuf text format (message hypark.pb.PlanRequest
/// of proto/hypark.proto) and validates it (see validateProblem). Defaults: no
/// `vehicle` → the TPCAP car (CarModel{}); no `world.bounds` → the bounding box
/// of start, goal and all obstacle points grown by 10 m; no `name` → the file
/// stem. Start and goal headings are normalised to (-π, π].
/// Throws InputError "FILE:LINE:COLUMN: ..." for syntax errors and unknown
/// fields, "FILE: ..." naming the field for invalid values.
///
/// Repeated vertices of obstacles are dropped before they are judged
/// (dropRepeatedVertices: closed for POLYGON and CAR, open for WALL) and
/// counted into `dropped` when it is given, for the one line the caller
/// reports per file (droppedVerticesNote); the reader prints nothing.
PlanProblem readProblemFile(const std::string& path, DroppedVertices* dropped = nullptr);

/// What readProblemFile does to a request once it is parsed, for one built
/// in code (the Python module): start and goal headings normalised to
/// (-π, π], the default bounds when `has_bounds` is false, repeated vertices
/// dropped (counted into `dropped` when given), then validateProblem with
/// `source` naming the request in its messages. So a request refused as a
/// file is refused from code too, with the same message after "SOURCE: ".
PlanProblem completedProblem(PlanProblem problem, bool has_bounds, const std::string& source,
                             DroppedVertices* dropped = nullptr);

/// Writes `problem` as a text-format PlanRequest that readProblemFile reads
/// back exactly (doubles are printed with enough digits to round-trip).
/// Throws InputError "cannot write problem file FILE: <reason>".
void writeProblemFile(const std::string& path, const PlanProblem& problem);

/// Checks what the planner relies on and throws InputError "SOURCE: ..."
/// naming the offending field: a valid car (CarModel::validate), finite start
/// and goal, finite non-empty bounds that hold the start and goal positions
/// (their footprints may still leave them: that is a plan outcome), and obstacles that make sense for their
/// kind (Polygon: ≥ 3 points, non-zero area, not self-intersecting; Wall: ≥ 2
/// points and width > 0; Car: exactly 4 points that pass the polygon checks),
/// every coordinate finite. It does not drop repeated vertices: readers do
/// that first, and a problem built in code is judged as it is.
void validateProblem(const PlanProblem& problem, const std::string& source);

/// Why `points` is not a usable closed polygon, or "" when it is: fewer than 3
/// points ("has 2 distinct points, a polygon needs at least 3": readers call
/// it after dropRepeatedVertices), a non-finite coordinate, zero area, a
/// repeated vertex (last to first included) or self-intersection.
/// Checked relative to the first vertex, so a polygon far from the origin
/// (coordinates ~1e9 m) is judged like the same one near 0.
std::string polygonDefect(const std::vector<Point2>& points);

}  // namespace hypark
