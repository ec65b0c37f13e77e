#pragma once

#include <cmath>
#include <vector>

#include "collision/obstacle.h"

namespace hypark {

/// A distance field over the bounds for C-PRM's reduced body (a disc): each
/// cell holds the distance from its centre to the nearest cell that an
/// obstacle (or the outside of the bounds) comes within half a cell diagonal
/// of, by the exact Euclidean distance transform of Felzenszwalb &
/// Huttenlocher (2012). The true distance from any point p to the obstacles
/// is then at least field(p) − cell diagonal, so the disc queries built on it
/// are conservative: they may call a disc colliding up to about 1.2 cells
/// early, never free when it is not. Built once per world and shared by all
/// C-PRM runs; queries are O(1) (a sweep O(length / cell)).
class ClearanceGrid {
 public:
  ClearanceGrid() = default;
  ClearanceGrid(const WorldSpec& world, double cell_m);

  double cell_m() const { return cell_; }
  /// The most by which lowerBoundDistance() underestimates: a cell diagonal.
  double slack_m() const { return std::sqrt(2.0) * cell_; }
  /// A lower bound of the distance from p to the nearest obstacle or bound (≤ 0 inside).
  double lowerBoundDistance(const Point2& p) const;
  bool discCollides(const Point2& c, double r) const { return lowerBoundDistance(c) < r; }
  /// The disc swept along a → b, checked every cell.
  bool discSweepCollides(const Point2& a, const Point2& b, double r) const;
  /// False only when it is proven that no disc of radius r can move from a
  /// to b without touching an obstacle or leaving the bounds: a flood fill
  /// over the cells where such a disc might fit (the field over-estimates no
  /// distance by more than a cell diagonal, so no free route is missed).
  bool discMayTravel(const Point2& a, const Point2& b, double r) const;

 private:
  double cell_{0.1};
  double x0_{0.0}, y0_{0.0};  // centre of cell (0, 0)
  int nx_{0}, ny_{0};
  std::vector<float> dist_;  // metres, row-major (y outer)
};

}  // namespace hypark
