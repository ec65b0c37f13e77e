#include "core/version.h"

namespace hypark {

std::string hyparkVersion() { return HYPARK_VERSION; }

}  // namespace hypark
