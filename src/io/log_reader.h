#pragma once

#include <string>
#include <vector>

#include "proto/hypark.pb.h"

namespace hypark {

/// Everything readable in a log.
struct LogReadResult {
  /// Every complete record in file order; the first is a header.
  std::vector<hypark::pb::LogRecord> records;
  /// The byte offset of each record (of its size prefix), as errors name them.
  std::vector<std::size_t> record_offsets;
  /// The file ends inside its last record (a writer killed mid-record); that
  /// record is dropped and `warning` says where.
  bool truncated_tail{false};
  /// One line naming the file and the byte offset, empty when there is nothing to warn about.
  std::string warning;
};

/// Records larger than this are taken for corruption rather than allocated.
inline constexpr std::size_t kMaxLogRecordBytes = 64u << 20;

/// Reads a log written by LogWriter, in version-2 framing (log_framing.h:
/// every record checked against its CRC-32s) or version 1 (protobuf's
/// delimited stream, no checksum). Throws InputError "FILE: ..." when the
/// file is missing, unreadable or empty, holds no complete record, does not
/// start with a header, has a record whose CRC-32 does not match, whose size
/// is absurd (> 64 MiB) or whose bytes do not parse ("FILE: corrupt record at
/// byte N (why)", N = offset of the record's size prefix), or was written by
/// a newer log format ("FILE: log format version V is newer than this hypark
/// supports (2)"). A truncated last record is not an error (see LogReadResult).
LogReadResult readLog(const std::string& path);

/// readLog for log bytes already in memory (what readLog does after reading the
/// file); `source` stands for the file name in messages.
LogReadResult parseLog(const std::string& data, const std::string& source);

}  // namespace hypark
