#include "support/lot_scenario.h"

#include <libsumo/libsumo.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "sumo/sumo_session.h"

namespace hypark::test {

std::vector<std::string> LotScenario::sumoArgs() const {
  return {"-n",  net, "-a", additional, "-r", routes, "--step-length", "0.1", "--no-step-log", "true", "--no-warnings",
          "true"};
}

LotScenario::~LotScenario() {
  std::error_code ignored;
  if (!dir.empty()) std::filesystem::remove_all(dir, ignored);
}

bool stepUntilParked(SumoSession& sumo, const LotScenario& sc, int max_steps) {
  auto parked = [](const std::string& id) {
    const auto ids = libsumo::Vehicle::getIDList();
    return std::find(ids.begin(), ids.end(), id) != ids.end() && (libsumo::Vehicle::getStopState(id) & 2) != 0;
  };
  auto all = [&] { return std::all_of(sc.parked_cars.begin(), sc.parked_cars.end(), parked); };
  for (int step = 0; step < max_steps && !all(); ++step) sumo.step();
  return all();
}

LotScenario makeLotScenario(const std::string& extra_additional, const std::string& extra_vehicles) {
  static int counter = 0;
  LotScenario s;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hypark_lots_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  s.dir = dir.string();
  std::ofstream(dir / "n.nod.xml") << "<nodes><node id='a' x='0' y='0'/><node id='b' x='200' y='0'/></nodes>\n";
  std::ofstream(dir / "e.edg.xml") << "<edges><edge id='ab' from='a' to='b' numLanes='1' speed='13.9'/></edges>\n";
  s.net = (dir / "net.xml").string();
  const std::string netconvert = "netconvert --no-warnings -n " + (dir / "n.nod.xml").string() + " -e " +
                                 (dir / "e.edg.xml").string() + " -o " + s.net + " > /dev/null 2>&1";
  if (std::system(netconvert.c_str()) != 0) throw std::runtime_error("netconvert (Debian package sumo) failed");
  s.additional = (dir / "lots.add.xml").string();
  std::ofstream(s.additional)
      << "<additional>\n"
         "  <parkingArea id='road' lane='ab_0' startPos='20' endPos='60' roadsideCapacity='4'/>\n"
         "  <parkingArea id='lot' lane='ab_0' startPos='100' endPos='140' roadsideCapacity='0'>\n"
         "    <space x='110' y='-12' angle='90' width='2.5' length='5'/>\n"
         "    <space x='115' y='-12' angle='90' width='2.5' length='5'/>\n"
         "  </parkingArea>\n"
      << extra_additional << "</additional>\n";
  s.routes = (dir / "r.rou.xml").string();
  std::ofstream r(s.routes);
  r << "<routes><vType id='car' length='4.5' width='1.8'/>\n";
  for (int i = 0; i < 4; ++i)
    r << "<vehicle id='r" << i << "' type='car' depart='" << i << "' departPos='stop'><route edges='ab'/>"
      << "<stop parkingArea='road' parking='true' duration='1000'/></vehicle>\n";
  for (int i = 0; i < 2; ++i)
    r << "<vehicle id='s" << i << "' type='car' depart='" << 4 + i << "' departPos='stop'><route edges='ab'/>"
      << "<stop parkingArea='lot' parking='true' duration='1000'/></vehicle>\n";
  r << extra_vehicles << "</routes>\n";
  return s;
}

}  // namespace hypark::test
