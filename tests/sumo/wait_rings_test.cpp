#include "sumo/wait_rings.h"

#include <gtest/gtest.h>

namespace hypark {
namespace {

using Ring = std::set<std::string>;

// Two cars each held by the other are one ring; a third held by one of them
// waits behind it and is in none; a car held by a SUMO driver is in none.
TEST(WaitRings, TwoCarsHeldByEachOtherAreARingAndTheCarBehindIsNot) {
  const auto rings = waitRings({{"a", "b"}, {"b", "a"}, {"c", "a"}, {"d", "traffic.1"}});
  ASSERT_EQ(rings.size(), 2u);
  EXPECT_EQ(rings.at("a"), (Ring{"a", "b"}));
  EXPECT_EQ(rings.at("b"), (Ring{"a", "b"}));
  EXPECT_FALSE(rings.count("c"));
  EXPECT_FALSE(rings.count("d"));
}

// Three cars in a circle are one ring; a chain that ends at a free car is none.
TEST(WaitRings, ACircleOfThreeIsOneRingAndAChainIsNone) {
  const auto rings = waitRings({{"a", "b"}, {"b", "c"}, {"c", "a"}, {"x", "y"}, {"y", "z"}, {"z", ""}});
  EXPECT_EQ(rings.size(), 3u);
  EXPECT_EQ(rings.at("c"), (Ring{"a", "b", "c"}));
  EXPECT_FALSE(rings.count("x"));
  EXPECT_TRUE(waitRings({}).empty());
  EXPECT_TRUE(waitRings({{"a", "a"}}).count("a"));  // held by its own shadow: a ring of one
}

}  // namespace
}  // namespace hypark
