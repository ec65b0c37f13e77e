#include "io/log_reader.h"

#include <google/protobuf/stubs/logging.h>

#include <cstdint>

#include "io/input_error.h"
#include "io/input_file.h"
#include "io/log_writer.h"

namespace hypark {

namespace {

/// Outcome of decoding the size prefix at some offset.
enum class Varint { Ok, Truncated, Corrupt };

/// Decodes a size varint (at most 5 bytes, as written for a uint32) at `at`.
Varint decodeSize(const std::string& data, std::size_t at, std::uint64_t* value, std::size_t* used) {
  std::uint64_t v = 0;
  for (std::size_t k = 0; k < 5; ++k) {
    if (at + k >= data.size()) return Varint::Truncated;
    const auto b = static_cast<unsigned char>(data[at + k]);
    v |= static_cast<std::uint64_t>(b & 0x7F) << (7 * k);
    if ((b & 0x80) == 0) {
      *value = v;
      *used = k + 1;
      return Varint::Ok;
    }
  }
  return Varint::Corrupt;
}

}  // namespace

LogReadResult readLog(const std::string& path) {
  // Logs are a few MB at most; reading them whole keeps offsets simple.
  return parseLog(readInputFile(path, "log"), path);
}

LogReadResult parseLog(const std::string& data, const std::string& path) {
  if (data.empty()) throw InputError(path + ": log is empty");
  auto corrupt = [&path](std::size_t at, const std::string& why) {
    return InputError(path + ": corrupt record at byte " + std::to_string(at) + " (" + why + ")");
  };

  LogReadResult out;
  std::size_t at = 0;
  while (at < data.size()) {
    std::uint64_t size = 0;
    std::size_t used = 0;
    const Varint v = decodeSize(data, at, &size, &used);
    if (v == Varint::Corrupt) throw corrupt(at, "size prefix longer than 5 bytes");
    if (v == Varint::Ok && size > kMaxLogRecordBytes)
      throw corrupt(at, "size " + std::to_string(size) + " exceeds " + std::to_string(kMaxLogRecordBytes) + " bytes");
    if (v == Varint::Truncated || at + used + size > data.size()) {
      if (out.records.empty())
        throw InputError(path + ": no complete record (the file ends at byte " + std::to_string(data.size()) +
                         " inside the first one)");
      out.truncated_tail = true;
      out.warning = path + ": last record at byte " + std::to_string(at) + " is truncated (file ends at byte " +
                    std::to_string(data.size()) + " inside its " + (v == Varint::Truncated ? "size" : "data") +
                    "); it was skipped";
      break;
    }
    pb::LogRecord rec;
    bool parsed = false;
    {
      // protobuf would also log its own line about bad UTF-8 to stderr; the
      // InputError below already says what is wrong and where.
      google::protobuf::LogSilencer quiet;
      parsed = rec.ParseFromArray(data.data() + at + used, static_cast<int>(size));
    }
    if (!parsed) throw corrupt(at, "bytes do not parse as a LogRecord");
    // A valid record holds exactly one of header, world, plan.
    if (rec.record_case() == pb::LogRecord::RECORD_NOT_SET) throw corrupt(at, "no header, world or plan");
    if (out.records.empty() && !rec.has_header())
      throw InputError(path + ": not a hypark log (the first record is not a header)");
    // Checked on every header: logs of several runs may be concatenated.
    if (rec.has_header() && rec.header().format_version() > kLogFormatVersion)
      throw InputError(path + ": log format version " + std::to_string(rec.header().format_version()) +
                       " is newer than this hypark supports (" + std::to_string(kLogFormatVersion) + ")");
    out.records.push_back(std::move(rec));
    at += used + size;
  }
  return out;
}

}  // namespace hypark
