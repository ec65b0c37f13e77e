// libFuzzer target: the TPCAP case reader (`hypark plan --tpcap`) on
// arbitrary text.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/expect_input_error.h"
#include "io/problem_reader.h"
#include "io/tpcap_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hypark;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzz::expectOnlyInputError([&] {
    const PlanProblem problem = parseTpcap(text, "fuzz/Case.csv");
    // What the reader accepts goes to the planner: it must pass the same
    // checks as a plan request (finite poses and bounds, usable polygons).
    try {
      validateProblem(problem, "fuzz/Case.csv");
    } catch (const InputError& e) {
      fuzz::violated(std::string("parseTpcap accepted a problem that validateProblem refuses: ") + e.what());
    }
  });
  return 0;
}
