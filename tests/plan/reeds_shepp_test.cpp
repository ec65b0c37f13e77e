#include "plan/reeds_shepp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hypark {
namespace {

constexpr double kPi = std::numbers::pi;

Pose2 randomPose(std::mt19937_64& rng, double half_extent) {
  std::uniform_real_distribution<double> pos(-half_extent, half_extent);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  const double x = pos(rng);
  const double y = pos(rng);
  return {x, y, normalizeAngle(ang(rng))};
}

int countCusps(const Path& p) {
  int cusps = 0;
  for (std::size_t i = 1; i < p.size(); ++i) cusps += p.segments()[i].gear != p.segments()[i - 1].gear ? 1 : 0;
  return cusps;
}

double positionError(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }
double headingError(const Pose2& a, const Pose2& b) { return std::abs(normalizeAngle(a.theta - b.theta)); }

// Structural checks every Reeds–Shepp path must pass, whatever word it is.
void expectWellFormed(const Path& p, const Pose2& from, const Pose2& to, double r) {
  if (p.empty()) {
    EXPECT_NEAR(positionError(from, to), 0.0, 1e-6);
    EXPECT_NEAR(headingError(from, to), 0.0, 1e-6);
    return;
  }
  EXPECT_NEAR(positionError(p.start(), from), 0.0, 1e-12);
  EXPECT_NEAR(positionError(p.end(), to), 0.0, 1e-6);
  EXPECT_NEAR(headingError(p.end(), to), 0.0, 1e-6);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Pose2 a = p.segments()[i].end();
    const Pose2 b = p.segments()[i + 1].start;
    EXPECT_NEAR(positionError(a, b), 0.0, 1e-9);
    EXPECT_NEAR(headingError(a, b), 0.0, 1e-9);
  }
  for (const Segment& s : p.segments()) {
    EXPECT_GT(s.length_m, 0.0);
    const double k = std::abs(s.curvature);
    if (k != 0.0) {
      EXPECT_NEAR(k, 1.0 / r, 1e-12);
    }
  }
}

class ReedsSheppRandom : public ::testing::TestWithParam<double> {};

TEST_P(ReedsSheppRandom, ShortestEndsAtGoalAndIsMinimumOfCandidates) {
  const double r = GetParam();
  std::mt19937_64 rng(20240611);
  for (int i = 0; i < 2000; ++i) {
    const Pose2 from = randomPose(rng, 20.0);
    const Pose2 to = randomPose(rng, 20.0);
    SCOPED_TRACE(testing::Message() << "pair " << i << " from (" << from.x << ", " << from.y << ", " << from.theta
                                    << ") to (" << to.x << ", " << to.y << ", " << to.theta << ")");
    const Path best = reedsSheppShortest(from, to, r);
    expectWellFormed(best, from, to, r);

    const std::vector<Path> candidates = reedsSheppCandidates(from, to, r);
    ASSERT_FALSE(candidates.empty());
    double min_len = std::numeric_limits<double>::infinity();
    for (const Path& c : candidates) {
      expectWellFormed(c, from, to, r);
      min_len = std::min(min_len, c.length());
    }
    EXPECT_NEAR(best.length(), min_len, 1e-9);
    EXPECT_NEAR(reedsSheppLength(from, to, r), best.length(), 1e-9);
    EXPECT_GE(best.length(), distance(from, to) - 1e-9);
    if (testing::Test::HasFailure()) return;  // one broken pair says enough
  }
}

TEST_P(ReedsSheppRandom, SymmetricInDirection) {
  const double r = GetParam();
  std::mt19937_64 rng(7);
  for (int i = 0; i < 2000; ++i) {
    const Pose2 a = randomPose(rng, 20.0);
    const Pose2 b = randomPose(rng, 20.0);
    EXPECT_NEAR(reedsSheppShortest(a, b, r).length(), reedsSheppShortest(b, a, r).length(), 1e-9) << "pair " << i;
  }
}

