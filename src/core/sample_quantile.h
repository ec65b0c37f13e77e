#pragma once

#include <vector>

namespace hypark {

/// The q-quantile of `values` (0 ≤ q ≤ 1) by linear interpolation between
/// closest ranks of the sorted values; NaN when there are none. The one
/// definition behind the medians and quartiles of the benchmarks and the
/// batch report's plots.
double sampleQuantile(std::vector<double> values, double q);

}  // namespace hypark
