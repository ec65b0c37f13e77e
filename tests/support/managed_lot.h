#pragma once
// A managed lot for the whole-lot tests: the shipped perpendicular lot with
// its two rows managed by hypark and a route file of the test's own.

#include <fstream>
#include <sstream>
#include <string>

#include "support/scratch_dir.h"
#include "support/shipped_scenario.h"

namespace hypark::test {

inline const std::string kFiveCars =
    R"(    <vehicle id="parked_n0" type="parked_car_large" route="aisle" depart="0.0" departPos="stop">
        <stop parkingArea="north_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="parked_n1" type="ego_car" route="aisle" depart="0.1" departPos="stop">
        <stop parkingArea="north_row" parking="true" until="40"/>
    </vehicle>
    <vehicle id="parked_s0" type="parked_car" route="aisle" depart="0.2" departPos="stop">
        <stop parkingArea="south_row" parking="true" duration="100000"/>
    </vehicle>
    <vehicle id="arr_0" type="ego_car" route="aisle" depart="2" departSpeed="3">
        <stop parkingArea="north_row" parking="true" duration="30"/>
    </vehicle>
    <vehicle id="arr_1" type="ego_car" route="aisle" depart="12" departSpeed="3">
        <stop parkingArea="south_row" parking="true" duration="20"/>
    </vehicle>
)";

/// The shipped perpendicular lot with its two rows managed; by default two cars arrive
/// (one for each row) and leave after their stay, and a car parked from the
/// start leaves at t = 40 s; two more stand parked all along.
struct ManagedLot {
  ScratchDir dir{"managed_lot"};
  std::string scenario;

  /// `vehicles`: the route file's vehicles, on route "aisle".
  explicit ManagedLot(const std::string& vehicles = kFiveCars) {
    const std::string s = shippedScenario("perpendicular_lot");
    std::ifstream routes_in(s + "/lot.rou.xml");
    std::stringstream buf;
    buf << routes_in.rdbuf();
    const std::string src = buf.str();
    const std::string head = src.substr(0, src.find("<route id=\"aisle\""));
    dir.write("lot.rou.xml", head + "<route id=\"aisle\" edges=\"aisle\"/>\n" + vehicles + "</routes>\n");
    dir.write("lot.sumocfg", "<configuration><input><net-file value=\"" + s +
                                 "/lot.net.xml\"/><route-files value=\"lot.rou.xml\"/><additional-files value=\"" + s +
                                 "/lot.add.xml\"/></input><time><begin value=\"0\"/><end value=\"240\"/>"
                                 "<step-length value=\"0.1\"/></time></configuration>\n");
    scenario = dir.write("scenario.pbtxt",
                         "name: \"managed_lot\"\nsumocfg: \"lot.sumocfg\"\nmanaged_parking_areas: \"north_row\"\n"
                         "managed_parking_areas: \"south_row\"\nignore_polygon_types: \"parking_marking\"\n"
                         "planner { k: 1 }\n");
  }
};

}  // namespace hypark::test
