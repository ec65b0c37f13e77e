#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "plan/plan_problem.h"

namespace hypark {

/// Generated planning problems of the classes that have misled a planner
/// before, one seeded instance at a time (dimensions, neighbours and goal
/// vary with the seed). Tests assert bounds on them; `bench_ompl` plans them.
///
/// - "park-out-wall": the car stands nose-in in a garage space, facing a
///   wall, with pillars between the spaces; the goal is down the aisle behind
///   it. The natural way out is one reverse stroke, a cusp, and forward; a
///   cost that prices a cusp too high drives the whole way in reverse.
/// - "open-behind": the car stands in an aisle just past a free space of the
///   row beside it, with an open plaza behind; the natural way in has one or
///   two cusps, a cost that prices cusps too high loops backwards around the
///   plaza instead.
/// - "angled-dividers": a long lot (some 60 m) with two rows of angled spaces
///   between thin (0.3 m) divider strips and a turning area with an island at
///   the far end; the goal is a free slot between two dividers near that end,
///   35–50 m from the start in the aisle. Narrow passages for a roadmap.
/// - "large-lot": three double rows and a top row of perpendicular spaces;
///   the start in the bottom aisle, the goal a space of the top row at the
///   other side: round the ends of every row, 40 m or more.
const std::vector<std::string>& problemClassNames();

/// Instance `seed` of a class; the name is "CLASS-SEED". Throws
/// std::invalid_argument naming the value for an unknown class.
PlanProblem generatedProblem(const std::string& problem_class, std::uint64_t seed);

}  // namespace hypark