// A goal micrometres ahead of a 5 m car, nearly straight (the fuzzer's case,
// scaled down from a 1e9 m radius): one way round got a 2.4x longer loop
// because rounding put the straight word a hair outside a fixed sign test.
TEST(ReedsShepp, SymmetricForAGoalMuchNearerThanARadius) {
  const double r = 5.0;
  const double scale = r / 992187499.40116739;
  const Pose2 a{-4.6566128730773926e-08 * scale, -6.5025000000000002e-08 * scale, 1.7180164000000002e-08};
  const Pose2 b{750.0 * scale, 0.0, 0.0};
  const double there = reedsSheppLength(a, b, r);
  const double back = reedsSheppLength(b, a, r);
  EXPECT_NEAR(there, back, 1e-8);
  EXPECT_LT(there, 1.01 * distance(a, b));
  const Path path = reedsSheppShortest(a, b, r);
  EXPECT_LT(std::hypot(path.end().x - b.x, path.end().y - b.y), 1e-12);
}

TEST_P(ReedsSheppRandom, TriangleInequality) {
  const double r = GetParam();
  std::mt19937_64 rng(11);
  for (int i = 0; i < 2000; ++i) {
    // Small boxes make the short, cusp-rich words compete.
    const double extent = i % 2 == 0 ? 20.0 : 2.0 * r;
    const Pose2 a = randomPose(rng, extent);
    const Pose2 b = randomPose(rng, extent);
    const Pose2 c = randomPose(rng, extent);
    EXPECT_LE(reedsSheppLength(a, c, r), reedsSheppLength(a, b, r) + reedsSheppLength(b, c, r) + 1e-9)
        << "triple " << i;
  }
}

// Any path the car can drive (pieces with |κ| <= 1/r, either gear) bounds the
// Reeds–Shepp distance from above: this is where a missing word would show.
TEST_P(ReedsSheppRandom, NoLongerThanAnyDrivablePath) {
  const double r = GetParam();
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<int> pieces(1, 6);
  std::uniform_real_distribution<double> len(0.0, 2.5 * r);
  std::uniform_real_distribution<double> kappa(-1.0 / r, 1.0 / r);
  std::uniform_int_distribution<int> kind(0, 3);
  std::bernoulli_distribution reverse(0.4);
  for (int i = 0; i < 3000; ++i) {
    Path driven;
    Pose2 pose = randomPose(rng, 10.0);
    const Pose2 start = pose;
    const int n = pieces(rng);
    for (int k = 0; k < n; ++k) {
      const int type = kind(rng);
      const double curvature = type == 0 ? 0.0 : type == 1 ? 1.0 / r : type == 2 ? -1.0 / r : kappa(rng);
      const Segment s{pose, len(rng), curvature, reverse(rng) ? Gear::Reverse : Gear::Forward};
      driven.append(s);
      pose = s.end();
    }
    EXPECT_LE(reedsSheppLength(start, pose, r), driven.length() + 1e-9) << "path " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(ReedsShepp, ReedsSheppRandom, ::testing::Values(3.0, 1.0));

TEST(ReedsShepp, ForwardStraight) {
  const Pose2 from{1.0, 2.0, 0.3};
  const Pose2 to{1.0 + 7.0 * std::cos(0.3), 2.0 + 7.0 * std::sin(0.3), 0.3};
  const Path p = reedsSheppShortest(from, to, 3.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p.length(), 7.0, 1e-12);
  EXPECT_EQ(p.segments()[0].gear, Gear::Forward);
  EXPECT_EQ(p.segments()[0].curvature, 0.0);
  EXPECT_NEAR(positionError(p.end(), to), 0.0, 1e-12);
}

TEST(ReedsShepp, ReverseStraight) {
  const Pose2 from{0.0, 0.0, 1.0};
  const Pose2 to{-5.0 * std::cos(1.0), -5.0 * std::sin(1.0), 1.0};
  const Path p = reedsSheppShortest(from, to, 3.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p.length(), 5.0, 1e-12);
  EXPECT_EQ(p.segments()[0].gear, Gear::Reverse);
  EXPECT_EQ(p.segments()[0].curvature, 0.0);
  EXPECT_NEAR(positionError(p.end(), to), 0.0, 1e-12);
}

TEST(ReedsShepp, QuarterCircleLeftForward) {
  const double r = 3.0;
  const Path p = reedsSheppShortest({0.0, 0.0, 0.0}, {r, r, kPi / 2}, r);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p.length(), kPi / 2 * r, 1e-12);
  EXPECT_NEAR(p.segments()[0].curvature, 1.0 / r, 1e-15);
  EXPECT_EQ(p.segments()[0].gear, Gear::Forward);
  EXPECT_NEAR(positionError(p.end(), {r, r, kPi / 2}), 0.0, 1e-12);
  EXPECT_NEAR(headingError(p.end(), {r, r, kPi / 2}), 0.0, 1e-12);
}

// Backing out of the same quarter circle: a left steer in reverse turns
// clockwise, from heading π/2 back to 0.
TEST(ReedsShepp, QuarterCircleLeftReverse) {
  const double r = 3.0;
  const Pose2 from{r, r, kPi / 2};
  const Pose2 to{0.0, 0.0, 0.0};
  const Path p = reedsSheppShortest(from, to, r);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p.length(), kPi / 2 * r, 1e-12);
  EXPECT_NEAR(p.segments()[0].curvature, 1.0 / r, 1e-15);
  EXPECT_EQ(p.segments()[0].gear, Gear::Reverse);
  EXPECT_NEAR(positionError(p.end(), to), 0.0, 1e-12);
  EXPECT_NEAR(headingError(p.end(), to), 0.0, 1e-12);
}

