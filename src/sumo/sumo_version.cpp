#include "sumo/sumo_version.h"

#include <libsumo/libsumo.h>

namespace hypark {

std::string sumoVersion() { return libsumo::Simulation::getVersion().second; }

}  // namespace hypark
