#pragma once

#include <map>
#include <string>

#include "core/path.h"

namespace hypark::bench {

/// A planner's shortest checked path on a problem, for the pictures.
struct BestPath {
  std::string caption;  ///< "10.17 m, 2 cusps (seed 2)"
  Path path;
};

/// Problem name → planner id → its best path.
using BestPaths = std::map<std::string, std::map<std::string, BestPath>>;

/// best_paths.tsv: one line per problem and planner, "problem<TAB>planner<TAB>
/// caption<TAB>segments", each segment as 6 numbers (start x y θ, length,
/// curvature, gear ±1) printed to round-trip exactly, so that `bench_ompl
/// --reuse` draws the same pictures without running again.
void writeBestPaths(const std::string& file, const BestPaths& best);
/// Throws std::runtime_error "FILE:LINE: ..." for a broken line.
BestPaths readBestPaths(const std::string& file);

}  // namespace hypark::bench