// The mirror image: a quarter circle to the right, reversing, is a right steer
// (κ = −1/r) that turns counter-clockwise.
TEST(ReedsShepp, QuarterCircleRightReverse) {
  const double r = 2.0;
  const Pose2 to{-r, -r, kPi / 2};
  const Path p = reedsSheppShortest({0.0, 0.0, 0.0}, to, r);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p.length(), kPi / 2 * r, 1e-12);
  EXPECT_NEAR(p.segments()[0].curvature, -1.0 / r, 1e-15);
  EXPECT_EQ(p.segments()[0].gear, Gear::Reverse);
  EXPECT_NEAR(positionError(p.end(), to), 0.0, 1e-12);
}

TEST(ReedsShepp, SamePoseIsEmpty) {
  const Pose2 a{3.0, -4.0, 2.0};
  const Path p = reedsSheppShortest(a, a, 3.0);
  EXPECT_NEAR(p.length(), 0.0, 1e-12);
  EXPECT_TRUE(p.empty());
}

TEST(ReedsShepp, HeadingFlipInPlaceNeedsACusp) {
  for (const double r : {1.0, 3.0}) {
    const Pose2 from{0.0, 0.0, 0.0};
    const Pose2 to{0.0, 0.0, kPi};
    const Path p = reedsSheppShortest(from, to, r);
    expectWellFormed(p, from, to, r);
    // Turning by π takes at least π·r of arc, and C|C|C with three arcs of π/3
    // (an equilateral triangle of circle centres) attains it.
    EXPECT_NEAR(p.length(), kPi * r, 1e-9);
    EXPECT_GE(countCusps(p), 1);
    double best_ccc = std::numeric_limits<double>::infinity();
    for (const Path& c : reedsSheppCandidates(from, to, r)) {
      const bool all_arcs =
          std::none_of(c.segments().begin(), c.segments().end(), [](const Segment& s) { return s.isLine(); });
      if (all_arcs && c.size() <= 3) best_ccc = std::min(best_ccc, c.length());
    }
    EXPECT_LE(p.length(), best_ccc + 1e-12);
    EXPECT_GT(p.length(), 0.0);
  }
}

