// Writes a generated parking-lot scenario folder for `hypark run`:
//
//   generate_lot --layout perpendicular --rows 2 --spaces-per-row 10 --occupancy 0.7 --seed 3 /tmp/lot
//   hypark run /tmp/lot
//   generate_lot --maneuver whole_lot --spaces-per-row 20 --occupancy 0.5 --arrivals-per-hour 120 /tmp/whole
//
// The folder gets lot.{nod,edg,net,add,rou}.xml, lot.netccfg, lot.sumocfg,
// scenario.pbtxt and family.txt (see src/generate/lot_generator.h). Exit 1 with a
// one-line error on stderr for a bad parameter, folder or netconvert failure.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "generate/lot_generator.h"

int main(int argc, char** argv) {
  CLI::App app{"Generates a parking-lot scenario folder (SUMO files + scenario.pbtxt) for `hypark run`"};
  hypark::LotFamilyParams p;
  std::string out_dir;
  app.add_option("--layout", p.layout, "perpendicular, angled (45 degrees) or parallel (roadside lots)")
      ->capture_default_str();
  app.add_option("--rows", p.rows, "rows of spaces along the aisle, 1 (south) or 2 (parallel: one strip per lane)")
      ->capture_default_str();
  app.add_option("--spaces-per-row", p.spaces_per_row, "spaces in each row (2..200)")->capture_default_str();
  app.add_option("--space-width", p.space_width_m, "space width across, m (parallel: lot length along the kerb)")
      ->capture_default_str();
  app.add_option("--space-length", p.space_length_m, "space length, m (parallel: depth of the strip up to the kerb)")
      ->capture_default_str();
  app.add_option("--aisle-width", p.aisle_width_m, "free width between the rows' space ends, m (parallel: the street)")
      ->capture_default_str();
  app.add_option("--occupancy", p.occupancy, "fraction of the other spaces taken, in [0, 1]")->capture_default_str();
  app.add_option("--goal-space", p.goal_space,
                 "the goal: row * spaces_per_row + k (k from the west); -1: from the seed")
      ->capture_default_str();
  app.add_option("--maneuver", p.maneuver,
                 "park_in (drive into the goal), park_out (start parked in it) or whole_lot (every car of the lot: "
                 "arrivals, stays, departures; no ego)")
      ->capture_default_str();
  app.add_option("--traffic-per-hour", p.traffic_per_hour, "passing vehicles per hour on the aisle or street")
      ->capture_default_str();
  app.add_option("--traffic-direction", p.traffic_direction,
                 "parallel: opposite (traffic on the other direction's lane) or same (a second lane in the ego's "
                 "direction, traffic on it passing the ego)")
      ->capture_default_str();
  app.add_option("--arrivals-per-hour", p.arrivals_per_hour, "whole_lot: cars arriving to park per hour (Poisson)")
      ->capture_default_str();
  app.add_option("--simulated", p.simulated_s, "whole_lot: simulated time of arrivals and departures, s")
      ->capture_default_str();
  app.add_option("--mean-stay", p.mean_stay_s, "whole_lot: how long an arriving car stands on average, s")
      ->capture_default_str();
  app.add_option("--seed", p.seed, "chooses the taken spaces, the goal, orientations, traffic times")
      ->capture_default_str();
  app.add_option("OUT_DIR", out_dir, "scenario folder to write (created if missing)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "generate_lot: %s (see --help)\n", e.what());
    return 1;
  }
  try {
    const hypark::GeneratedScenario s = hypark::generateLotScenario(p, out_dir);
    std::printf("wrote %s/scenario.pbtxt (%s, %s)\n", s.dir.c_str(), s.name.c_str(),
                s.expected_solvable ? "expected solvable" : ("expected unsolvable: " + s.why_unsolvable).c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "generate_lot: %s\n", e.what());
    return 1;
  }
  return 0;
}
