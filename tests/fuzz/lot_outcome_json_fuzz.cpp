// libFuzzer target: the whole-lot outcome line a batch reads from each
// whole-lot run (`hypark run --json`), on arbitrary text.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "fuzz/expect_input_error.h"
#include "io/lot_outcome_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hypark;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const bool lot_line = isLotOutcomeJson(text);  // never throws
  std::optional<LotOutcome> lot;
  fuzz::expectOnlyInputError([&] { lot = parseLotOutcomeJson(text); });
  if (!lot) return 0;
  // What the batch row relies on, as parseLotOutcomeJson documents it.
  if (!lot_line) fuzz::violated("an accepted lot line is not a lot line to isLotOutcomeJson");
  // Written again, it reads back: the counts, the status and the cars the same.
  LotOutcome again;
  try {
    again = parseLotOutcomeJson(lotOutcomeJsonLine(*lot, "fuzz", 1));
  } catch (const InputError& e) {
    fuzz::violated(std::string("an accepted lot line, written again, is refused: ") + e.what());
  }
  if (again.status != lot->status || again.maneuvers_done != lot->maneuvers_done ||
      again.maneuvers_failed != lot->maneuvers_failed || again.refused != lot->refused ||
      again.max_queue != lot->max_queue || again.deadlocks != lot->deadlocks ||
      again.collisions_hypark != lot->collisions_hypark || again.collisions_sumo != lot->collisions_sumo ||
      again.sumo_lane_overlaps != lot->sumo_lane_overlaps || again.maneuvers.size() != lot->maneuvers.size())
    fuzz::violated("an accepted lot line does not read back the same after writing it again");
  for (std::size_t i = 0; i < lot->maneuvers.size(); ++i)
    if (again.maneuvers[i].vehicle != lot->maneuvers[i].vehicle || again.maneuvers[i].kind != lot->maneuvers[i].kind)
      fuzz::violated("a maneuver's car or kind changed when written again");
  return 0;
}
