#include "io/problem_reader.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "io/input_error.h"
#include "io/tpcap_reader.h"
#include "support/scratch_dir.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;

class ProblemReader : public testing::Test {
 protected:
  /// Writes `text` to dir/name and returns the path.
  std::string file(const std::string& name, const std::string& text) {
    std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }

  /// The message of readProblemFile(path), or "" when it does not throw.
  static std::string errorOf(const std::string& path) {
    try {
      readProblemFile(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  test::ScratchDir scratch_{"hypark_problem"};
  fs::path dir_{scratch_.dir()};
};

PlanProblem sampleProblem() {
  PlanProblem p;
  p.name = "lot_A";
  p.car = CarModel{
      .wheelbase_m = 2.7, .front_overhang_m = 0.9, .rear_overhang_m = 1.0 / 3.0, .width_m = 1.8, .max_steer_rad = 0.61};
  p.start = {1234567890.123456789, -0.1, std::numbers::pi};
  p.goal = {1234567895.5, 1.0 / 7.0, -2.0 / 3.0};
  p.world.obstacles.push_back(
      {ObstacleKind::Polygon, "island", {{1234567880.0, 3.0}, {1234567881.1, 3.0}, {1234567881.1, 4.0 / 3.0}}, 0.0});
  p.world.obstacles.push_back({ObstacleKind::Wall, "kerb", {{1234567870.0, -2.0}, {1234567900.0, -2.0}}, 0.15});
  p.world.obstacles.push_back({ObstacleKind::Car,
                               "parked.3",
                               {{1234567885.0, 5.0}, {1234567889.5, 5.0}, {1234567889.5, 6.8}, {1234567885.0, 6.8}},
                               0.0});
  p.world.bounds = {1234567860.0, -12.5, 1234567910.0 + 1.0 / 3.0, 20.0};
  return p;
}

void expectEqual(const PlanProblem& a, const PlanProblem& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.car.wheelbase_m, b.car.wheelbase_m);
  EXPECT_EQ(a.car.front_overhang_m, b.car.front_overhang_m);
  EXPECT_EQ(a.car.rear_overhang_m, b.car.rear_overhang_m);
  EXPECT_EQ(a.car.width_m, b.car.width_m);
  EXPECT_EQ(a.car.max_steer_rad, b.car.max_steer_rad);
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.goal, b.goal);
  ASSERT_EQ(a.world.obstacles.size(), b.world.obstacles.size());
  for (std::size_t i = 0; i < a.world.obstacles.size(); ++i) {
    EXPECT_EQ(a.world.obstacles[i].kind, b.world.obstacles[i].kind);
    EXPECT_EQ(a.world.obstacles[i].id, b.world.obstacles[i].id);
    EXPECT_EQ(a.world.obstacles[i].points, b.world.obstacles[i].points);
    EXPECT_EQ(a.world.obstacles[i].width_m, b.world.obstacles[i].width_m);
  }
  EXPECT_EQ(a.world.bounds.min_x, b.world.bounds.min_x);
  EXPECT_EQ(a.world.bounds.min_y, b.world.bounds.min_y);
  EXPECT_EQ(a.world.bounds.max_x, b.world.bounds.max_x);
  EXPECT_EQ(a.world.bounds.max_y, b.world.bounds.max_y);
}

TEST_F(ProblemReader, TextRoundTripIsExact) {
  const PlanProblem p = sampleProblem();
  const std::string path = (dir_ / "p.pbtxt").string();
  writeProblemFile(path, p);
  expectEqual(readProblemFile(path), p);
}

TEST_F(ProblemReader, EveryTpcapCaseRoundTrips) {
  for (int n = 1; n <= 10; ++n) {
    SCOPED_TRACE(n);
    const PlanProblem p = readTpcapFile(test::tpcapCase(n));
    const std::string path = (dir_ / ("Case" + std::to_string(n) + ".pbtxt")).string();
    writeProblemFile(path, p);
    expectEqual(readProblemFile(path), p);
  }
}

TEST_F(ProblemReader, MinimalFileGetsDefaults) {
  const std::string path = file("tiny_lot.pbtxt",
                                "# a comment\n"
                                "start { x: 0 y: 0 theta: 7 }\n"
                                "goal { x: 10 y: 2 }\n"
                                "world { obstacles { kind: POLYGON points { x: 3 y: 5 } points { x: 4 y: 5 }\n"
                                "                    points { x: 4 y: 6 } } }\n");
  const PlanProblem p = readProblemFile(path);
  EXPECT_EQ(p.name, "tiny_lot");
  EXPECT_EQ(p.car.wheelbase_m, CarModel{}.wheelbase_m);
  EXPECT_EQ(p.car.width_m, CarModel{}.width_m);
  EXPECT_DOUBLE_EQ(p.start.theta, 7.0 - 2.0 * std::numbers::pi);
  EXPECT_EQ(p.world.bounds.min_x, -10.0);
  EXPECT_EQ(p.world.bounds.min_y, -10.0);
  EXPECT_EQ(p.world.bounds.max_x, 20.0);
  EXPECT_EQ(p.world.bounds.max_y, 16.0);  // the obstacle reaches y = 6
}

TEST_F(ProblemReader, SyntaxErrorNamesFileLineAndColumn) {
  const std::string path = file("broken.pbtxt", "name: \"x\"\nstart { x: 1 y: }\n");
  const std::string msg = errorOf(path);
  EXPECT_NE(msg.find(path + ":2:17:"), std::string::npos) << msg;
}

TEST_F(ProblemReader, UnknownFieldNamesFileLineAndColumn) {
  const std::string path = file("unknown.pbtxt", "start { x: 1 }\ngoal { x: 2 }\n  wheel_base: 3\n");
  const std::string msg = errorOf(path);
  EXPECT_NE(msg.find(path + ":3:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("wheel_base"), std::string::npos) << msg;
}

struct Invalid {
  const char* what;
  std::string text;
  std::string must_contain;
};

class ProblemReaderInvalid : public ProblemReader, public testing::WithParamInterface<Invalid> {};

TEST_P(ProblemReaderInvalid, IsAnInputErrorNamingFileAndField) {
  const std::string path = file("bad.pbtxt", GetParam().text);
  const std::string msg = errorOf(path);
  ASSERT_FALSE(msg.empty()) << "accepted: " << GetParam().text;
  EXPECT_EQ(msg.rfind(path + ":", 0), 0u) << msg;
  EXPECT_NE(msg.find(GetParam().must_contain), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

const std::string kPoses = "start { x: 0 y: 0 } goal { x: 5 y: 0 }\n";
const std::string kTri = "points { x: 1 y: 1 } points { x: 2 y: 1 } points { x: 2 y: 2 }";

INSTANTIATE_TEST_SUITE_P(
    Cases, ProblemReaderInvalid,
    testing::Values(
        Invalid{"no start", "goal { x: 5 }", "start is missing"},
        Invalid{"no goal", "start { x: 5 }", "goal is missing"},
        Invalid{"nan start", "start { x: nan } goal { x: 5 }", "start"},
        Invalid{"inf goal", "start { x: 0 } goal { y: inf }", "goal"},
        Invalid{"negative wheelbase", kPoses + "vehicle { wheelbase_m: -2.8 width_m: 1.9 max_steer_rad: 0.7 }",
                "vehicle.wheelbase_m"},
        Invalid{"partial vehicle", kPoses + "vehicle { wheelbase_m: 2.8 }", "vehicle.width_m"},
        Invalid{"steer too large", kPoses + "vehicle { wheelbase_m: 2.8 width_m: 1.9 max_steer_rad: 2 }",
                "vehicle.max_steer_rad"},
        Invalid{"empty bounds", kPoses + "world { bounds { min_x: 0 max_x: 0 min_y: 0 max_y: 10 } }",
                "world.bounds is empty"},
        Invalid{"nan bounds", kPoses + "world { bounds { min_x: nan max_x: 1 min_y: 0 max_y: 10 } }", "world.bounds"},
        Invalid{"goal outside the bounds", kPoses + "world { bounds { min_x: -1 max_x: 4 min_y: -5 max_y: 5 } }",
                "goal (5, 0) is outside world.bounds [-1, 4] x [-5, 5]"},
        Invalid{"start outside the bounds", kPoses + "world { bounds { min_x: 1 max_x: 9 min_y: -5 max_y: 5 } }",
                "start (0, 0) is outside world.bounds"},
        Invalid{"zero wheelbase", kPoses + "vehicle { wheelbase_m: 0 width_m: 1.9 max_steer_rad: 0.7 }",
                "vehicle.wheelbase_m"},
        Invalid{"zero width", kPoses + "vehicle { wheelbase_m: 2.8 width_m: 0 max_steer_rad: 0.7 }", "vehicle.width_m"},
        Invalid{"steer zero", kPoses + "vehicle { wheelbase_m: 2.8 width_m: 1.9 max_steer_rad: 0 }",
                "vehicle.max_steer_rad"},
        Invalid{"steer exactly 90 degrees",
                kPoses + "vehicle { wheelbase_m: 2.8 width_m: 1.9 max_steer_rad: 1.5707963267948966 }",
                "vehicle.max_steer_rad"},
        Invalid{"inf obstacle vertex", kPoses + "world { obstacles { kind: POLYGON " + kTri + " points { x: inf } } }",
                "point 3"},
        Invalid{"polygon of 2 points",
                kPoses + "world { obstacles { kind: POLYGON id: \"p\" points { x: 1 } "
                         "points { x: 2 } } }",
                "world.obstacles[0] (id \"p\"): has 2 distinct points, a polygon needs at least 3"},
        Invalid{"polygon of 2 distinct points",
                kPoses + "world { obstacles { kind: POLYGON " + kTri +
                    " } obstacles { kind: POLYGON id: \"sliver\" points { x: 1 } points { x: 2 } "
                    "points { x: 2 } points { x: 1 } } }",
                "world.obstacles[1] (id \"sliver\"): has 2 distinct points, a polygon needs at least 3"},
        Invalid{"nan after a repeat",
                kPoses + "world { obstacles { kind: POLYGON points { x: 1 } points { x: 1 } points { x: 2 } "
                         "points { x: nan } } }",
                "point 3 (nan, 0) is not finite"},
        Invalid{"zero-area polygon",
                kPoses + "world { obstacles { kind: POLYGON points { x: 1 } points { x: 2 } points { x: 3 } } }",
                "zero area"},
        Invalid{"bow-tie polygon",
                kPoses + "world { obstacles { kind: POLYGON " + kTri +
                    " } obstacles { kind: POLYGON id: \"bow\" "
                    "points { x: 0 y: 0 } points { x: 2 y: 2 } points { x: 2 y: 0 } points { x: 0 y: 2 } } }",
                "world.obstacles[1] (id \"bow\"): is self-intersecting"},
        Invalid{"nan vertex", kPoses + "world { obstacles { kind: POLYGON " + kTri + " points { x: nan } } }",
                "point 3"},
        Invalid{"nan width", kPoses + "world { obstacles { kind: POLYGON width_m: nan " + kTri + " } }", "width_m"},
        Invalid{"wall of 1 point", kPoses + "world { obstacles { kind: WALL width_m: 0.2 points { x: 1 } } }",
                "has 1 distinct point, a WALL needs at least 2"},
        Invalid{"wall of 1 distinct point",
                kPoses + "world { obstacles { kind: WALL width_m: 0.2 points { x: 1 } points { x: 1 } } }",
                "has 1 distinct point, a WALL needs at least 2"},
        Invalid{"wall without width", kPoses + "world { obstacles { kind: WALL points { x: 1 } points { x: 2 } } }",
                "width_m > 0"},
        Invalid{"car of 3 points", kPoses + "world { obstacles { kind: CAR " + kTri + " } }",
                "has 3 distinct points, a CAR needs exactly 4"},
        Invalid{"unspecified kind", kPoses + "world { obstacles { " + kTri + " } }",
                "world.obstacles[0]: obstacle kind must be"},
        Invalid{"unknown enum", kPoses + "world { obstacles { kind: TREE } }", "TREE"},
        Invalid{"repeated scalar", "start { x: 1 x: 2 } goal { }", "x"}),
    [](const testing::TestParamInfo<Invalid>& info) {
      std::string name;
      for (const char ch : std::string(info.param.what))
        name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

TEST_F(ProblemReader, DropsRepeatedVerticesAndCountsThem) {
  const std::string world =
      "world {\n"
      // a repeat inside and the closing vertex
      "  obstacles { kind: POLYGON id: 'a' points { x: 1 y: 1 } points { x: 2 y: 1 } points { x: 2 y: 1 }\n"
      "              points { x: 2 y: 2 } points { x: 1 y: 1 } }\n"
      "  obstacles { kind: POLYGON id: 'clean' points { x: 10 y: 1 } points { x: 11 y: 1 } points { x: 11 y: 2 } }\n"
      // a car closed twice
      "  obstacles { kind: CAR id: 'c' points { x: 3 y: 3 } points { x: 4 y: 3 } points { x: 4 y: 4 }\n"
      "              points { x: 3 y: 4 } points { x: 3 y: 3 } points { x: 3 y: 3 } }\n"
      // a wall back to its start keeps that point
      "  obstacles { kind: WALL id: 'w' width_m: 0.2 points { x: 5 y: 5 } points { x: 5 y: 5 }\n"
      "              points { x: 8 y: 5 } points { x: 5 y: 5 } }\n"
      "}\n";
  const std::string path = file("dup.pbtxt", kPoses + world);
  DroppedVertices dropped;
  const PlanProblem p = readProblemFile(path, &dropped);
  ASSERT_EQ(p.world.obstacles.size(), 4u);
  EXPECT_EQ(p.world.obstacles[0].points, (std::vector<Point2>{{1, 1}, {2, 1}, {2, 2}}));
  EXPECT_EQ(p.world.obstacles[1].points.size(), 3u);
  EXPECT_EQ(p.world.obstacles[2].points, (std::vector<Point2>{{3, 3}, {4, 3}, {4, 4}, {3, 4}}));
  EXPECT_EQ(p.world.obstacles[3].points, (std::vector<Point2>{{5, 5}, {8, 5}, {5, 5}}));
  EXPECT_EQ(dropped.vertices, 5u);
  EXPECT_EQ(dropped.polygons, 3u);
  EXPECT_EQ(droppedVerticesNote(path, dropped), path + ": 5 repeated vertices dropped in 3 polygons");
}

TEST_F(ProblemReader, MissingFileIsAnInputError) {
  const std::string path = (dir_ / "nope.pbtxt").string();
  const std::string msg = errorOf(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST_F(ProblemReader, UnwritablePathIsAnInputError) {
  EXPECT_THROW(writeProblemFile((dir_ / "no/such/dir/p.pbtxt").string(), sampleProblem()), InputError);
}

TEST(PolygonDefect, DescribesWhatIsWrong) {
  EXPECT_EQ(polygonDefect({{0, 0}, {1, 0}, {1, 1}}), "");
  EXPECT_EQ(polygonDefect({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), "");
  EXPECT_NE(polygonDefect({{0, 0}, {1, 0}}), "");
  EXPECT_NE(polygonDefect({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), "");  // bow-tie
  EXPECT_NE(polygonDefect({{0, 0}, {2, 0}, {1, 0}, {1, 1}}), "");  // folds back on itself
  EXPECT_NE(polygonDefect({{0, 0}, {1, 1}, {3, 3}}), "");          // collinear
  // A repeat left by a caller that did not drop it (the readers do).
  EXPECT_EQ(polygonDefect({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), "repeats vertex 2 (a zero-length edge)");
  // The same square 1e9 m away is judged the same.
  EXPECT_EQ(polygonDefect({{1e9, 1e9}, {1e9 + 1, 1e9}, {1e9 + 1, 1e9 + 1}, {1e9, 1e9 + 1}}), "");
  EXPECT_NE(polygonDefect({{1e9, 1e9}, {1e9 + 1, 1e9 + 1}, {1e9 + 1, 1e9}, {1e9, 1e9 + 1}}), "");
}

}  // namespace
}  // namespace hypark