TEST(ReedsShepp, LongerThanEuclideanDistance) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = randomPose(rng, 20.0);
    const Pose2 b = randomPose(rng, 20.0);
    EXPECT_GE(reedsSheppLength(a, b, 3.0), distance(a, b) - 1e-9);
  }
}

TEST(ReedsShepp, InvariantUnderRigidMotion) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = randomPose(rng, 20.0);
    const Pose2 b = randomPose(rng, 20.0);
    const Pose2 frame = randomPose(rng, 50.0);
    const double base = reedsSheppLength(a, b, 3.0);
    EXPECT_NEAR(reedsSheppLength(toGlobal(frame, a), toGlobal(frame, b), 3.0), base, 1e-9) << "pair " << i;
  }
}

TEST(ReedsShepp, ScalesWithRadius) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 1000; ++i) {
    const Pose2 a = randomPose(rng, 20.0);
    const Pose2 b = randomPose(rng, 20.0);
    const Pose2 a2{2.0 * a.x, 2.0 * a.y, a.theta};
    const Pose2 b2{2.0 * b.x, 2.0 * b.y, b.theta};
    EXPECT_NEAR(reedsSheppLength(a2, b2, 6.0), 2.0 * reedsSheppLength(a, b, 3.0), 1e-9) << "pair " << i;
  }
}

// The header promises 1e-9 for inputs of size ~100 m; hold it to that.
TEST(ReedsShepp, EndsAtGoalTightlyForHundredMetreInputs) {
  std::mt19937_64 rng(8);
  double worst_pos = 0.0;
  double worst_heading = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const Pose2 a = randomPose(rng, 100.0);
    const Pose2 b = randomPose(rng, 100.0);
    const Path p = reedsSheppShortest(a, b, 3.0);
    worst_pos = std::max(worst_pos, positionError(p.end(), b));
    worst_heading = std::max(worst_heading, headingError(p.end(), b));
  }
  EXPECT_NEAR(worst_pos, 0.0, 1e-9);
  EXPECT_NEAR(worst_heading, 0.0, 1e-9);
}

// The word shape as seen from the segments: C = arc, S = line, | = cusp.
std::string shape(const Path& p) {
  std::string s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (i > 0 && p.segments()[i].gear != p.segments()[i - 1].gear) s += '|';
    s += p.segments()[i].isLine() ? 'S' : 'C';
  }
  return s;
}

// Each of the nine word classes of the paper is the unique shortest somewhere
// near the start; a class that never wins is a missing or broken formula.
TEST(ReedsShepp, EveryWordClassWinsSomewhere) {
  std::mt19937_64 rng(12);
  std::map<std::string, int> wins;
  for (int i = 0; i < 20000; ++i) {
    const Pose2 goal = randomPose(rng, 4.0);
    ++wins[shape(reedsSheppShortest({0.0, 0.0, 0.0}, goal, 1.0))];
  }
  for (const char* cls : {"CSC", "C|C|C", "C|CC", "CC|C", "CC|CC", "C|CC|C", "C|CSC", "CSC|C", "C|CSC|C"}) {
    EXPECT_GE(wins[cls], 20) << cls;
  }
}

