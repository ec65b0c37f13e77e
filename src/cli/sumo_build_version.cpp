#include "cli/sumo_build_version.h"

namespace hypark {

std::string sumoBuildVersion() { return HYPARK_SUMO_BUILD_VERSION; }

}  // namespace hypark
