#pragma once

#include <cstddef>
#include <string>

namespace hypark::test {

/// Waits, polling every 50 ms for at most `timeout_s`, until the batch
/// results file `csv` holds at least `rows` rows (a file whose header is not
/// written yet counts as none). How the signal tests catch a batch mid-way.
void waitForBatchRows(const std::string& csv, std::size_t rows, double timeout_s);

}  // namespace hypark::test
