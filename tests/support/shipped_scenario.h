#pragma once

#include <string>

namespace hypark::test {

/// A shipped scenario: HYPARK_SOURCE_DIR/sumo_scenarios/NAME.
inline std::string shippedScenario(const std::string& name) {
  return std::string(HYPARK_SOURCE_DIR) + "/sumo_scenarios/" + name;
}

}  // namespace hypark::test
