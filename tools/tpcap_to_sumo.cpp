// Turns a public TPCAP case into a SUMO scenario folder for `hypark run`:
//
//   tpcap_to_sumo ../shared/benchmarks/tpcap/Case1.csv /tmp/tpcap_case1
//   hypark run /tmp/tpcap_case1
//
// The folder gets tpcap.{nod,edg,net,add,rou}.xml, tpcap.sumocfg and
// scenario.pbtxt (see src/app/tpcap_scenario.h). Exit 1 with a one-line error
// on stderr when the case, the folder or netconvert fails.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "generate/tpcap_scenario.h"
#include "io/tpcap_reader.h"

int main(int argc, char** argv) {
  CLI::App app{"Converts a TPCAP case (CaseN.csv) into a SUMO scenario folder for `hypark run`"};
  std::string csv, out_dir;
  app.add_option("CASE", csv, "TPCAP case file (CaseN.csv)")->required();
  app.add_option("OUT_DIR", out_dir, "scenario folder to write (created if missing)")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "tpcap_to_sumo: %s (see --help)\n", e.what());
    return 1;
  }
  try {
    const hypark::TpcapScenarioFiles files = hypark::writeTpcapScenario(hypark::readTpcapFile(csv), out_dir);
    std::printf("wrote %s (ego departs at %.6f m on lane %s)\n", files.scenario_file.c_str(), files.depart_pos_m,
                files.lane_id.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tpcap_to_sumo: %s\n", e.what());
    return 1;
  }
  return 0;
}
