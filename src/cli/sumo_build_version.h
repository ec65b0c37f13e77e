#pragma once

#include <string>

namespace hypark {

/// The version of libsumo this hypark was built with, as libsumo reports it
/// (e.g. "SUMO 1.15.0"; CMakeLists.txt asks libsumo at configure time), for
/// the header of a `hypark plan` log: the front names it without loading libsumo.
std::string sumoBuildVersion();

}  // namespace hypark
