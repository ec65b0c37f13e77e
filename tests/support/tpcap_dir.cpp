#include "support/tpcap_dir.h"

#include <cstdlib>

namespace hypark::test {

std::string tpcapDir() {
  if (const char* env = std::getenv("HYPARK_TPCAP_DIR"); env && *env) return env;
  return HYPARK_DEFAULT_TPCAP_DIR;
}

std::string tpcapCase(int n) { return tpcapDir() + "/Case" + std::to_string(n) + ".csv"; }

}  // namespace hypark::test
