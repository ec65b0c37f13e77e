#include "generate/lot_generator.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "collision/moving_vehicle.h"
#include "core/number_format.h"
#include "generate/lot_schedule.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "plan/random.h"
#include "sumo/ego_car.h"
#include "sumo/sumo_files_writer.h"

namespace hypark {

namespace {

namespace fs = std::filesystem;

constexpr int kMaxSpacesPerRow = 200;
constexpr double kMaxSize_m = 100.0;
constexpr double kMaxTraffic_per_h = 36000.0;  // one vehicle per 0.1 s step
// The seeded phase of a flow covers its headway up to this much (sparser
// flows would delay the ego's start on the street by a whole headway).
constexpr double kMaxTrafficPhase_s = 60.0;

// Geometry of the generated lots, m.
constexpr double kFirstSpaceX_m = 20.0;      // aisle layouts: west end of the first space
constexpr double kKerbBehindPerp_m = 0.35;   // perpendicular: space end to kerb line (as perpendicular_lot)
constexpr double kKerbBehindAngled_m = 0.3;  // angled: far corner to kerb line (as angled_lot)
constexpr double kKerbWidth_m = 0.2;
constexpr double kStreetKerbWidth_m = 0.15;
constexpr double kAisleAfterLots_m = 25.0;  // aisle beyond the last space, then the exit edge
constexpr double kExitEdgeLength_m = 30.0;
constexpr double kStreetMargin_m = 40.0;      // parallel: street before and after the strip
constexpr double kEgoBeforeSpace_m = 9.0;     // park_in: ego front bumper before the goal (aisle layouts)
constexpr double kEgoBeforeLot_m = 13.0;      // park_in: the same on the street
constexpr double kExitPastGoal_m = 12.0;      // park_out: exit_to this far past the goal
constexpr double kKeeperArrivalPast_m = 3.0;  // keepers arrive this far past their lot
constexpr double kAisleSpeed_mps = 5.56;
constexpr double kStreetSpeed_mps = 13.89;
constexpr long kSimEnd_s = 1000;  // at least; and 700 s after the take-over
constexpr double kParkedForever_s = 100000;
// whole_lot: the entrance road before the aisle (room for a queue of ten
// cars; with the aisle's 20 m, 80 m of the route lie before the first
// space), the one parkingArea holding every space, and how long the
// simulation runs on after simulated_s for a car held up on its way out.
constexpr double kEntranceLength_m = 60.0;
constexpr const char* kWholeLotArea = "lot";
constexpr long kWholeLotEndAfter_s = 60;
constexpr double kMaxArrivals_per_h = 3600.0;
constexpr double kMinSimulated_s = 300.0;
constexpr double kMaxSimulated_s = 86400.0;
constexpr double kMinMeanStay_s = 10.0;

// ---- text helpers ----

/// Coordinates and sizes in the SUMO files: rounded to 0.1 mm.
constexpr int kFileDecimals = 4;

/// Simulation time in tenths of a second as text: "3.0", "0.1".
std::string tenths(long t) { return std::to_string(t / 10) + "." + std::to_string(t % 10); }

std::string occupancyText(double occ) {
  const std::string two = fixedNumber(occ, 2);
  return std::strtod(two.c_str(), nullptr) == occ ? two : shortestNumber(occ);
}

// ---- the lot ----

enum class Role { Free, Occupied, Ego };

struct Space {
  int row{0};    // 0 south, 1 north
  int k{0};      // from the west
  int index{0};  // row * spaces_per_row + k
  Role role{Role::Free};
  bool faces_aisle{false};  // perpendicular: the parked car's (or goal's) nose points to the aisle
  bool large{false};        // parked car: parked_car_large
  // <space> (aisle layouts): front bumper and SUMO angle; extent along the aisle.
  double x{0.0}, y{0.0}, angle{0.0};
  double min_x{0.0}, max_x{0.0};
  int lot{-1};  // SUMO's lot index in its row's parkingArea
};

std::string rowArea(int row) { return row == 0 ? "south_row" : "north_row"; }
std::string spaceName(const Space& s) { return std::string(s.row == 0 ? "s" : "n") + std::to_string(s.k); }
std::string roleText(Role r) { return r == Role::Free ? "free" : r == Role::Occupied ? "occupied" : "the ego"; }

struct Vehicle {
  long depart{0};  // tenths of a second
  std::string xml;
};

struct Box {
  double min_x, min_y, max_x, max_y;
};

/// Everything the files are made of.
struct Lot {
  bool parallel{false};
  double lane_width{0.0};
  std::vector<Space> spaces;
  std::vector<std::string> nod_lines, edg_lines, add_lines, route_lines;
  std::string nod_comment, edg_comment, add_comment;
  std::vector<Vehicle> vehicles;
  std::string ego_lane;
  Point2 ego_front{};             // park_in: departure; park_out: unused
  Point2 exit_front{};            // park_out
  std::string ego_route;          // edges
  long ego_depart{0};             // tenths
  long take_over{-1};             // tenths, park_out
  std::string traffic_route;      // edges
  int traffic_lane{0};            // the lane of traffic_route's first edge the traffic departs on
  double traffic_to_goal_m{0.0};  // parallel: from the traffic's start to the goal's middle, along its lane
  Box boundary{};
  double lot_length{0.0};  // parallel: the lot length used (space_width_m on a 1/64 m grid)
  // What stands still once the ego is taken over: kerbs and parked cars, by name.
  std::vector<std::pair<std::string, Footprint>> obstacles;
  Footprint ego_start{}, ego_goal{}, ego_exit{};
  std::string whole_lot_why_unsolvable;  // whole_lot: why no car can stand in the spaces, "" when they can
};

/// The rectangle of a car (or the ego) whose front bumper centre is `front`,
/// heading `theta` (math, rad), `length` behind it, `width` across.
Footprint carBox(Point2 front, double theta, double length, double width) {
  const double ux = std::cos(theta), uy = std::sin(theta), nx = -uy * 0.5 * width, ny = ux * 0.5 * width;
  const double rx = front.x - ux * length, ry = front.y - uy * length;
  return {Point2{rx - nx, ry - ny}, Point2{front.x - nx, front.y - ny}, Point2{front.x + nx, front.y + ny},
          Point2{rx + nx, ry + ny}};
}

/// A straight kerb from (x0, y) to (x1, y), `width` thick.
Footprint kerbBox(double x0, double x1, double y, double width) {
  return {Point2{x0, y - 0.5 * width}, Point2{x1, y - 0.5 * width}, Point2{x1, y + 0.5 * width},
          Point2{x0, y + 0.5 * width}};
}

double parkedLength(const Space& s) { return s.large ? 4.8 : 4.5; }
double parkedWidth(const Space& s) { return s.large ? 1.9 : 1.8; }

/// Why the ego cannot do its maneuver for sure: its start, goal or exit
/// footprint overlaps a kerb or a parked car. "" when none does.
std::string whyUnsolvable(const Lot& lot, bool park_out) {
  const std::vector<std::pair<const char*, const Footprint*>> poses =
      park_out ? std::vector<std::pair<const char*, const Footprint*>>{{"the ego's parked pose (the goal space)",
                                                                        &lot.ego_goal},
                                                                       {"the exit_to pose", &lot.ego_exit}}
               : std::vector<std::pair<const char*, const Footprint*>>{{"the goal pose", &lot.ego_goal},
                                                                       {"the ego's start", &lot.ego_start}};
  for (const auto& [what, box] : poses)
    for (const auto& [name, obstacle] : lot.obstacles)
      if (footprintsOverlap(*box, obstacle)) return std::string(what) + " overlaps " + name;
  return "";
}

void grow(Box& b, double x, double y) {
  b = {std::min(b.min_x, x), std::min(b.min_y, y), std::max(b.max_x, x), std::max(b.max_y, y)};
}

std::string polyLine(const std::string& id, const std::string& type, const std::string& color, double width,
                     const std::vector<Point2>& pts, bool marking) {
  std::string s = "    <poly id=\"" + id + "\" type=\"" + type + "\" color=\"" + color + "\" fill=\"0\" lineWidth=\"" +
                  roundedNumber(width, kFileDecimals) + "\"" + (marking ? " layer=\"-1\"" : "") + " shape=\"";
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (i) s += ' ';
    s += roundedNumber(pts[i].x, kFileDecimals);
    s += ',';
    s += roundedNumber(pts[i].y, kFileDecimals);
  }
  return s + "\"/>";
}

std::string parkedStop(const std::string& area, double duration_s) {
  return "        <stop parkingArea=\"" + area + "\" parking=\"true\" duration=\"" +
         roundedNumber(duration_s, kFileDecimals) + "\"/>\n";
}

// ---- validation and expectation ----

void requireSize(double v, const char* name) {
  if (!std::isfinite(v)) throw InputError(std::string(name) + ": " + shortestNumber(v) + " is not a finite number");
  if (v <= 0.0) throw InputError(std::string(name) + ": " + shortestNumber(v) + " m is not positive");
  if (v > kMaxSize_m)
    throw InputError(std::string(name) + ": " + shortestNumber(v) + " m is more than " +
                     roundedNumber(kMaxSize_m, kFileDecimals) + " m");
}

// ---- the seeded choices ----

/// The passing traffic's timing, in tenths of a second.
struct TrafficTiming {
  long begin{0};      ///< the flow's first departure
  long ego_delay{0};  ///< how much later the ego starts than it could
};

/// A steady flow: one vehicle every 3600 / per_hour s, at a seeded phase
/// (`draw`) against the ego's start `start`, so the seeds sample the
/// traffic's whole cycle (up to kMaxTrafficPhase_s of it). On the street
/// the flow runs before the ego starts, `travel_s` (from the flow's start to
/// the goal) plus one headway earlier at least, so the ego meets traffic
/// that is already steady: the first vehicle passes the goal within the
/// headway before the ego starts. On an aisle the ego stands where the
/// flow would queue before it is there, so the flow starts 2 s after it
/// and comes up from behind.
TrafficTiming trafficTiming(double per_hour, std::uint64_t draw, long start, bool street, double travel_s) {
  if (per_hour <= 0.0) return {};
  const long headway = std::max(1L, std::lround(36000.0 / per_hour));
  const long cycle = std::min(headway, std::lround(kMaxTrafficPhase_s * 10));
  const long phase = static_cast<long>(draw % static_cast<std::uint64_t>(cycle));
  if (!street) return {start + 20 + phase, 0};
  const long travel = std::lround(travel_s * 10);
  const long delay = travel + cycle;
  return {start + delay - travel - phase, delay};
}

/// Roles, orientations and car types of all spaces; returns the goal's index
/// (whole_lot: -1, and round(occupancy * spaces) of all spaces are taken).
int chooseSpaces(const LotFamilyParams& p, Rng& rng, std::vector<Space>& spaces) {
  const int n = p.spaces_per_row, total = p.rows * n;
  for (int row = 0; row < p.rows; ++row)
    for (int k = 0; k < n; ++k) {
      Space s;
      s.row = row;
      s.k = k;
      s.index = row * n + k;
      spaces.push_back(s);
    }
  const bool whole = p.maneuver == "whole_lot";
  const int goal = whole               ? -1
                   : p.goal_space >= 0 ? p.goal_space
                                       : static_cast<int>(rng.next() % static_cast<std::uint64_t>(total));
  std::vector<int> others;
  for (int i = 0; i < total; ++i)
    if (i != goal) others.push_back(i);
  for (std::size_t i = others.size(); i > 1; --i)  // Fisher-Yates
    std::swap(others[i - 1], others[rng.next() % i]);
  const auto taken =
      static_cast<std::size_t>(std::llround(p.occupancy * static_cast<double>(whole ? total : total - 1)));
  for (std::size_t i = 0; i < taken; ++i) spaces[static_cast<std::size_t>(others[i])].role = Role::Occupied;
  if (p.maneuver == "park_out") spaces[static_cast<std::size_t>(goal)].role = Role::Ego;
  for (Space& s : spaces) {
    s.faces_aisle = (rng.next() >> 63) != 0;
    s.large = rng.next() % 4 == 0;
  }
  return goal;
}

// ---- whole_lot: every car of the lot ----

/// The one parkingArea of a whole lot, holding every space: first the ones
/// taken at the start (in space order: the cars parked at the start are
/// inserted in that order and each takes the first free lot), then the free
/// ones nearest the entrance first (south before north), the order SUMO
/// hands them to arriving cars. Its end, where SUMO stops every car on the
/// aisle, is level with the first space.
void buildWholeLotArea(Lot& lot, double width_m, double length_m) {
  std::vector<Space*> order;
  for (Space& s : lot.spaces)
    if (s.role == Role::Occupied) order.push_back(&s);
  std::vector<Space*> free;
  for (Space& s : lot.spaces)
    if (s.role == Role::Free) free.push_back(&s);
  std::stable_sort(free.begin(), free.end(), [](const Space* x, const Space* y) { return x->k < y->k; });
  order.insert(order.end(), free.begin(), free.end());
  std::ostringstream add;
  add << "    <parkingArea id=\"" << kWholeLotArea << "\" lane=\"aisle_0\" startPos=\""
      << roundedNumber(kFirstSpaceX_m - 2, kFileDecimals) << "\" endPos=\""
      << roundedNumber(kFirstSpaceX_m, kFileDecimals) << "\" roadsideCapacity=\"0\">\n";
  for (std::size_t i = 0; i < order.size(); ++i) {
    Space& s = *order[i];
    s.lot = static_cast<int>(i);
    add << "        <space x=\"" << roundedNumber(s.x, kFileDecimals) << "\" y=\"" << roundedNumber(s.y, kFileDecimals)
        << "\" angle=\"" << roundedNumber(s.angle, kFileDecimals) << "\" width=\""
        << roundedNumber(width_m, kFileDecimals) << "\" length=\"" << roundedNumber(length_m, kFileDecimals)
        << "\"/> <!-- lot " << i << ": space " << spaceName(s) << " (" << s.index << "), "
        << (s.role == Role::Occupied ? "taken at the start" : "free at the start") << " -->\n";
  }
  add << "    </parkingArea>";
  lot.add_lines.push_back(add.str());
}

/// The rest of a whole lot once its additional file is made: what stands
/// still (the kerbs), whether a car fits a space beside another, the routes
/// and the area the cars may use.
void finishWholeLot(const LotFamilyParams& p, Lot& lot, double kerb_x0, double kerb_x1, double kerb_y, double h,
                    double x_end) {
  lot.obstacles.push_back({"kerb_south", kerbBox(kerb_x0, kerb_x1, -kerb_y, kKerbWidth_m)});
  lot.obstacles.push_back({"kerb_north", p.rows == 2
                                             ? kerbBox(kerb_x0, kerb_x1, kerb_y, kKerbWidth_m)
                                             : kerbBox(kerb_x0, kerb_x1, h + 0.5 * kKerbWidth_m, kKerbWidth_m)});
  // Every car of the lot is an ego_car: one in the first space and one in
  // the next must not overlap, nor touch a kerb.
  const double deg = std::numbers::pi / 180.0;
  auto egoIn = [&](const Space& s) {
    return carBox({s.x, s.y}, (s.angle - 90.0) * deg, kLotEgoLength_m, kLotEgoWidth_m);
  };
  const Footprint first = egoIn(lot.spaces[0]), second = egoIn(lot.spaces[1]);
  if (footprintsOverlap(first, second))
    lot.whole_lot_why_unsolvable =
        "a car in space s0 overlaps a car in space s1 (the spaces are narrower than the car)";
  for (const auto& [name, kerb] : lot.obstacles)
    if (lot.whole_lot_why_unsolvable.empty() && footprintsOverlap(first, kerb))
      lot.whole_lot_why_unsolvable = "a car in space s0 overlaps " + name;
  lot.route_lines = {"    <route id=\"from_space\" edges=\"aisle exit\"/>",
                     "    <route id=\"through_lot\" edges=\"entry aisle exit\"/>"};
  // The lot, and the aisle from a take-over 30 m (take_over_distance_m's
  // default) before the cars' stop level with the first space.
  lot.boundary = {kFirstSpaceX_m - 30.0 - kLotEgoLength_m - 3.0, -(kerb_y + 1.6), x_end + 15.0,
                  p.rows == 2 ? kerb_y + 1.6 : h + 0.5 * kKerbWidth_m + 1.5};
}

// ---- the aisle layouts (perpendicular, angled) ----

/// `goal_space` is nullptr for whole_lot (every car of the lot, see buildWholeLotArea).
void buildAisleLot(const LotFamilyParams& p, Lot& lot, Space* goal_space) {
  const bool angled = p.layout == "angled";
  const bool whole = goal_space == nullptr;
  const double w = p.space_width_m, L = p.space_length_m, a = p.aisle_width_m;
  const double h = 0.5 * a;
  const double c = std::sqrt(0.5);  // cos 45 = sin 45
  lot.lane_width = std::max(2.0, a - 0.5);

  // Spaces: front bumper, angle, extent along the aisle.
  double far_y = 0.0;  // |y| of the rows' far ends
  for (Space& s : lot.spaces) {
    const double sign = s.row == 0 ? -1.0 : 1.0;  // south row below the aisle
    if (!angled) {
      s.min_x = kFirstSpaceX_m + s.k * w;
      s.max_x = s.min_x + w;
      s.x = 0.5 * (s.min_x + s.max_x);
      // angle 180: nose north, 0: nose south (navigation heading 180 - angle).
      const bool nose_north = (s.row == 0) == s.faces_aisle;
      s.angle = nose_north ? 180.0 : 0.0;
      s.y = sign * (s.faces_aisle ? h : h + L);
      far_y = h + L;
    } else {
      // Entry edge centre E (aisle side), far end F = E + L * d with d at 45
      // degrees into the row; the front bumper is at F (nose in).
      const double ex = kFirstSpaceX_m + 0.5 * c * w + s.k * w / c;
      const double ey = sign * (h + 0.5 * c * w);
      s.x = ex + c * L;
      s.y = ey + sign * c * L;
      s.angle = s.row == 0 ? 45.0 : 135.0;  // navigation 135 (south-east) / 45 (north-east)
      s.min_x = ex - 0.5 * c * w;
      s.max_x = s.x + 0.5 * c * w;
      far_y = h + c * (w + L);
    }
  }
  const double x_end = lot.spaces.back().max_x;
  const double aisle_end = x_end + kAisleAfterLots_m, exit_end = aisle_end + kExitEdgeLength_m;
  const double kerb_y = far_y + (angled ? kKerbBehindAngled_m : kKerbBehindPerp_m);
  const double kerb_x0 = kFirstSpaceX_m - 1.5, kerb_x1 = x_end + 1.5;

  // Network: the aisle, then an exit road straight on.
  lot.nod_comment = "A parking lot: a straight one-way aisle from west to east, then an exit road.";
  if (whole)
    lot.nod_comment = "A parking lot: an entrance road, a straight one-way aisle from west to east, then an exit road.";
  lot.nod_lines = {"    <node id=\"aisle_w\" x=\"0\" y=\"0\"/>",
                   "    <node id=\"aisle_e\" x=\"" + roundedNumber(aisle_end, kFileDecimals) + "\" y=\"0\"/>",
                   "    <node id=\"exit_e\" x=\"" + roundedNumber(exit_end, kFileDecimals) + "\" y=\"0\"/>"};
  lot.edg_comment = "The aisle: one-way eastbound, a single " + roundedNumber(lot.lane_width, kFileDecimals) +
                    " m lane centred on y = 0 (spreadType center); the exit road goes on east.";
  lot.edg_lines = {"    <edge id=\"aisle\" from=\"aisle_w\" to=\"aisle_e\" numLanes=\"1\" width=\"" +
                       roundedNumber(lot.lane_width, kFileDecimals) + "\" speed=\"" +
                       roundedNumber(kAisleSpeed_mps, kFileDecimals) + "\" spreadType=\"center\"/>",
                   "    <edge id=\"exit\" from=\"aisle_e\" to=\"exit_e\" numLanes=\"1\" width=\"" +
                       roundedNumber(std::min(lot.lane_width, 3.5), kFileDecimals) + "\" speed=\"" +
                       roundedNumber(kAisleSpeed_mps, kFileDecimals) + "\" spreadType=\"center\"/>"};
  lot.ego_lane = "aisle_0";
  lot.ego_route = "aisle exit";
  lot.traffic_route = "aisle exit";
  if (whole) {
    lot.nod_lines.insert(lot.nod_lines.begin(), "    <node id=\"entry_w\" x=\"" +
                                                    roundedNumber(-kEntranceLength_m, kFileDecimals) + "\" y=\"0\"/>");
    lot.edg_comment = "The entrance road, then the aisle: one-way eastbound, a single " +
                      roundedNumber(lot.lane_width, kFileDecimals) +
                      " m lane centred on y = 0 (spreadType center); the exit road goes on east.";
    lot.edg_lines.insert(lot.edg_lines.begin(),
                         "    <edge id=\"entry\" from=\"entry_w\" to=\"aisle_w\" numLanes=\"1\" width=\"" +
                             roundedNumber(lot.lane_width, kFileDecimals) + "\" speed=\"" +
                             roundedNumber(kAisleSpeed_mps, kFileDecimals) + "\" spreadType=\"center\"/>");
    lot.traffic_route = "entry aisle exit";
  }

  // Lot order per row: (park_out) the ego's space, the occupied ones, the free ones.
  std::ostringstream add;
  if (whole) buildWholeLotArea(lot, w, L);
  for (int row = 0; row < (whole ? 0 : p.rows); ++row) {
    std::vector<Space*> order;
    for (Role r : {Role::Ego, Role::Occupied, Role::Free})
      for (Space& s : lot.spaces)
        if (s.row == row && s.role == r) order.push_back(&s);
    add << "    <parkingArea id=\"" << rowArea(row) << "\" lane=\"aisle_0\" startPos=\""
        << roundedNumber(kFirstSpaceX_m - 1, kFileDecimals) << "\" endPos=\"" << roundedNumber(x_end + 1, kFileDecimals)
        << "\" roadsideCapacity=\"0\">\n";
    for (std::size_t i = 0; i < order.size(); ++i) {
      Space& s = *order[i];
      s.lot = static_cast<int>(i);
      add << "        <space x=\"" << roundedNumber(s.x, kFileDecimals) << "\" y=\""
          << roundedNumber(s.y, kFileDecimals) << "\" angle=\"" << roundedNumber(s.angle, kFileDecimals)
          << "\" width=\"" << roundedNumber(w, kFileDecimals) << "\" length=\"" << roundedNumber(L, kFileDecimals)
          << "\"/> <!-- lot " << i << ": space " << spaceName(s) << " (goal_space " << s.index << "), "
          << roleText(s.role) << (s.index == goal_space->index && s.role != Role::Ego ? ", the goal" : "") << " -->\n";
    }
    add << "    </parkingArea>";
    lot.add_lines.push_back(add.str());
    add.str("");
  }
  lot.add_lines.push_back("");
  lot.add_lines.push_back("    <!-- Kerbs (unfilled poly = a wall of lineWidth): behind each row" +
                          std::string(p.rows == 1 ? ", and facing the row across the aisle." : ".") + " -->");
  lot.add_lines.push_back(
      polyLine("kerb_south", "kerb", "gray", kKerbWidth_m, {{kerb_x0, -kerb_y}, {kerb_x1, -kerb_y}}, false));
  if (p.rows == 2)
    lot.add_lines.push_back(
        polyLine("kerb_north", "kerb", "gray", kKerbWidth_m, {{kerb_x0, kerb_y}, {kerb_x1, kerb_y}}, false));
  else
    lot.add_lines.push_back(polyLine("kerb_north", "kerb", "gray", kKerbWidth_m,
                                     {{kerb_x0, h + 0.5 * kKerbWidth_m}, {kerb_x1, h + 0.5 * kKerbWidth_m}}, false));
  lot.add_lines.push_back("");
  lot.add_lines.push_back(
      "    <!-- Painted lines between the spaces: not obstacles (hypark ignores type parking_marking). -->");
  const int n = p.spaces_per_row;
  for (int row = 0; row < p.rows; ++row) {
    const double sign = row == 0 ? -1.0 : 1.0;
    const std::string prefix = std::string("mark_") + (row == 0 ? "s" : "n");
    for (int j = 0; j <= n; ++j) {
      std::vector<Point2> line;
      if (!angled) {
        const double x = kFirstSpaceX_m + j * w;
        line = {{x, sign * h}, {x, sign * (h + L)}};
      } else {
        // Space k's sides run along d from its entry corners E -+ n w/2 to F -+ n w/2
        // (n the unit normal, pointing east-ish); line j is the west side of
        // space j from the east side of space j-1 on.
        auto corner = [&](int k, double side, bool far) {
          const double ex = kFirstSpaceX_m + 0.5 * c * w + k * w / c, ey = sign * (h + 0.5 * c * w);
          const double px = ex + (far ? c * L : 0.0) + side * 0.5 * w * c;
          const double py = ey + (far ? sign * c * L : 0.0) - sign * side * 0.5 * w * c;
          return Point2{px, py};
        };
        const Point2 from = j == 0 ? corner(0, -1, false) : corner(j - 1, 1, false);
        const Point2 to = j == n ? corner(n - 1, 1, true) : corner(j, -1, true);
        line = {from, to};
      }
      lot.add_lines.push_back(polyLine(prefix + std::to_string(j), "parking_marking", "white", 0.1, line, true));
    }
  }
  lot.add_comment =
      std::string(p.rows == 2 ? "Two rows" : "One row") + " of " + std::to_string(n) +
      (angled ? " 45 degree" : " perpendicular") + " spaces (" + roundedNumber(w, kFileDecimals) + " m x " +
      roundedNumber(L, kFileDecimals) + " m), " + (p.rows == 2 ? "on either side of" : "south of") +
      " the aisle, from x = " + roundedNumber(kFirstSpaceX_m, kFileDecimals) + " to " +
      roundedNumber(x_end, kFileDecimals) + "; " + roundedNumber(a, kFileDecimals) +
      " m stay free between the spaces' aisle-side ends" + (p.rows == 2 ? "" : " and the kerb across") +
      ".\n     A <space> puts a parked car's front bumper at (x, y) with navigation heading 180 - angle" +
      (angled ? ": angle 45 = nose south-east (row s), 135 = nose north-east (row n), both nose in."
              : ": angle 0 = nose south, 180 = nose north.") +
      "\n     SUMO fills the lots in the order they are listed, first free lot first: " +
      (p.maneuver == "park_out" ? "the ego's space (the ego departs first), then " : "") +
      (whole ? "the spaces taken at the start (one car each, see lot.rou.xml), then the free ones nearest the "
               "entrance first.\n     Every car stops on the aisle at the parkingArea's end (SUMO 1.15 without its "
               "parking maneuver model), level with the first space, and moves into its lot."
             : "the occupied spaces (one parked car each, see lot.rou.xml), then the free ones.") +
      "\n     Comments give each lot's "
      "index (hypark's space_index) and its space, s<k>/n<k> = k-th space from the west of the south/north row.";
  if (whole) {
    finishWholeLot(p, lot, kerb_x0, kerb_x1, kerb_y, h, x_end);
    return;
  }
  Space& goal = *goal_space;

  // Vehicles: (park_out) the ego first, then one parked car per occupied lot, 0.1 s apart.
  long t = 0;
  if (goal.role == Role::Ego) lot.vehicles.push_back({t++, ""});  // the ego's slot
  for (int row = 0; row < p.rows; ++row) {
    std::vector<const Space*> order;
    for (const Space& s : lot.spaces)
      if (s.row == row && s.role == Role::Occupied) order.push_back(&s);
    std::sort(order.begin(), order.end(), [](const Space* x, const Space* y) { return x->lot < y->lot; });
    for (const Space* s : order) {
      lot.vehicles.push_back({t, "    <vehicle id=\"parked_" + spaceName(*s) + "\" type=\"" +
                                     (s->large ? "parked_car_large" : "parked_car") + "\" route=\"aisle\" depart=\"" +
                                     tenths(t) + "\" departPos=\"stop\">\n" +
                                     parkedStop(rowArea(row), kParkedForever_s) + "    </vehicle>\n"});
      ++t;
    }
  }
  lot.route_lines.push_back("    <route id=\"aisle\" edges=\"aisle\"/>");
  if (goal.role == Role::Ego) {
    lot.ego_depart = 0;
    lot.take_over = std::max<long>(30, t + 10);
    lot.exit_front = {goal.max_x + kExitPastGoal_m, 0.0};
  } else {
    lot.ego_depart = std::max<long>(20, t + 10);
    lot.ego_front = {std::max(goal.min_x - kEgoBeforeSpace_m, kLotEgoLength_m + 1.0), 0.0};
  }

  // What stands still: the kerbs and the parked cars.
  lot.obstacles.push_back({"kerb_south", kerbBox(kerb_x0, kerb_x1, -kerb_y, kKerbWidth_m)});
  lot.obstacles.push_back({"kerb_north", p.rows == 2
                                             ? kerbBox(kerb_x0, kerb_x1, kerb_y, kKerbWidth_m)
                                             : kerbBox(kerb_x0, kerb_x1, h + 0.5 * kKerbWidth_m, kKerbWidth_m)});
  const double deg = std::numbers::pi / 180.0;
  for (const Space& s : lot.spaces)
    if (s.role == Role::Occupied)
      lot.obstacles.push_back({"the parked car in space " + spaceName(s),
                               carBox({s.x, s.y}, (s.angle - 90.0) * deg, parkedLength(s), parkedWidth(s))});
  lot.ego_goal = carBox({goal.x, goal.y}, (goal.angle - 90.0) * deg, kLotEgoLength_m, kLotEgoWidth_m);
  lot.ego_start = carBox(lot.ego_front, 0.0, kLotEgoLength_m, kLotEgoWidth_m);
  lot.ego_exit = carBox(lot.exit_front, 0.0, kLotEgoLength_m, kLotEgoWidth_m);

  // The area the ego may use.
  lot.boundary = {kFirstSpaceX_m - 6.0, -(kerb_y + 1.6), x_end + 8.0,
                  p.rows == 2 ? kerb_y + 1.6 : h + 0.5 * kKerbWidth_m + 1.5};
  if (goal.role == Role::Ego)
    grow(lot.boundary, lot.exit_front.x + 3.0, 0.0);
  else
    grow(lot.boundary, lot.ego_front.x - kLotEgoLength_m - 2.0, 0.0);
}

// ---- the street with roadside lots (parallel) ----

void buildStreetLot(const LotFamilyParams& p, Lot& lot, Space& goal) {
  lot.parallel = true;
  const int n = p.spaces_per_row;
  // SUMO 1.15 puts roadside lot i at startPos + (i+1)*(endPos-startPos)/capacity
  // and skips a lot when that sum does not come out exactly where the car was
  // inserted: on a 1/64 m grid every such position is an exact binary number.
  const double len = std::max(1.0 / 64, std::round(p.space_width_m * 64) / 64);
  const double depth = p.space_length_m, a = p.aisle_width_m;
  const double h = 0.5 * a;
  const double S = kStreetMargin_m, strip_end = S + n * len, street_end = strip_end + kStreetMargin_m;
  lot.lot_length = len;
  lot.lane_width = h;
  // "same": the ego's direction gets a second lane (lane 1, left of the ego's
  // lane 0) for the traffic that passes it; the other direction keeps one.
  const bool south = goal.row == 0;
  const bool same = p.traffic_direction == "same";
  const int east_lanes = same && south ? 2 : 1, west_lanes = same && !south ? 2 : 1;
  // Lanes lie right of the centre line y = 0: the outer edges of the
  // eastbound (south) and westbound (north) carriageways.
  const double south_edge = east_lanes * h, north_edge = west_lanes * h;
  for (Space& s : lot.spaces) {
    s.min_x = S + s.k * len;
    s.max_x = s.min_x + len;
    s.lot = s.row == 0 ? s.k : n - 1 - s.k;  // roadside lots count along the lane
  }

  lot.nod_comment = "A straight two-way street from west to east.";
  lot.nod_lines = {"    <node id=\"street_w\" x=\"0\" y=\"0\"/>",
                   "    <node id=\"street_e\" x=\"" + roundedNumber(street_end, kFileDecimals) + "\" y=\"0\"/>"};
  auto laneCentre = [&](bool eastbound, int lane) {
    return eastbound ? -(east_lanes - lane - 0.5) * h : (west_lanes - lane - 0.5) * h;
  };
  if (!same)
    lot.edg_comment = "A two-way street, one " + roundedNumber(h, kFileDecimals) +
                      " m lane per direction. With an opposite edge netconvert puts each lane right of the centre "
                      "line: the eastbound lane is centred on y = " +
                      roundedNumber(laneCentre(true, 0), kFileDecimals) +
                      ", the westbound one on y = " + roundedNumber(laneCentre(false, 0), kFileDecimals) + ".";
  else
    lot.edg_comment = std::string("A two-way street of ") + roundedNumber(h, kFileDecimals) + " m lanes, two " +
                      (south ? "eastbound" : "westbound") + " (the ego's lane 0 at the kerb, lane 1 for the traffic " +
                      "that passes it) and one " + (south ? "westbound" : "eastbound") +
                      ". With an opposite edge netconvert puts each direction's lanes right of the centre line: " +
                      (south ? "eastbound_0 is centred on y = " + roundedNumber(laneCentre(true, 0), kFileDecimals) +
                                   ", eastbound_1 on y = " + roundedNumber(laneCentre(true, 1), kFileDecimals) +
                                   ", westbound_0 on y = " + roundedNumber(laneCentre(false, 0), kFileDecimals)
                             : "westbound_0 is centred on y = " + roundedNumber(laneCentre(false, 0), kFileDecimals) +
                                   ", westbound_1 on y = " + roundedNumber(laneCentre(false, 1), kFileDecimals) +
                                   ", eastbound_0 on y = " + roundedNumber(laneCentre(true, 0), kFileDecimals)) +
                      ".";
  auto edgeLine = [&](const char* id, const char* from, const char* to, int lanes) {
    return std::string("    <edge id=\"") + id + "\" from=\"" + from + "\" to=\"" + to + "\" numLanes=\"" +
           std::to_string(lanes) + "\" width=\"" + roundedNumber(h, kFileDecimals) + "\" speed=\"" +
           roundedNumber(kStreetSpeed_mps, kFileDecimals) + "\"/>";
  };
  lot.edg_lines = {edgeLine("eastbound", "street_w", "street_e", east_lanes),
                   edgeLine("westbound", "street_e", "street_w", west_lanes)};
  lot.ego_lane = south ? "eastbound_0" : "westbound_0";
  lot.ego_route = south ? "eastbound" : "westbound";
  lot.traffic_route = south == same ? "eastbound" : "westbound";
  lot.traffic_lane = same ? 1 : 0;
  const double goal_x = 0.5 * (goal.min_x + goal.max_x);
  lot.traffic_to_goal_m = lot.traffic_route == "eastbound" ? goal_x : street_end - goal_x;
  lot.route_lines = {"    <route id=\"eastbound\" edges=\"eastbound\"/>",
                     "    <route id=\"westbound\" edges=\"westbound\"/>"};

  // Both strips span lane positions S..S+n*len of their lane (the street is
  // symmetric), lot i's front bumper at S + (i+1)*len.
  for (int row = 0; row < p.rows; ++row) {
    std::ostringstream add;
    add << "    <parkingArea id=\"" << rowArea(row) << "\" lane=\"" << (row == 0 ? "eastbound_0" : "westbound_0")
        << "\" startPos=\"" << shortestNumber(S) << "\" endPos=\"" << shortestNumber(strip_end)
        << "\" roadsideCapacity=\"" << n << "\" width=\"" << roundedNumber(depth, kFileDecimals) << "\"/>";
    lot.add_lines.push_back(add.str());
    std::vector<const Space*> order;
    for (const Space& s : lot.spaces)
      if (s.row == row) order.push_back(&s);
    std::sort(order.begin(), order.end(), [](const Space* x, const Space* y) { return x->lot < y->lot; });
    for (const Space* s : order)
      lot.add_lines.push_back("    <!-- " + rowArea(row) + " lot " + std::to_string(s->lot) + ": space " +
                              spaceName(*s) + " (goal_space " + std::to_string(s->index) +
                              "), x = " + roundedNumber(s->min_x, kFileDecimals) + ".." +
                              roundedNumber(s->max_x, kFileDecimals) + ", " + roleText(s->role) +
                              (s->index == goal.index && s->role != Role::Ego ? ", the goal" : "") + " -->");
  }
  const double kerb_south_y = south_edge + depth + 0.5 * kStreetKerbWidth_m;
  const double kerb_north_y = north_edge + depth + 0.5 * kStreetKerbWidth_m;
  lot.add_lines.push_back("");
  lot.add_lines.push_back(
      "    <!-- The kerb along the outer edge of each strip (unfilled poly = a wall of lineWidth). -->");
  lot.add_lines.push_back(polyLine("kerb_south", "kerb", "gray", kStreetKerbWidth_m,
                                   {{0.0, -kerb_south_y}, {street_end, -kerb_south_y}}, false));
  if (p.rows == 2)
    lot.add_lines.push_back(polyLine("kerb_north", "kerb", "gray", kStreetKerbWidth_m,
                                     {{0.0, kerb_north_y}, {street_end, kerb_north_y}}, false));
  lot.add_comment =
      std::string(p.rows == 2 ? "Parallel parking strips" : "A parallel parking strip") + " (" +
      roundedNumber(depth, kFileDecimals) + " m deep) right of " +
      (same ? (p.rows == 2 ? "each direction's lane 0" : "eastbound_0")
            : (p.rows == 2 ? "each lane" : "the eastbound lane")) +
      ": " + std::to_string(n) + " roadside lots of " + shortestNumber(len) + " m from lane position " +
      shortestNumber(S) + " to " + shortestNumber(strip_end) +
      ". Lot i holds a car with its front bumper at lane position " + shortestNumber(S) + " + " + shortestNumber(len) +
      "*(i+1), half the lane plus half the strip right of the lane centre." +
      (p.rows == 2 ? " The westbound lane runs from x = " + roundedNumber(street_end, kFileDecimals) +
                         ", so its lot i is the (n-1-i)-th space from the west."
                   : "") +
      "\n     SUMO gives each parking car the first free lot: cars depart in lot order, and each free lot before the "
      "last "
      "taken one is held by a keeper car that leaves once every car is in and arrives 3 m on (see lot.rou.xml).";

  // Departures in lot order: a parked car, the ego (park_out) or a keeper per lot up to the last taken one.
  long t = 0;
  struct Keeper {
    std::size_t vehicle;
    const Space* space;
  };
  std::vector<Keeper> keepers;
  std::vector<std::size_t> ego_slot;
  for (int row = 0; row < p.rows; ++row) {
    std::vector<const Space*> order;
    for (const Space& s : lot.spaces)
      if (s.row == row) order.push_back(&s);
    std::sort(order.begin(), order.end(), [](const Space* x, const Space* y) { return x->lot < y->lot; });
    int last = -1;
    for (const Space* s : order)
      if (s->role != Role::Free) last = s->lot;
    const std::string route = row == 0 ? "eastbound" : "westbound";
    for (const Space* s : order) {
      if (s->lot > last) break;
      if (s->role == Role::Occupied)
        lot.vehicles.push_back({t, "    <vehicle id=\"parked_" + spaceName(*s) + "\" type=\"" +
                                       (s->large ? "parked_car_large" : "parked_car") + "\" route=\"" + route +
                                       "\" depart=\"" + tenths(t) + "\" departPos=\"stop\">\n" +
                                       parkedStop(rowArea(row), kParkedForever_s) + "    </vehicle>\n"});
      else if (s->role == Role::Free)
        keepers.push_back({lot.vehicles.size(), s}), lot.vehicles.push_back({t, ""});
      else
        ego_slot.push_back(lot.vehicles.size()), lot.vehicles.push_back({t, ""});
      ++t;
    }
  }
  // Keepers hold their lots until every car is in, then leave one per second,
  // the one farthest along its lane first (a keeper pulling out must not
  // wait for one behind it), and arrive 3 m past their lot.
  const long release = t + 10;
  long ready = std::max<long>(20, t + 10);
  for (int row = 0; row < p.rows; ++row) {
    std::vector<const Keeper*> row_keepers;
    for (const Keeper& k : keepers)
      if (k.space->row == row) row_keepers.push_back(&k);
    std::sort(row_keepers.begin(), row_keepers.end(),
              [](const Keeper* x, const Keeper* y) { return x->space->lot > y->space->lot; });
    for (std::size_t rank = 0; rank < row_keepers.size(); ++rank) {
      const Keeper& k = *row_keepers[rank];
      Vehicle& v = lot.vehicles[k.vehicle];
      const long until = release + 10 * static_cast<long>(rank);
      v.xml = "    <vehicle id=\"keeper_" + spaceName(*k.space) + "\" type=\"traffic_car\" route=\"" +
              (row == 0 ? "eastbound" : "westbound") + "\" depart=\"" + tenths(v.depart) +
              "\" departPos=\"stop\" arrivalPos=\"" +
              roundedNumber(S + (k.space->lot + 1) * len + kKeeperArrivalPast_m, kFileDecimals) + "\">\n" +
              "        <stop parkingArea=\"" + rowArea(row) + "\" parking=\"true\" until=\"" + tenths(until) +
              "\"/>\n" + "    </vehicle>\n";
      ready = std::max(ready, until + 30);
    }
  }
  // The ego starts (park_in) or is taken over (park_out) once the keepers are gone.
  if (goal.role == Role::Ego) {
    lot.ego_depart = lot.vehicles[ego_slot.front()].depart;
    lot.take_over = std::max<long>(30, ready);
    lot.exit_front = {south ? goal.max_x + kExitPastGoal_m : goal.min_x - kExitPastGoal_m, laneCentre(south, 0)};
  } else {
    lot.ego_depart = ready;
    lot.ego_front = {south ? goal.min_x - kEgoBeforeLot_m : goal.max_x + kEgoBeforeLot_m, laneCentre(south, 0)};
  }
  lot.obstacles.push_back({"kerb_south", kerbBox(0.0, street_end, -kerb_south_y, kStreetKerbWidth_m)});
  if (p.rows == 2) lot.obstacles.push_back({"kerb_north", kerbBox(0.0, street_end, kerb_north_y, kStreetKerbWidth_m)});
  auto lotFront = [&](const Space& s) {
    return s.row == 0 ? Point2{S + (s.lot + 1) * len, -south_edge - 0.5 * depth}
                      : Point2{S + s.k * len, north_edge + 0.5 * depth};
  };
  for (const Space& s : lot.spaces)
    if (s.role == Role::Occupied)
      lot.obstacles.push_back(
          {"the parked car in space " + spaceName(s),
           carBox(lotFront(s), s.row == 0 ? 0.0 : std::numbers::pi, parkedLength(s), parkedWidth(s))});
  const double heading = south ? 0.0 : std::numbers::pi;
  lot.ego_goal = carBox(lotFront(goal), heading, kLotEgoLength_m, kLotEgoWidth_m);
  lot.ego_start = carBox(lot.ego_front, heading, kLotEgoLength_m, kLotEgoWidth_m);
  lot.ego_exit = carBox(lot.exit_front, heading, kLotEgoLength_m, kLotEgoWidth_m);

  lot.boundary = {S - 15.0, -(kerb_south_y + 1.8), strip_end + 15.0,
                  p.rows == 2 ? kerb_north_y + 1.8 : north_edge + 0.8};
  const double dir = south ? 1.0 : -1.0;
  if (goal.role == Role::Ego)
    grow(lot.boundary, lot.exit_front.x + dir * 3.0, 0.0);
  else
    grow(lot.boundary, lot.ego_front.x - dir * (kLotEgoLength_m + 2.0), 0.0);
}

/// The vTypes of every generated lot: the ego (a mid-size car) and the others.
std::string vTypesXml() {
  return "    <!-- The ego: a mid-size car. The hypark.* params give the planner its\n"
         "         kinematics (wheelbase and overhangs in m, max steering angle in deg). -->\n" +
         egoVTypeXml({.id = "ego_car",
                      .length_m = kLotEgoLength_m,
                      .width_m = kLotEgoWidth_m,
                      .attributes = {{"minGap", "1.0"}, {"color", "0,160,255"}},
                      .wheelbase_m = 2.8,
                      .front_overhang_m = 0.96,
                      .rear_overhang_m = 0.929,
                      .max_steer_deg = 43.0}) +
         "    <vType id=\"parked_car\" length=\"4.5\" width=\"1.8\" color=\"160,160,160\"/>\n"
         "    <vType id=\"parked_car_large\" length=\"4.8\" width=\"1.9\" color=\"120,120,120\"/>\n"
         "    <vType id=\"traffic_car\" length=\"4.5\" width=\"1.8\" color=\"255,200,0\"/>\n";
}

/// netconvert's first comment line carries the date and time: drop them so
/// the same parameters give the same file.
void dropNetconvertDate(const fs::path& net) {
  std::string text = readInputFile(net.string(), "network");
  static const std::regex date("<!-- generated on [0-9-]+ [0-9:]+ by ");
  text = std::regex_replace(text, date, "<!-- generated by ", std::regex_constants::format_first_only);
  writeOutputFile(net.string(), text);
}

/// An XML file of `root` with a comment and the lines inside.
std::string xmlFile(const std::string& root, const std::string& comment, const std::vector<std::string>& lines) {
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- " + comment + " -->\n<" + root + ">\n";
  for (const std::string& l : lines) s += l + "\n";
  return s + "</" + root + ">\n";
}

/// lot.nod.xml, lot.edg.xml, lot.netccfg and the lot.net.xml netconvert
/// makes of them (without its date line); returns the network's path.
fs::path writeNetwork(const Lot& lot, const fs::path& dir) {
  writeOutputFile((dir / "lot.nod.xml").string(), xmlFile("nodes", lot.nod_comment, lot.nod_lines));
  writeOutputFile((dir / "lot.edg.xml").string(), xmlFile("edges", lot.edg_comment, lot.edg_lines));
  writeOutputFile((dir / "lot.netccfg").string(),
                  "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                  "<!-- netconvert -c lot.netccfg  rebuilds lot.net.xml from the plain sources.\n"
                  "     Node coordinates are kept as written (no offset normalization), so the\n"
                  "     spaces and polygons of lot.add.xml use the same coordinates. -->\n"
                  "<configuration>\n"
                  "    <input>\n"
                  "        <node-files value=\"lot.nod.xml\"/>\n"
                  "        <edge-files value=\"lot.edg.xml\"/>\n"
                  "    </input>\n"
                  "    <output>\n"
                  "        <output-file value=\"lot.net.xml\"/>\n"
                  "        <precision value=\"4\"/>\n"
                  "    </output>\n"
                  "    <processing>\n"
                  "        <offset.disable-normalization value=\"true\"/>\n"
                  "    </processing>\n"
                  "    <junctions>\n"
                  "        <no-turnarounds value=\"true\"/>\n"
                  "    </junctions>\n"
                  "    <report>\n"
                  "        <no-warnings value=\"true\"/>\n"
                  "    </report>\n"
                  "</configuration>\n");
  fs::path net = dir / "lot.net.xml";
  runNetconvert("-c lot.netccfg", (dir / "lot.netccfg").string(), dir.string());
  dropNetconvertDate(net);
  return net;
}

/// The whole_lot scenario (every car of the lot, driven by hypark's
/// whole-lot mode) in `dir`: the lot of buildAisleLot, the schedule of
/// scheduleWholeLot as vehicles, scenario.pbtxt naming the parkingArea and
/// family.txt with the schedule's figures.
GeneratedScenario writeWholeLot(const LotFamilyParams& p, const std::string& name, const fs::path& dir, Lot& lot,
                                Rng& rng) {
  const std::uint64_t traffic_draw = rng.next(), schedule_seed = rng.next();
  buildAisleLot(p, lot, nullptr);
  writeNetwork(lot, dir);
  writeOutputFile((dir / "lot.add.xml").string(), xmlFile("additional", lot.add_comment, lot.add_lines));

  std::vector<const Space*> by_lot;
  for (const Space& s : lot.spaces) by_lot.push_back(&s);
  std::sort(by_lot.begin(), by_lot.end(), [](const Space* x, const Space* y) { return x->lot < y->lot; });
  int parked = 0;
  std::string parked_list;
  for (const Space* s : by_lot)
    if (s->role == Role::Occupied) {
      ++parked;
      parked_list += (parked_list.empty() ? "" : " ") + std::to_string(s->index);
    }
  LotScheduleParams sp;
  sp.spaces = static_cast<int>(lot.spaces.size());
  sp.parked_at_start = parked;
  sp.arrivals_per_hour = p.arrivals_per_hour;
  sp.simulated_s = p.simulated_s;
  sp.mean_stay_s = p.mean_stay_s;
  sp.first_arrival_s = std::max(5.0, (parked + 20) / 10.0);
  const LotSchedule schedule = scheduleWholeLot(sp, schedule_seed);
  const long sim_end = std::lround(std::ceil(p.simulated_s)) + kWholeLotEndAfter_s;

  // ---- routes ----
  std::vector<Vehicle> vehicles;
  for (std::size_t i = 0; i < schedule.cars.size(); ++i) {
    const ScheduledCar& c = schedule.cars[i];  // park_<i> is inserted into lot i
    const std::string stay = c.leaves ? "stays " + shortestNumber(c.stay_s) + " s, then drives to the exit"
                                      : "stays to the end (drawn " + shortestNumber(c.stay_s) + " s)";
    std::string xml = "    <vehicle id=\"" + c.id + "\" type=\"ego_car\" route=\"" +
                      (c.parked_at_start ? "from_space" : "through_lot") + "\" depart=\"" + tenths(c.depart_ds) +
                      (c.parked_at_start ? "\" departPos=\"stop\">" : "\" departSpeed=\"max\">") + " <!-- " +
                      (c.parked_at_start ? "in space " + spaceName(*by_lot[i]) + ", " : std::string()) + stay +
                      " -->\n" + parkedStop(kWholeLotArea, c.leaves ? c.stay_s : kParkedForever_s) + "    </vehicle>\n";
    vehicles.push_back({c.depart_ds, xml});
  }
  const TrafficTiming traffic =
      trafficTiming(p.traffic_per_hour, traffic_draw, std::lround(sp.first_arrival_s * 10), false, 0.0);
  if (p.traffic_per_hour > 0.0)
    vehicles.push_back(
        {traffic.begin, "    <!-- Traffic through the lot: " + shortestNumber(p.traffic_per_hour) +
                            " vehicles per hour, one every " + shortestNumber(3600.0 / p.traffic_per_hour) +
                            " s, from the entrance down the aisle to the exit. -->\n"
                            "    <flow id=\"traffic\" type=\"traffic_car\" begin=\"" +
                            tenths(traffic.begin) + "\" end=\"" + std::to_string(sim_end) + "\" vehsPerHour=\"" +
                            shortestNumber(p.traffic_per_hour) + "\" departSpeed=\"max\">\n        <route edges=\"" +
                            lot.traffic_route + "\"/>\n    </flow>\n"});
  std::stable_sort(vehicles.begin(), vehicles.end(),
                   [](const Vehicle& x, const Vehicle& y) { return x.depart < y.depart; });
  std::ostringstream rou;
  rou << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- Generated parking lot " << name << ": every car parks in the parkingArea \"" << kWholeLotArea
      << "\" (hypark's whole-lot mode drives them in and out).\n"
      << "     " << parked << " cars stand in their spaces from the start (park_*, inserted one per step, each into "
      << "the next lot), " << schedule.arrivals << " arrive from the entrance (arr_*, "
      << shortestNumber(p.arrivals_per_hour) << " per hour, Poisson), " << schedule.departures << " leave during the "
      << shortestNumber(p.simulated_s) << " s; the others stand to the end.\n"
      << "     Departures are in time order (libsumo drops vehicles that are not). -->\n"
      << "<routes>\n"
      << vTypesXml() << "\n";
  for (const std::string& r : lot.route_lines) rou << r << "\n";
  rou << "\n";
  for (const Vehicle& v : vehicles) rou << v.xml;
  rou << "</routes>\n";
  writeOutputFile((dir / "lot.rou.xml").string(), rou.str());
  writeOutputFile((dir / "lot.sumocfg").string(), sumoConfigXml({.net_file = "lot.net.xml",
                                                                 .route_files = "lot.rou.xml",
                                                                 .additional_files = "lot.add.xml",
                                                                 .end_s = sim_end}));

  GeneratedScenario out;
  out.dir = dir.string();
  out.name = name;
  out.why_unsolvable = lot.whole_lot_why_unsolvable;
  out.expected_solvable = out.why_unsolvable.empty();

  // ---- scenario.pbtxt ----
  const Box& b = lot.boundary;
  std::ostringstream sc;
  sc << "# Generated by hypark's lot generator (tools/generate_lot); every parameter,\n"
     << "# the schedule and its figures are in family.txt.\n"
     << "# " << p.layout << ", " << p.rows << " row(s) of " << p.spaces_per_row << ", the whole lot: " << parked
     << " cars parked at the start, " << schedule.arrivals << " arrivals, " << schedule.departures << " departures in "
     << shortestNumber(p.simulated_s) << " s.\n"
     << "# Every car stopping in the parkingArea below is taken over take_over_distance_m (default 30 m)\n"
     << "# before its stop, parked, held for its stop's duration, driven out and handed back.\n"
     << "# expected_solvable: " << (out.expected_solvable ? "true" : "false")
     << (out.expected_solvable ? "" : " (" + out.why_unsolvable + ")") << "\n"
     << "name: " << textFormatString(name) << "\n"
     << "sumocfg: \"lot.sumocfg\"\n"
     << "managed_parking_areas: " << textFormatString(kWholeLotArea) << "\n"
     << "seed: " << p.seed << "\n"
     << "ignore_polygon_types: \"parking_marking\"\n"
     << "# The area the cars may use: the aisle from a take-over 30 m before the first space, the rows and their "
        "kerbs.\n"
     << "boundary { x: " << roundedNumber(b.min_x, kFileDecimals) << " y: " << roundedNumber(b.min_y, kFileDecimals)
     << " } boundary { x: " << roundedNumber(b.max_x, kFileDecimals) << " y: " << roundedNumber(b.min_y, kFileDecimals)
     << " } boundary { x: " << roundedNumber(b.max_x, kFileDecimals) << " y: " << roundedNumber(b.max_y, kFileDecimals)
     << " } boundary { x: " << roundedNumber(b.min_x, kFileDecimals) << " y: " << roundedNumber(b.max_y, kFileDecimals)
     << " }\n";
  writeOutputFile((dir / "scenario.pbtxt").string(), sc.str());

  // ---- family.txt ----
  int parked_leaving = 0;
  for (const ScheduledCar& c : schedule.cars) parked_leaving += c.parked_at_start && c.leaves ? 1 : 0;
  std::ostringstream fam;
  fam << "# Parameters of this generated lot (src/generate/lot_generator.h), what the seed chose, the schedule\n"
         "# (src/generate/lot_schedule.h) and the expectation.\n"
      << "name: " << name << "\n"
      << "layout: " << p.layout << "\n"
      << "rows: " << p.rows << "\n"
      << "spaces_per_row: " << p.spaces_per_row << "\n"
      << "space_width_m: " << shortestNumber(p.space_width_m) << "\n"
      << "space_length_m: " << shortestNumber(p.space_length_m) << "\n"
      << "aisle_width_m: " << shortestNumber(p.aisle_width_m) << "\n"
      << "occupancy: " << shortestNumber(p.occupancy) << "\n"
      << "maneuver: " << p.maneuver << "\n"
      << "traffic_per_hour: " << shortestNumber(p.traffic_per_hour) << "\n"
      << "arrivals_per_hour: " << shortestNumber(p.arrivals_per_hour) << "\n"
      << "simulated_s: " << shortestNumber(p.simulated_s) << "\n"
      << "mean_stay_s: " << shortestNumber(p.mean_stay_s) << "\n"
      << "seed: " << p.seed << "\n"
      << "parking_area: " << kWholeLotArea << "\n"
      << "spaces: " << lot.spaces.size() << "\n"
      << "parked_at_start: " << parked << "\n"
      << "parked_at_start_spaces: " << parked_list << "\n"
      << "stay_distribution: arrivals uniform on [0.5, 1.5) x mean_stay_s; parked at the start, the rest of the stay "
         "uniform on [0.05, 1.5) x mean_stay_s\n"
      << "arrival_window_s: " << shortestNumber(sp.first_arrival_s) << " "
      << shortestNumber(p.simulated_s - sp.approach_s) << "\n"
      << "arrivals: " << schedule.arrivals << "\n"
      << "arrivals_dropped: " << schedule.arrivals_dropped << "\n"
      << "departures: " << schedule.departures << "\n"
      << "departures_parked_at_start: " << parked_leaving << "\n"
      << "parked_at_end: " << parked + schedule.arrivals - schedule.departures << "\n"
      << "peak_occupancy: " << schedule.peak_occupancy << "\n"
      << "peak_occupancy_at_s: " << shortestNumber(schedule.peak_at_s) << "\n"
      << "sim_end_s: " << sim_end << "\n"
      << "expected_solvable: " << (out.expected_solvable ? "true" : "false") << "\n"
      << "why_unsolvable: " << out.why_unsolvable << "\n";
  writeOutputFile((dir / "family.txt").string(), fam.str());
  return out;
}

}  // namespace