// Paths shaped like the cusp-rich words, with arbitrary parameters, are
// drivable, so none may beat the Reeds–Shepp length.
TEST(ReedsShepp, NoLongerThanCuspRichDrivablePaths) {
  const double r = 2.0;
  const double k = 1.0 / r;
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> arc(0.0, kPi / 2 * r);
  std::uniform_real_distribution<double> line(0.0, 3.0 * r);
  std::bernoulli_distribution coin(0.5);
  for (int i = 0; i < 3000; ++i) {
    const double side = coin(rng) ? 1.0 : -1.0;                  // reflect
    const Gear fwd = coin(rng) ? Gear::Forward : Gear::Reverse;  // timeflip
    const Gear rev = opposite(fwd);
    const double t = arc(rng);
    const double u = arc(rng);
    const double v = arc(rng);
    const double q = kPi / 2 * r;
    std::vector<std::vector<std::pair<double, double>>> shapes;  // (length, curvature) per piece; gear below
    std::vector<std::vector<Gear>> gears;
    shapes.push_back({{t, k}, {u, -k}, {u, k}, {v, -k}});  // CCu|CuC
    gears.push_back({fwd, fwd, rev, rev});
    shapes.push_back({{t, k}, {u, -k}, {u, k}, {v, -k}});  // C|CuCu|C
    gears.push_back({fwd, rev, rev, fwd});
    shapes.push_back({{t, k}, {q, -k}, {line(rng), 0.0}, {q, k}, {v, -k}});  // C|C(π/2)SC(π/2)|C
    gears.push_back({fwd, rev, rev, rev, fwd});
    shapes.push_back({{t, k}, {q, -k}, {line(rng), 0.0}, {v, k}});  // C|C(π/2)SC
    gears.push_back({fwd, rev, rev, rev});
    for (std::size_t w = 0; w < shapes.size(); ++w) {
      Path driven;
      const Pose2 start{0.5, -1.0, 0.25};
      Pose2 pose = start;
      for (std::size_t j = 0; j < shapes[w].size(); ++j) {
        const Segment s{pose, shapes[w][j].first, side * shapes[w][j].second, gears[w][j]};
        driven.append(s);
        pose = s.end();
      }
      EXPECT_LE(reedsSheppLength(start, pose, r), driven.length() + 1e-9) << "sample " << i << " shape " << w;
    }
  }
}

TEST(ReedsShepp, RejectsBadInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Pose2 ok{0.0, 0.0, 0.0};
  const Pose2 goal{5.0, 1.0, 0.5};
  EXPECT_THROW(reedsSheppShortest(ok, goal, 0.0), std::invalid_argument);
  EXPECT_THROW(reedsSheppShortest(ok, goal, -1.0), std::invalid_argument);
  EXPECT_THROW(reedsSheppShortest(ok, goal, nan), std::invalid_argument);
  EXPECT_THROW(reedsSheppShortest(ok, goal, inf), std::invalid_argument);
  EXPECT_THROW(reedsSheppShortest({nan, 0.0, 0.0}, goal, 3.0), std::invalid_argument);
  EXPECT_THROW(reedsSheppShortest(ok, {5.0, inf, 0.0}, 3.0), std::invalid_argument);
  EXPECT_THROW(reedsSheppShortest(ok, {5.0, 1.0, nan}, 3.0), std::invalid_argument);
  EXPECT_THROW(reedsSheppCandidates(ok, goal, 0.0), std::invalid_argument);
  EXPECT_THROW(reedsSheppLength(ok, {inf, 0.0, 0.0}, 3.0), std::invalid_argument);
  // Finite, but the squared distance in radii overflows: there was no word
  // left and the "shortest path" came back empty (found by fuzzing).
  EXPECT_THROW(reedsSheppShortest({1.7e242, 0.0, 0.0}, goal, 3.0), std::invalid_argument);
  EXPECT_THROW(reedsSheppShortest({1e145, 0.0, 0.0}, goal, 1e-10), std::invalid_argument);
  // A subnormal radius is > 0, but 1/r is infinite.
  EXPECT_THROW(reedsSheppShortest(ok, goal, 5e-321), std::invalid_argument);
  try {
    reedsSheppShortest(ok, goal, -2.5);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("turning_radius_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-2.5"), std::string::npos) << e.what();
  }
  try {
    reedsSheppShortest({0.0, nan, 0.0}, goal, 3.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("from.y"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hypark
