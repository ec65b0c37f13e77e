// Smoke test of the libsumo link: a network built with SUMO's netconvert is
// loaded, stepped and closed through libsumo. The SUMO loop (issue 4) builds
// on exactly this.
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "sumo/sumo_version.h"

namespace hypark {
namespace {

TEST(LibsumoSmoke, VersionIsReported) { EXPECT_NE(sumoVersion().find("1."), std::string::npos) << sumoVersion(); }

TEST(LibsumoSmoke, StartsStepsAndClosesASimulation) {
  const auto dir = std::filesystem::temp_directory_path() / ("hypark_smoke_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "n.nod.xml") << "<nodes><node id='a' x='0' y='0'/><node id='b' x='100' y='0'/></nodes>\n";
  std::ofstream(dir / "e.edg.xml") << "<edges><edge id='ab' from='a' to='b' numLanes='1' speed='13.9'/></edges>\n";
  std::ofstream(dir / "r.rou.xml")
      << "<routes><vType id='car'/><vehicle id='ego' type='car' depart='0'><route edges='ab'/></vehicle></routes>\n";
  const std::string netconvert = "netconvert --no-warnings -n " + (dir / "n.nod.xml").string() + " -e " +
                                 (dir / "e.edg.xml").string() + " -o " + (dir / "net.xml").string() +
                                 " > /dev/null 2>&1";
  ASSERT_EQ(std::system(netconvert.c_str()), 0) << "netconvert (Debian package sumo) failed";
  libsumo::Simulation::start({"sumo", "-n", (dir / "net.xml").string(), "-r", (dir / "r.rou.xml").string(),
                              "--step-length", "0.1", "--no-step-log", "true", "--no-warnings", "true"});
  EXPECT_DOUBLE_EQ(libsumo::Simulation::getDeltaT(), 0.1);
  for (int i = 0; i < 20; ++i) libsumo::Simulation::step();
  const auto ids = libsumo::Vehicle::getIDList();
  ASSERT_EQ(ids.size(), 1u);
  const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition("ego");
  EXPECT_GT(front.x, 0.0);
  // Navigation angle: driving east is 90 degrees.
  EXPECT_NEAR(libsumo::Vehicle::getAngle("ego"), 90.0, 1e-6);
  libsumo::Simulation::close();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hypark
