#pragma once

#include <string>

namespace hypark {

/// hypark's version, from the CMake project version.
std::string hyparkVersion();

}  // namespace hypark
