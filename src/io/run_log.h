#pragma once

#include <string>

#include "io/log_reader.h"
#include "scenario/run_record.h"

namespace hypark {

/// Reads a log (see readLog for what is an error) and converts its records.
/// Throws InputError "FILE: record N (KIND): ..." for a record whose values
/// have no meaning (an unknown status, an unspecified gear in a path, ...).
RunRecord readRunLog(const std::string& path);

/// The conversion step of readRunLog, for records already read (`source`
/// stands for the file name in messages).
RunRecord toRunRecord(const LogReadResult& raw, const std::string& source);

}  // namespace hypark
