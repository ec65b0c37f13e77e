// libFuzzer target: the batch spec reader (`hypark batch SPEC`) on arbitrary
// text.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "fuzz/expect_input_error.h"
#include "io/batch_spec_reader.h"

namespace {
// A folder that does not exist, so relative scenario entries and globs find
// nothing (absolute ones still look at the real file system).
constexpr const char* kSource = "/nonexistent/fuzz/batch.pbtxt";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hypark;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expectOnlyInputError([&] {
    const BatchSpec spec = parseBatchSpec(text, kSource);
    // What the batch runner relies on, as readBatchSpec documents it.
    if (spec.scenarios.empty() && spec.families.empty()) fuzz::violated("an accepted spec has nothing to run");
    if (spec.jobs < 1) fuzz::violated("an accepted spec has jobs < 1");
    if (!(std::isfinite(spec.time_limit_s) && spec.time_limit_s > 0)) fuzz::violated("time_limit_s is not > 0");
    std::set<std::string> names;
    for (const auto& c : spec.configs) {
      if (c.name.empty()) fuzz::violated("an accepted config has no name");
      if (!names.insert(c.name).second) fuzz::violated("two accepted configs share a name");
    }
    for (const auto& f : spec.families) {
      if (f.name.empty()) fuzz::violated("an accepted family has no name");
      for (const std::vector<double>* values : {&f.arrivals_per_hour, &f.simulated_s, &f.mean_stay_s})
        for (const double v : *values)
          if (!std::isfinite(v)) fuzz::violated("an accepted family has a whole-lot value that is not finite");
    }
  });
  return 0;
}
