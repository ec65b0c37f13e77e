#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/polygon.h"
#include "plan/plan_problem.h"

namespace hypark {

/// Reads a TPCAP benchmark case (CaseN.csv: one line of comma-separated
/// numbers, see shared/benchmarks/tpcap/README.md). Throws InputError naming
/// the file when it is missing, unreadable or malformed (see parseTpcap).
/// `dropped`, when given, receives the repeated vertices dropped (see parseTpcap).
PlanProblem readTpcapFile(const std::string& path, DroppedVertices* dropped = nullptr);

/// The TPCAP cases in folder `dir`: every CaseN.csv as (N, path), in the
/// order of N. Throws InputError naming the folder when it cannot be read
/// or holds no case.
std::vector<std::pair<int, std::string>> tpcapCaseFiles(const std::string& dir);

/// Parses the text of a TPCAP case. `source_name` names the input in error
/// messages, and its file stem becomes the problem name ("dir/Case1.csv" →
/// "Case1").
///
/// The result: start and goal with θ normalised to (-π, π]; the competition's
/// bounds [min(x0,xf)−10, max(x0,xf)+10] × [min(y0,yf)−10, max(y0,yf)+10];
/// obstacles of kind Polygon with ids "obstacle_1", "obstacle_2", ...; the
/// TPCAP car (CarModel{}).
///
/// Throws InputError "SOURCE: ..." giving the 1-based position V[n] for an
/// empty input, a token that is not a number, NaN or infinity, an obstacle
/// count that is not a non-negative integer, a vertex count that is not an
/// integer ≥ 3, too few or too many numbers for the declared counts, and
/// polygons with fewer than 3 distinct vertices, of zero area or that
/// intersect themselves. Whitespace around numbers, a trailing newline, one
/// trailing comma and a UTF-8 byte order mark are accepted.
///
/// Repeated vertices are not defects: real files repeat a vertex, or the first
/// one at the end to close the ring. They are dropped (dropRepeatedVertices)
/// and counted into `dropped` when it is given, so that the caller can say
/// once per file what was cleaned (droppedVerticesNote); the parser prints nothing.
PlanProblem parseTpcap(std::string_view text, const std::string& source_name, DroppedVertices* dropped = nullptr);

}  // namespace hypark
