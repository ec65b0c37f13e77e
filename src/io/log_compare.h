#pragma once

#include <string>

namespace hypark {

/// What comparing two logs of one run found.
struct LogComparison {
  /// "" when every record is the same, to the bit; otherwise one line:
  /// "record N (KIND[, car ID]): FIELD: the log has A, the replay B", or
  /// which log ends first.
  std::string first_difference;
  int records_compared{0};  ///< records after the header compared equal
};

/// Compares two logs of one run (a logged run and the same run done again)
/// record by record after the header, leaving out what is wall clock:
/// plan_ms and the phase timings of every plan, and the outcome's plan_ms.
/// Throws InputError as readLog does.
LogComparison compareRunLogs(const std::string& logged_path, const std::string& replayed_path);

}  // namespace hypark
