#pragma once

#include <string>

namespace hypark {

/// The version of the linked libsumo, e.g. "SUMO v1_15_0+..." (no simulation needed).
std::string sumoVersion();

}  // namespace hypark
