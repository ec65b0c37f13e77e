#pragma once

#include <string>

#include "io/log_reader.h"

namespace hypark {

/// One record as JSON (protobuf's canonical JSON mapping with the .proto field
/// names, default values included so every field is visible). `pretty` indents
/// it over several lines; otherwise it is one line, so a log prints as JSON Lines.
std::string recordToJson(const pb::LogRecord& record, bool pretty);

/// A human summary of a log: the header's fields, the number of records of
/// each type, one line per plan (name, status, length, cusps, plan time) and
/// the truncation warning if any. Ends with a newline.
std::string summarizeLog(const LogReadResult& log);

}  // namespace hypark
