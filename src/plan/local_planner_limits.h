#pragma once

namespace hypark {

/// The largest |x| or |y| the local planners (Reeds–Shepp, line–arc–line)
/// take. Far beyond any lot (the planner works in a local frame), and far
/// enough below the largest double (1.8e308) that nothing they compute from
/// such poses overflows: near ±1.8e308 a path's own segments ran off to
/// infinity.
inline constexpr double kLocalPlannerMaxCoordinate_m = 1e150;

}  // namespace hypark
