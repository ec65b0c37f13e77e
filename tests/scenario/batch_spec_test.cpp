// expandFamily: a batch spec's family of generated lots, every combination of
// its parameter lists, in the documented order.
#include "scenario/batch_spec.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace hypark {
namespace {

TEST(ExpandFamily, AFamilyWithoutListsIsOneLotWithTheDefaults) {
  const std::vector<LotFamilyParams> lots = expandFamily(LotFamilyGrid{.name = "plain"}, 9);
  ASSERT_EQ(lots.size(), 1u);
  const LotFamilyParams d;
  const LotFamilyParams& p = lots.front();
  EXPECT_EQ(p.layout, d.layout);
  EXPECT_EQ(p.rows, d.rows);
  EXPECT_EQ(p.spaces_per_row, d.spaces_per_row);
  EXPECT_EQ(p.space_width_m, d.space_width_m);
  EXPECT_EQ(p.space_length_m, d.space_length_m);
  EXPECT_EQ(p.aisle_width_m, d.aisle_width_m);
  EXPECT_EQ(p.occupancy, d.occupancy);
  EXPECT_EQ(p.goal_space, d.goal_space);
  EXPECT_EQ(p.maneuver, d.maneuver);
  EXPECT_EQ(p.traffic_per_hour, d.traffic_per_hour);
  EXPECT_EQ(p.traffic_direction, d.traffic_direction);
  EXPECT_EQ(p.arrivals_per_hour, d.arrivals_per_hour);
  EXPECT_EQ(p.simulated_s, d.simulated_s);
  EXPECT_EQ(p.mean_stay_s, d.mean_stay_s);
  EXPECT_EQ(p.seed, 9u);
}

TEST(ExpandFamily, WholeLotListsAreCrossedAfterTheOthers) {
  // The whole-lot lists nest inside the others, arrivals slowest, the stay fastest.
  LotFamilyGrid g;
  g.layout = {"perpendicular", "angled"};
  g.maneuver = {"whole_lot"};
  g.arrivals_per_hour = {60, 120, 180};
  g.simulated_s = {600, 1200};
  g.mean_stay_s = {300, 600};
  const std::vector<LotFamilyParams> lots = expandFamily(g, 2);
  ASSERT_EQ(lots.size(), 24u);
  std::size_t i = 0;
  for (const std::string layout : {"perpendicular", "angled"})
    for (const double arrivals : {60.0, 120.0, 180.0})
      for (const double simulated : {600.0, 1200.0})
        for (const double stay : {300.0, 600.0}) {
          SCOPED_TRACE("lot " + std::to_string(i));
          const LotFamilyParams& p = lots[i++];
          EXPECT_EQ(p.layout, layout);
          EXPECT_EQ(p.maneuver, "whole_lot");
          EXPECT_EQ(p.arrivals_per_hour, arrivals);
          EXPECT_EQ(p.simulated_s, simulated);
          EXPECT_EQ(p.mean_stay_s, stay);
          EXPECT_EQ(p.seed, 2u);
        }
}

TEST(ExpandFamily, TheFirstListVariesSlowestAndUnsetParametersKeepTheirDefault) {
  LotFamilyGrid g;
  g.layout = {"angled", "parallel"};
  g.occupancy = {0.2, 0.5, 0.8};
  g.traffic_per_hour = {0, 120};
  const std::vector<LotFamilyParams> lots = expandFamily(g, 4);
  ASSERT_EQ(lots.size(), 12u);
  const LotFamilyParams d;
  std::size_t i = 0;
  for (const std::string layout : {"angled", "parallel"})
    for (const double occupancy : {0.2, 0.5, 0.8})
      for (const double traffic : {0.0, 120.0}) {
        SCOPED_TRACE("lot " + std::to_string(i));
        const LotFamilyParams& p = lots[i++];
        EXPECT_EQ(p.layout, layout);
        EXPECT_EQ(p.occupancy, occupancy);
        EXPECT_EQ(p.traffic_per_hour, traffic);
        EXPECT_EQ(p.rows, d.rows);
        EXPECT_EQ(p.spaces_per_row, d.spaces_per_row);
        EXPECT_EQ(p.aisle_width_m, d.aisle_width_m);
        EXPECT_EQ(p.maneuver, d.maneuver);
        EXPECT_EQ(p.seed, 4u);
      }
}

TEST(ExpandFamily, EveryListIsACrossedDimension) {
  // Two values for each of the eleven lists: 2^11 lots, all different,
  // nested in this order: layout, rows, spaces, width, length, aisle,
  // occupancy, goal, maneuver, traffic, traffic direction.
  LotFamilyGrid g;
  g.layout = {"perpendicular", "angled"};
  g.rows = {1, 2};
  g.spaces_per_row = {4, 8};
  g.space_width_m = {2.5, 2.7};
  g.space_length_m = {5.0, 5.5};
  g.aisle_width_m = {6.0, 7.0};
  g.occupancy = {0.1, 0.9};
  g.goal_space = {0, 3};
  g.maneuver = {"park_in", "park_out"};
  g.traffic_per_hour = {0, 60};
  g.traffic_direction = {"opposite", "same"};
  const std::vector<LotFamilyParams> lots = expandFamily(g, 1);
  ASSERT_EQ(lots.size(), 2048u);
  std::set<std::tuple<std::string, int, int, double, double, double, double, int, std::string, double, std::string>>
      distinct;
  for (const LotFamilyParams& p : lots)
    distinct.insert({p.layout, p.rows, p.spaces_per_row, p.space_width_m, p.space_length_m, p.aisle_width_m,
                     p.occupancy, p.goal_space, p.maneuver, p.traffic_per_hour, p.traffic_direction});
  EXPECT_EQ(distinct.size(), 2048u);
  // The last list varies fastest, the first slowest; each one in between
  // flips at its own power of two.
  EXPECT_EQ(lots[0].traffic_direction, "opposite");
  EXPECT_EQ(lots[1].traffic_direction, "same");
  EXPECT_EQ(lots[1].traffic_per_hour, 0.0);
  EXPECT_EQ(lots[2].traffic_per_hour, 60.0);
  EXPECT_EQ(lots[3].maneuver, "park_in");
  EXPECT_EQ(lots[4].maneuver, "park_out");
  EXPECT_EQ(lots[7].goal_space, 0);
  EXPECT_EQ(lots[8].goal_space, 3);
  EXPECT_EQ(lots[16].occupancy, 0.9);
  EXPECT_EQ(lots[32].aisle_width_m, 7.0);
  EXPECT_EQ(lots[64].space_length_m, 5.5);
  EXPECT_EQ(lots[128].space_width_m, 2.7);
  EXPECT_EQ(lots[256].spaces_per_row, 8);
  EXPECT_EQ(lots[512].rows, 2);
  EXPECT_EQ(lots[1023].layout, "perpendicular");
  EXPECT_EQ(lots[1024].layout, "angled");
  EXPECT_EQ(lots[1023].rows, 2);
  EXPECT_EQ(lots[1024].rows, 1);
}

}  // namespace
}  // namespace hypark
