// libFuzzer target: the batch spec reader (`hypark batch SPEC`) on arbitrary
// text.

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "fuzz/expect_input_error.h"
#include "io/batch_spec_reader.h"

namespace {
constexpr const char* kSource = "/fuzz/batch.pbtxt";

// A few files in memory instead of the disk: on the real file system an
// absolute glob such as "/*/*/*/*/*/*" lists the whole machine and times the
// fuzzer out. fnmatch keeps glob(3)'s rules (a * does not cross a /).
const std::vector<std::string>& knownFiles() {
  static const std::vector<std::string> files{"/fuzz/a/scenario.pbtxt", "/fuzz/b/scenario.pbtxt", "/fuzz/lot.pbtxt",
                                              "/other/x.pbtxt"};
  return files;
}

hypark::ScenarioFileLookup inMemoryLookup() {
  return {[](const std::string& pattern) {
            std::vector<std::string> out;
            for (const auto& f : knownFiles())
              if (::fnmatch(pattern.c_str(), f.c_str(), FNM_PATHNAME | FNM_PERIOD) == 0) out.push_back(f);
            return out;
          },
          [](const std::string& path) {
            const auto& f = knownFiles();
            return std::find(f.begin(), f.end(), path) != f.end() || path == "/fuzz" || path == "/fuzz/a" ||
                   path == "/fuzz/b" || path == "/other" || path == "/";
          }};
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hypark;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expectOnlyInputError([&] {
    const BatchSpec spec = parseBatchSpec(text, kSource, inMemoryLookup());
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
