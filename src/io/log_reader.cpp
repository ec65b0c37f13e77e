#include "io/log_reader.h"

#include <google/protobuf/stubs/logging.h>

#include <cstdint>
#include <cstdio>
#include <string_view>

#include "io/input_error.h"
#include "io/input_file.h"
#include "io/log_framing.h"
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

namespace {

std::string hex32(std::uint32_t v) {
  char buf[11];
  std::snprintf(buf, sizeof buf, "0x%08x", v);
  return buf;
}

}  // namespace

LogReadResult parseLog(const std::string& data, const std::string& path) {
  if (data.empty()) throw InputError(path + ": log is empty");
  auto corrupt = [&path](std::size_t at, const std::string& why) {
    return InputError(path + ": corrupt record at byte " + std::to_string(at) + " (" + why + ")");
  };
  auto newer = [&path](std::uint32_t version) {
    return InputError(path + ": log format version " + std::to_string(version) +
                      " is newer than this hypark supports (" + std::to_string(kLogFormatVersion) + ")");
  };

  LogReadResult out;
  std::uint32_t framing = 1;  // until a magic says otherwise: version-1 logs have none
  bool after_magic = false;   // the next record must be the header of a new run
  std::size_t at = 0;
  // A record cut off by the end of the file: a warning unless it is the first.
  auto truncated = [&](std::size_t record_at, const char* inside) {
    if (out.records.empty())
      throw InputError(path + ": no complete record (the file ends at byte " + std::to_string(data.size()) +
                       " inside the first one)");
    out.truncated_tail = true;
    out.warning = path + ": last record at byte " + std::to_string(record_at) + " is truncated (file ends at byte " +
                  std::to_string(data.size()) + " inside its " + inside + "); it was skipped";
  };
  const std::string_view bytes(data);
  while (at < data.size()) {
    // Each run of a version-2 log (also one appended to another log) starts with the magic.
    const std::string_view rest = bytes.substr(at);
    if (rest.size() < kLogMagicV2.size() && kLogMagicV2.substr(0, rest.size()) == rest) {
      truncated(at, "magic");
      break;
    }
    if (rest.substr(0, kLogMagicStem.size()) == kLogMagicStem) {
      const char digit = rest[kLogMagicStem.size()];
      if (digit > '2' && digit <= '9') throw newer(static_cast<std::uint32_t>(digit - '0'));
      if (digit != '2') throw corrupt(at, "unknown magic \"" + std::string(rest.substr(0, kLogMagicV2.size())) + "\"");
      framing = 2;
      after_magic = true;
      at += kLogMagicV2.size();
      continue;
    }
    std::uint64_t size = 0;
    std::size_t used = 0;
    const Varint v = decodeSize(data, at, &size, &used);
    if (v == Varint::Corrupt) throw corrupt(at, "size prefix longer than 5 bytes");
    if (v == Varint::Truncated) {
      truncated(at, "size");
      break;
    }
    std::size_t body = at + used;  // where the record's bytes start
    if (framing == 2) {
      if (body + kCrcBytes > data.size()) {
        truncated(at, "size");
        break;
      }
      const std::uint32_t stored = readCrc(bytes, body), computed = crc32Of(bytes.substr(at, used));
      if (stored != computed)
        throw corrupt(at, "the CRC-32 of its size is " + hex32(computed) + ", the log has " + hex32(stored));
      body += kCrcBytes;
    }
    if (size > kMaxLogRecordBytes)
      throw corrupt(at, "size " + std::to_string(size) + " exceeds " + std::to_string(kMaxLogRecordBytes) + " bytes");
    const std::size_t end = body + size + (framing == 2 ? kCrcBytes : 0);
    if (end > data.size()) {
      truncated(at, "data");
      break;
    }
    if (framing == 2) {
      const std::uint32_t stored = readCrc(bytes, body + size), computed = crc32Of(bytes.substr(body, size));
      if (stored != computed)
        throw corrupt(at, "the CRC-32 of its " + std::to_string(size) + " bytes is " + hex32(computed) +
                              ", the log has " + hex32(stored));
    }
    pb::LogRecord rec;
    bool parsed = false;
    {
      // protobuf would also log its own line about bad UTF-8 to stderr; the
      // InputError below already says what is wrong and where.
      google::protobuf::LogSilencer quiet;
      parsed = rec.ParseFromArray(data.data() + body, static_cast<int>(size));
    }
    if (!parsed) throw corrupt(at, "bytes do not parse as a LogRecord");
    if (rec.record_case() == pb::LogRecord::RECORD_NOT_SET) throw corrupt(at, "no record kind set");
    if (out.records.empty() && !rec.has_header())
      throw InputError(path + ": not a hypark log (the first record is not a header)");
    if (after_magic && !rec.has_header()) throw corrupt(at, "the record after the magic is not a header");
    // Checked on every header: logs of several runs may be concatenated.
    if (rec.has_header()) {
      const std::uint32_t version = rec.header().format_version();
      if (version > kLogFormatVersion) throw newer(version);
      if ((framing == 2) != (version >= 2))
        throw corrupt(at, "a format version " + std::to_string(version) + " header in version " +
                              std::to_string(framing) + " framing");
    }
    after_magic = false;
    out.records.push_back(std::move(rec));
    out.record_offsets.push_back(at);
    at = end;
  }
  // A magic and nothing after it.
  if (out.records.empty())
    throw InputError(path + ": no complete record (the file ends at byte " + std::to_string(data.size()) +
                     " before the first one)");
  return out;
}

}  // namespace hypark
