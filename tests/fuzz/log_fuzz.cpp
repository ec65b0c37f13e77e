// libFuzzer target: the log reader (what `hypark inspect`, `replay` and
// `render` do with a log file) on arbitrary bytes.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/expect_input_error.h"
#include "io/log_json.h"
#include "io/log_reader.h"
#include "io/run_log.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hypark;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  fuzz::expectOnlyInputError([&] {
    const LogReadResult log = parseLog(bytes, "fuzz.log");
    // readLog promises these for every log it accepts.
    if (log.records.empty()) fuzz::violated("an accepted log has no record");
    if (!log.records.front().has_header()) fuzz::violated("an accepted log does not start with a header");
    if (log.truncated_tail == log.warning.empty()) fuzz::violated("truncated_tail and warning disagree");
    // inspect and inspect --json
    (void)summarizeLog(log);
    for (const auto& record : log.records) (void)recordToJson(record, false);
    // replay and render
    (void)toRunRecord(log, "fuzz.log");
  });
  return 0;
}
