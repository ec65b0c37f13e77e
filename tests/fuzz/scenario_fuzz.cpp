// libFuzzer target: the scenario reader (`hypark run SCENARIO`) on arbitrary
// text, and the round trip through the text a log keeps of the scenario.

#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/expect_input_error.h"
#include "io/scenario_reader.h"

namespace {
// A folder that does not exist: relative paths resolve into it and the
// reader must not need the files to be there.
constexpr const char* kSource = "/nonexistent/fuzz/scenario.pbtxt";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hypark;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expectOnlyInputError([&] {
    const ScenarioSpec spec = parseScenario(text, kSource);
    // A log stores scenarioText(spec) and replay reads it back: that text must
    // be accepted and describe the same scenario.
    const std::string kept = scenarioText(spec);
    ScenarioSpec again;
    try {
      again = parseScenario(kept, kSource);
    } catch (const InputError& e) {
      fuzz::violated(std::string("the scenario text a log keeps is refused: ") + e.what() + "\n" + kept);
    }
    if (scenarioText(again) != kept)
      fuzz::violated("the scenario text a log keeps reads back differently:\n" + kept + "---\n" + scenarioText(again));
  });
  return 0;
}
