#include "sumo/wait_rings.h"

#include <vector>

namespace hypark {

std::map<std::string, std::set<std::string>> waitRings(const std::map<std::string, std::string>& held_by) {
  std::map<std::string, std::set<std::string>> rings;
  for (const auto& [start, first] : held_by) {
    if (rings.count(start)) continue;
    // Follow who holds whom; a walk that comes back to its start is a ring.
    std::vector<std::string> walk{start};
    std::set<std::string> seen{start};
    for (std::string next = first;;) {
      if (next == start) {
        const std::set<std::string> ring(walk.begin(), walk.end());
        for (const std::string& id : walk) rings[id] = ring;
        break;
      }
      const auto it = held_by.find(next);
      if (next.empty() || it == held_by.end() || !seen.insert(next).second) break;
      walk.push_back(next);
      next = it->second;
    }
  }
  return rings;
}

}  // namespace hypark