void validateLotFamilyParams(const LotFamilyParams& p) {
  if (p.layout != "perpendicular" && p.layout != "angled" && p.layout != "parallel")
    throw InputError("layout: \"" + p.layout + "\" is not one of perpendicular, angled, parallel");
  if (p.rows != 1 && p.rows != 2) throw InputError("rows: " + std::to_string(p.rows) + " is not 1 or 2");
  if (p.spaces_per_row < 2) throw InputError("spaces_per_row: " + std::to_string(p.spaces_per_row) + " is less than 2");
  if (p.spaces_per_row > kMaxSpacesPerRow)
    throw InputError("spaces_per_row: " + std::to_string(p.spaces_per_row) + " is more than " +
                     std::to_string(kMaxSpacesPerRow));
  requireSize(p.space_width_m, "space_width_m");
  requireSize(p.space_length_m, "space_length_m");
  requireSize(p.aisle_width_m, "aisle_width_m");
  if (!(p.occupancy >= 0.0 && p.occupancy <= 1.0))
    throw InputError("occupancy: " + shortestNumber(p.occupancy) + " is not in [0, 1]");
  const int total = p.rows * p.spaces_per_row;
  if (p.goal_space < -1 || p.goal_space >= total)
    throw InputError("goal_space: " + std::to_string(p.goal_space) +
                     " is not -1 (chosen from the seed) or a space 0.." + std::to_string(total - 1));
  const bool whole = p.maneuver == "whole_lot";
  if (p.maneuver != "park_in" && p.maneuver != "park_out" && !whole)
    throw InputError("maneuver: \"" + p.maneuver + "\" is not park_in, park_out or whole_lot");
  if (whole && p.layout == "parallel")
    throw InputError("maneuver: \"whole_lot\" is for layout perpendicular or angled (not parallel)");
  if (whole && p.goal_space != -1)
    throw InputError("goal_space: " + std::to_string(p.goal_space) +
                     " is given, but whole_lot has no goal (every car parks in a free space): give -1");
  if (!std::isfinite(p.traffic_per_hour))
    throw InputError("traffic_per_hour: " + shortestNumber(p.traffic_per_hour) + " is not a finite number");
  if (p.traffic_per_hour < 0.0)
    throw InputError("traffic_per_hour: " + shortestNumber(p.traffic_per_hour) + " is negative");
  if (p.traffic_per_hour > kMaxTraffic_per_h)
    throw InputError("traffic_per_hour: " + shortestNumber(p.traffic_per_hour) + " is more than " +
                     shortestNumber(kMaxTraffic_per_h) + " (one vehicle per 0.1 s step)");
  if (p.traffic_direction != "opposite" && p.traffic_direction != "same")
    throw InputError("traffic_direction: \"" + p.traffic_direction + "\" is not opposite or same");
  if (p.traffic_direction == "same" && p.layout != "parallel")
    throw InputError("traffic_direction: \"same\" is for layout parallel (the " + p.layout +
                     " aisle has one lane: its traffic always comes from behind the ego)");
  const LotFamilyParams d;
  const std::array<std::tuple<const char*, double, double, double, double, const char*>, 3> whole_lot_fields{{
      {"arrivals_per_hour", p.arrivals_per_hour, d.arrivals_per_hour, 0.0, kMaxArrivals_per_h, ""},
      {"simulated_s", p.simulated_s, d.simulated_s, kMinSimulated_s, kMaxSimulated_s, " s"},
      {"mean_stay_s", p.mean_stay_s, d.mean_stay_s, kMinMeanStay_s, kMaxSimulated_s, " s"},
  }};
  for (const auto& [field, v, fallback, lo, hi, unit] : whole_lot_fields) {
    const std::string value = std::string(field) + ": " + shortestNumber(v);
    if (!std::isfinite(v)) throw InputError(value + " is not a finite number");
    if (v < lo || v > hi)
      throw InputError(value + unit + " is not in [" + shortestNumber(lo) + ", " + shortestNumber(hi) + "]");
    // Another maneuver would ignore it: two runs of one lot under two names.
    if (!whole && v != fallback)
      throw InputError(value + " is for maneuver whole_lot (" + p.maneuver + " has one ego and no arrivals)");
  }
}

