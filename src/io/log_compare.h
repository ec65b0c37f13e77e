#pragma once

#include <string>

namespace hypark {

/// The first difference between two logs of one run (a logged run and the
/// same run done again), record by record after the header, leaving out what
/// is wall clock: plan_ms and the phase timings of every plan, and the
/// outcome's plan_ms. "" when every record is the same, to the bit.
/// Otherwise one line: "record N (KIND[, car ID]): FIELD: the log has A, the
/// replay B", or which log ends first. Throws InputError as readLog does.
std::string firstRecordDifference(const std::string& logged_path, const std::string& replayed_path);

/// The number of records after the header in a log (what a full match compared).
int recordsAfterHeader(const std::string& path);

}  // namespace hypark
