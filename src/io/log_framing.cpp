#include "io/log_framing.h"

#include <google/protobuf/io/coded_stream.h>
#include <zlib.h>

namespace hypark {

namespace {

void appendCrc(std::string& out, std::uint32_t crc) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((crc >> (8 * k)) & 0xFF));
}

}  // namespace

std::uint32_t crc32Of(std::string_view bytes) {
  // zlib's length is a uInt: records are capped far below 4 GiB (kMaxLogRecordBytes).
  const uLong start = ::crc32(0L, Z_NULL, 0);
  return static_cast<std::uint32_t>(
      ::crc32(start, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(bytes.size())));
}

std::string frameRecordV2(std::string_view record_bytes) {
  const auto size = static_cast<std::uint32_t>(record_bytes.size());
  std::string prefix(google::protobuf::io::CodedOutputStream::VarintSize32(size), '\0');
  google::protobuf::io::CodedOutputStream::WriteVarint32ToArray(size, reinterpret_cast<std::uint8_t*>(prefix.data()));
  std::string out;
  out.reserve(prefix.size() + record_bytes.size() + 2 * kCrcBytes);
  out += prefix;
  appendCrc(out, crc32Of(prefix));
  out += record_bytes;
  appendCrc(out, crc32Of(record_bytes));
  return out;
}

std::uint32_t readCrc(std::string_view data, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k)
    v |= static_cast<std::uint32_t>(static_cast<unsigned char>(data[at + k])) << (8 * k);
  return v;
}

}  // namespace hypark
