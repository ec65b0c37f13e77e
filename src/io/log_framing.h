#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace hypark {

/// The bytes around the LogRecords of a log file (README "The log / Framing").
///
/// Version 1: each record is its size as a varint, then the record's bytes
/// (protobuf's delimited stream). Version 2 starts each run with the eight
/// bytes "HYPKLOG2", then each record is
///
///   size varint | CRC-32 of the size bytes | record bytes | CRC-32 of the record bytes
///
/// with both CRCs (zlib's crc32) as 4 bytes, little-endian. The size has its
/// own check so that a damaged size is corruption, not a record that seems to
/// run past the end of the file (which a reader takes for a cut-off tail).
inline constexpr std::string_view kLogMagicStem = "HYPKLOG";
/// The magic of a version-2 run: kLogMagicStem and the version's digit.
inline constexpr std::string_view kLogMagicV2 = "HYPKLOG2";
/// Sizes are uint32 varints: at most 5 bytes.
inline constexpr std::size_t kMaxSizePrefixBytes = 5;
inline constexpr std::size_t kCrcBytes = 4;

/// zlib's CRC-32 of `bytes`.
std::uint32_t crc32Of(std::string_view bytes);

/// One record in version-2 framing: size, its CRC, the bytes, their CRC.
std::string frameRecordV2(std::string_view record_bytes);

/// The 4 little-endian bytes at `at` (the caller checks there are 4).
std::uint32_t readCrc(std::string_view data, std::size_t at);

}  // namespace hypark
