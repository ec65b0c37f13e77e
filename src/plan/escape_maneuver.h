#pragma once

#include <vector>

#include "collision/collision_world.h"
#include "core/path.h"
#include "plan/plan_clock.h"

namespace hypark {

/// Parameters of the escape search.
struct EscapeConfig {
  int max_moves{24};
  int max_expansions{300};
  int max_results{2};
  /// A pose is open when some move can be driven max_move_m from it and its
  /// footprint has this much clearance.
  double open_clearance_m{0.4};
  /// A move is driven until the car would collide, at most this far.
  double max_move_m{2.0};
  /// No move of the move search and no stroke (run in one gear) of the stroke
  /// search is shorter than this.
  double min_move_m{0.02};
  /// Turning away from the starting heading counts as this much room per radian.
  double turn_priority_per_rad{2.0};

  // The stroke search: used when the move search finds no way out, or one of
  // more than stroke_search_above strokes (then for one with fewer).
  int stroke_search_above{2};
  int max_strokes{40};
  /// Poses expanded in all; a pose boxed into a pocket with no way out costs
  /// at most this many (~0.3 ms each in a slot at the 2 cm margin).
  int max_stroke_expansions{3000};
  /// Poses kept per stroke count (those turned furthest from the start heading).
  int stroke_beam_width{250};
  /// Stroke ends are told apart on this grid: one pose per cell is kept, the
  /// first reached (fewest strokes, then turned furthest). Finer cells cost more; coarser ones
  /// merge the poses that lead out (Case 7 at the 2 cm margin: 1.5 cm / 0.57°
  /// 18 strokes in 2600 expansions, 2 cm / 0.86° 18 in 1350, 4 cm / 1.15° none).
  double stroke_grid_m{0.02};
  double stroke_grid_rad{0.015};
  /// Threads that expand one stroke count's poses together (each its own
  /// share, the children joined in order: the result does not depend on it).
  int threads{1};
};

/// What an escape search spent (for tests and diagnostics).
struct EscapeStats {
  int move_expansions{0};
  int stroke_expansions{0};
};

/// Ways out of a tight spot (DESIGN.md, "Tight slots"), in two searches.
///
/// The move search: best-first over moves of full-left, straight or
/// full-right steer in either gear, each driven as far as the free space
/// allows (and stopped halfway, as a second choice), expanding first the pose
/// that allows the longest next move. It gets out of ordinary tight spots in
/// a few moves (a perpendicular slot, a car close to a wall).
///
/// When it finds nothing (a parallel slot barely longer than the car, whose
/// way out takes a dozen or more back-and-forth strokes), the stroke search
/// takes over; after a way out of more than stroke_search_above strokes it
/// looks for one with fewer. Its unit is a whole stroke, in the gear opposite
/// to the last: full-left, straight or full-right until contact, or a
/// full-lock arc for half its free length or all of it and then the opposite
/// full-lock arc until contact (an S that shifts the car sideways). "Until
/// contact" is CollisionWorld::freeLength_m refined by bisection to within a
/// fraction of its sampling step, so no slack is left between strokes. The
/// search is breadth-first by stroke count (fewest strokes first, then
/// shortest): all poses after n strokes are expanded before any after n + 1,
/// one per cell of a stroke_grid_m / stroke_grid_rad grid, those turned
/// furthest from the starting heading first, until the first stroke count that
/// reaches an open pose. On TPCAP Case 7 (a 5.19 m slot for a 4.69 m car) it
/// gets out in 18 strokes at the 2 cm margin, where the 4 cm lattice search it
/// replaces needed 28, most of them 4 or 8 cm long.
///
/// Returns up to max_results sequences from `pose` to distinct open poses
/// (none when `pose` is open itself or the limits are hit). Every segment is
/// collision-free by CollisionWorld::collides(const Segment&), and consecutive
/// segments in one gear add up to at least min_move_m.
///
/// Used backwards for a tight goal: plan the escape from the goal, then drive
/// it in reverse order and reversed gear (core `reversed(Path)`).
///
/// Both searches are bounded in work (max_expansions, max_stroke_expansions)
/// and stop at `deadline` (the query's time budget or cancel flag).
std::vector<Path> escapeManeuvers(const CollisionWorld& world, const Pose2& pose, const EscapeConfig& config = {},
                                  Deadline deadline = Clock::time_point::max(), EscapeStats* stats = nullptr);

}  // namespace hypark
