#pragma once

#include <map>
#include <set>
#include <string>

namespace hypark {

/// The cars hypark drives that wait for each other in a ring (A held by B,
/// B by C, ... back to A): no one of them moves until another does, so the
/// lot must break the ring. `held_by[id]` is the car `id` is held by ("" or
/// absent: not held, or held by something else); each car's ring members,
/// the car itself included, by id. A car held by a ring but not in it (it
/// waits behind one) is in no ring.
std::map<std::string, std::set<std::string>> waitRings(const std::map<std::string, std::string>& held_by);

}  // namespace hypark