std::string lotScenarioName(const LotFamilyParams& p) {
  validateLotFamilyParams(p);
  const LotFamilyParams d;
  std::string name = p.layout + "_r" + std::to_string(p.rows) + "_s" + std::to_string(p.spaces_per_row) + "_occ" +
                     occupancyText(p.occupancy) + "_" + p.maneuver;
  if (p.maneuver == "whole_lot")
    name += "_arr" + shortestNumber(p.arrivals_per_hour) + "_sim" + shortestNumber(p.simulated_s) + "_stay" +
            shortestNumber(p.mean_stay_s);
  if (p.goal_space >= 0) name += "_g" + std::to_string(p.goal_space);
  if (p.traffic_per_hour != 0.0) name += "_t" + shortestNumber(p.traffic_per_hour);
  if (p.traffic_direction != d.traffic_direction) name += "_" + p.traffic_direction;
  if (p.space_width_m != d.space_width_m) name += "_w" + shortestNumber(p.space_width_m);
  if (p.space_length_m != d.space_length_m) name += "_l" + shortestNumber(p.space_length_m);
  if (p.aisle_width_m != d.aisle_width_m) name += "_a" + shortestNumber(p.aisle_width_m);
  return name + "_seed" + std::to_string(p.seed);
}

GeneratedScenario generateLotScenario(const LotFamilyParams& p, const std::string& out_dir) {
  const std::string name = lotScenarioName(p);  // validates
  const fs::path dir = createOutputFolder(out_dir, "scenario folder");

  Rng rng(p.seed);
  Lot lot;
  const int goal_index = chooseSpaces(p, rng, lot.spaces);
  if (goal_index < 0) return writeWholeLot(p, name, dir, lot, rng);
  Space& goal = lot.spaces[static_cast<std::size_t>(goal_index)];
  const std::uint64_t traffic_draw = rng.next();
  if (p.layout == "parallel")
    buildStreetLot(p, lot, goal);
  else
    buildAisleLot(p, lot, &goal);
  long& start = goal.role == Role::Ego ? lot.take_over : lot.ego_depart;
  const TrafficTiming traffic =
      trafficTiming(p.traffic_per_hour, traffic_draw, start, lot.parallel, lot.traffic_to_goal_m / kStreetSpeed_mps);
  start += traffic.ego_delay;

  GeneratedScenario out;
  out.dir = dir.string();
  out.name = name;
  out.why_unsolvable = whyUnsolvable(lot, goal.role == Role::Ego);
  out.expected_solvable = out.why_unsolvable.empty();

  const fs::path net = writeNetwork(lot, dir);

  // Lane positions from the network netconvert made.
  double ego_pos = 0.0, exit_pos = 0.0;
  if (goal.role == Role::Ego)
    exit_pos = lanePosition(net.string(), lot.ego_lane, lot.exit_front, 1e-3, "the exit_to point");
  else
    ego_pos = lanePosition(net.string(), lot.ego_lane, lot.ego_front, 1e-3, "the ego's start");
  const double keep_exit = std::round(exit_pos * 100) / 100, keep_ego = std::round(ego_pos * 100) / 100;

  // ---- additional file ----
  writeOutputFile((dir / "lot.add.xml").string(), xmlFile("additional", lot.add_comment, lot.add_lines));

  // ---- routes ----
  std::ostringstream rou;
  rou << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- Generated parking lot " << name << ". Departures are in time order\n"
      << "     (libsumo drops vehicles that are not). -->\n"
      << "<routes>\n"
      << vTypesXml() << "\n";
  for (const std::string& r : lot.route_lines) rou << r << "\n";
  const std::string stop_area = rowArea(goal.row);
  std::string ego_xml;
  if (goal.role == Role::Ego) {
    ego_xml = "    <!-- The ego starts parked in space " + spaceName(goal) + " (goal_space " +
              std::to_string(goal.index) + "). Its stop would end after " + tenths(lot.take_over + 170) +
              " s; hypark takes over at " + tenths(lot.take_over) + " s. Its route goes on " +
              (lot.parallel ? "to the street's end" : "to the exit road") +
              ", so once handed back SUMO's driver takes it to the end. -->\n"
              "    <vehicle id=\"ego\" type=\"ego_car\" depart=\"" +
              tenths(lot.ego_depart) +
              "\" departPos=\"stop\">\n"
              "        <route edges=\"" +
              lot.ego_route + "\"/>\n" + parkedStop(stop_area, static_cast<double>(lot.take_over + 170) / 10.0) +
              "    </vehicle>\n";
  } else {
    ego_xml = "    <!-- The ego, standing on " + lot.ego_lane + " with its front bumper at lane position " +
              roundedNumber(keep_ego, kFileDecimals) + ", before the goal space " + spaceName(goal) + " (goal_space " +
              std::to_string(goal.index) + ", x = " + roundedNumber(goal.min_x, kFileDecimals) + ".." +
              roundedNumber(goal.max_x, kFileDecimals) +
              "). -->\n"
              "    <vehicle id=\"ego\" type=\"ego_car\" depart=\"" +
              tenths(lot.ego_depart) + "\" departPos=\"" + roundedNumber(keep_ego, kFileDecimals) +
              "\" departSpeed=\"0\">\n"
              "        <route edges=\"" +
              lot.ego_route +
              "\"/>\n"
              "    </vehicle>\n";
  }
  // Merge the ego into the time-ordered departures (a park_out ego departs with the parked cars).
  std::stable_sort(lot.vehicles.begin(), lot.vehicles.end(),
                   [](const Vehicle& x, const Vehicle& y) { return x.depart < y.depart; });
  bool ego_written = false;
  rou << "\n    <!-- Parked cars: one is inserted per step, each takes the next free lot of its parkingArea"
      << (lot.parallel ? "; keepers hold a free lot until every car is in, then leave" : "") << ". -->\n";
  for (const Vehicle& v : lot.vehicles) {
    if (v.xml.empty()) {  // the park_out ego's slot
      rou << ego_xml;
      ego_written = true;
      continue;
    }
    rou << v.xml;
  }
  // Room for the longest run hypark allows: 300 s of maneuver, 300 s after a hand-back.
  const long sim_end = std::max<long>(kSimEnd_s, start / 10 + 700);
  std::string flow_xml;
  if (p.traffic_per_hour > 0.0) {
    std::ostringstream flow;
    const std::string where = !lot.parallel ? "coming down the aisle behind the ego"
                              : lot.traffic_lane == 1
                                  ? "on lane 1 of the ego's direction, passing the ego (which stands in lane 0)"
                                  : "on the other direction's lane";
    flow << "\n    <!-- Traffic: " << shortestNumber(p.traffic_per_hour) << " vehicles per hour " << where
         << ", evenly spaced (one every " << shortestNumber(3600.0 / p.traffic_per_hour) << " s) from "
         << tenths(traffic.begin) << " s"
         << (traffic.ego_delay > 0 ? ", so it is steady when the ego starts at " + tenths(start) + " s" : std::string())
         << ". -->\n"
         << "    <flow id=\"traffic\" type=\"traffic_car\" begin=\"" << tenths(traffic.begin) << "\" end=\"" << sim_end
         << "\" vehsPerHour=\"" << shortestNumber(p.traffic_per_hour) << "\" departSpeed=\"max\""
         << (lot.traffic_lane != 0 ? " departLane=\"" + std::to_string(lot.traffic_lane) + "\"" : std::string())
         << ">\n"
         << "        <route edges=\"" << lot.traffic_route << "\"/>\n"
         << "    </flow>\n";
    flow_xml = flow.str();
  }
  // SUMO wants the departures in time order: a flow that starts before the ego comes first.
  const bool flow_first = !ego_written && !flow_xml.empty() && traffic.begin < lot.ego_depart;
  if (flow_first) rou << flow_xml;
  if (!ego_written) rou << "\n" << ego_xml;
  if (!flow_first) rou << flow_xml;
  rou << "</routes>\n";
  writeOutputFile((dir / "lot.rou.xml").string(), rou.str());

  writeOutputFile((dir / "lot.sumocfg").string(), sumoConfigXml({.net_file = "lot.net.xml",
                                                                 .route_files = "lot.rou.xml",
                                                                 .additional_files = "lot.add.xml",
                                                                 .end_s = sim_end}));

  // ---- scenario.pbtxt ----
  int occupied = 0;
  std::string occupied_list;
  for (const Space& s : lot.spaces)
    if (s.role == Role::Occupied) {
      ++occupied;
      occupied_list += (occupied_list.empty() ? "" : " ") + std::to_string(s.index);
    }
  const std::string facing = p.layout == "perpendicular"
                                 ? (goal.faces_aisle ? "facing the aisle" : "facing away from the aisle")
                             : p.layout == "angled" ? "nose in"
                                                    : "along the kerb";
  std::ostringstream sc;
  sc << "# Generated by hypark's lot generator (tools/generate_lot); every parameter,\n"
     << "# what the seed chose and the expectation are in family.txt.\n"
     << "# " << p.layout << ", " << p.rows << " row(s) of " << p.spaces_per_row << ", " << occupied
     << " other space(s) taken; " << p.maneuver << " " << (goal.role == Role::Ego ? "from" : "into") << " space "
     << spaceName(goal) << " (goal_space " << goal.index << ", " << facing << ").\n"
     << "# expected_solvable: " << (out.expected_solvable ? "true" : "false")
     << (out.expected_solvable ? "" : " (" + out.why_unsolvable + ")") << "\n"
     << "name: " << textFormatString(name) << "\n"
     << "sumocfg: \"lot.sumocfg\"\n"
     << "ego: \"ego\"\n";
  if (goal.role == Role::Ego)
    sc << "exit_to { lane: " << textFormatString(lot.ego_lane) << " pos_m: " << roundedNumber(keep_exit, kFileDecimals)
       << " }\n"
       << "take_over_at_s: " << tenths(lot.take_over) << "\n";
  else
    sc << "park_in { parking_area: " << textFormatString(stop_area) << " space_index: " << goal.lot << " }\n";
  sc << "seed: " << p.seed << "\n";
  if (!lot.parallel) sc << "ignore_polygon_types: \"parking_marking\"\n";
  const Box& b = lot.boundary;
  sc << "# The area the ego may use: the "
     << (lot.parallel ? "street and the strips" : "aisle, the rows and their kerbs") << ".\n"
     << "boundary { x: " << roundedNumber(b.min_x, kFileDecimals) << " y: " << roundedNumber(b.min_y, kFileDecimals)
     << " } boundary { x: " << roundedNumber(b.max_x, kFileDecimals) << " y: " << roundedNumber(b.min_y, kFileDecimals)
     << " } boundary { x: " << roundedNumber(b.max_x, kFileDecimals) << " y: " << roundedNumber(b.max_y, kFileDecimals)
     << " } boundary { x: " << roundedNumber(b.min_x, kFileDecimals) << " y: " << roundedNumber(b.max_y, kFileDecimals)
     << " }\n";
  writeOutputFile((dir / "scenario.pbtxt").string(), sc.str());

  // ---- family.txt ----
  std::ostringstream fam;
  fam << "# Parameters of this generated lot (src/generate/lot_generator.h), what the seed chose, and the "
         "expectation.\n"
      << "name: " << name << "\n"
      << "layout: " << p.layout << "\n"
      << "rows: " << p.rows << "\n"
      << "spaces_per_row: " << p.spaces_per_row << "\n"
      << "space_width_m: " << shortestNumber(p.space_width_m) << "\n"
      << "space_length_m: " << shortestNumber(p.space_length_m) << "\n"
      << "aisle_width_m: " << shortestNumber(p.aisle_width_m) << "\n"
      << "occupancy: " << shortestNumber(p.occupancy) << "\n"
      << "goal_space: " << p.goal_space << "\n"
      << "maneuver: " << p.maneuver << "\n"
      << "traffic_per_hour: " << shortestNumber(p.traffic_per_hour) << "\n"
      << "traffic_direction: " << p.traffic_direction << "\n"
      << "seed: " << p.seed << "\n"
      << "chosen_goal_space: " << goal.index << "\n"
      << (lot.parallel ? "lot_length_m_used: " + shortestNumber(lot.lot_length) + "\n" : std::string())
      << "goal_parking_area: " << stop_area << "\n"
      << "goal_space_index: " << goal.lot << "\n"
      << "goal_facing: " << facing << "\n"
      << "occupied_count: " << occupied << "\n"
      << "occupied_spaces: " << occupied_list << "\n"
      << "expected_solvable: " << (out.expected_solvable ? "true" : "false") << "\n"
      << "why_unsolvable: " << out.why_unsolvable << "\n";
  writeOutputFile((dir / "family.txt").string(), fam.str());
  return out;
}

}  // namespace hypark
