#include "io/tpcap_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "io/input_error.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

/// The numbers of a TPCAP file, read independently of the reader under test.
std::vector<double> rawNumbers(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::vector<double> v;
  std::string tok;
  while (std::getline(ss, tok, ','))
    if (tok.find_first_not_of(" \t\r\n") != std::string::npos) v.push_back(std::stod(tok));
  return v;
}

/// The error message of parseTpcap(text), or "" when it does not throw.
std::string errorOf(const std::string& text, const std::string& source = "bad/Test.csv") {
  try {
    parseTpcap(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Start (0,0,0), goal (5,0,0), one unit square. V[8] is its vertex count,
// V[9..16] its coordinates.
const std::string kSquare = "0,0,0,5,0,0,1,4,1,1,2,1,2,2,1,2";

TEST(TpcapReader, ReadsAllTenPublicCasesAsDeclared) {
  for (int n = 1; n <= 10; ++n) {
    SCOPED_TRACE("Case" + std::to_string(n));
    const std::string path = test::tpcapCase(n);
    const PlanProblem p = readTpcapFile(path);
    const std::vector<double> v = rawNumbers(path);
    ASSERT_GE(v.size(), 7u);
    EXPECT_EQ(p.name, "Case" + std::to_string(n));
    EXPECT_EQ(p.start.x, v[0]);
    EXPECT_EQ(p.start.y, v[1]);
    EXPECT_EQ(p.start.theta, normalizeAngle(v[2]));
    EXPECT_EQ(p.goal.x, v[3]);
    EXPECT_EQ(p.goal.y, v[4]);
    EXPECT_EQ(p.goal.theta, normalizeAngle(v[5]));
    EXPECT_GT(p.start.theta, -std::numbers::pi);
    EXPECT_LE(p.start.theta, std::numbers::pi);
    EXPECT_EQ(p.world.bounds.min_x, std::min(v[0], v[3]) - 10.0);
    EXPECT_EQ(p.world.bounds.max_x, std::max(v[0], v[3]) + 10.0);
    EXPECT_EQ(p.world.bounds.min_y, std::min(v[1], v[4]) - 10.0);
    EXPECT_EQ(p.world.bounds.max_y, std::max(v[1], v[4]) + 10.0);
    EXPECT_EQ(p.car.wheelbase_m, CarModel{}.wheelbase_m);

    const auto m = static_cast<std::size_t>(v[6]);
    ASSERT_EQ(p.world.obstacles.size(), m);
    std::size_t at = 7 + m;
    for (std::size_t i = 0; i < m; ++i) {
      const Obstacle& o = p.world.obstacles[i];
      EXPECT_EQ(o.id, "obstacle_" + std::to_string(i + 1));
      EXPECT_EQ(o.kind, ObstacleKind::Polygon);
      ASSERT_EQ(o.points.size(), static_cast<std::size_t>(v[7 + i]));
      for (const Point2& q : o.points) {
        EXPECT_EQ(q.x, v[at++]);
        EXPECT_EQ(q.y, v[at++]);
      }
    }
    EXPECT_EQ(at, v.size());
  }
}

TEST(TpcapReader, ObstacleCountsMatchTheReadme) {
  EXPECT_EQ(readTpcapFile(test::tpcapCase(4)).world.obstacles.size(), 33u);
  EXPECT_EQ(readTpcapFile(test::tpcapCase(5)).world.obstacles.size(), 53u);
  EXPECT_EQ(readTpcapFile(test::tpcapCase(9)).world.obstacles.size(), 2u);
}

TEST(TpcapReader, NormalisesHeadingsOutsideTheHalfOpenRange) {
  const PlanProblem p = parseTpcap("0,0,7,5,0,-3.5,0", "x.csv");
  EXPECT_DOUBLE_EQ(p.start.theta, 7.0 - 2.0 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(p.goal.theta, -3.5 + 2.0 * std::numbers::pi);
  EXPECT_TRUE(p.world.obstacles.empty());
}

TEST(TpcapReader, NameIsTheFileStem) { EXPECT_EQ(parseTpcap(kSquare, "/some/dir/Case42.csv").name, "Case42"); }

TEST(TpcapReader, AcceptsTrailingWhitespaceCommaAndSpaces) {
  for (const std::string& text : std::vector<std::string>{
           kSquare + "\n", kSquare + "\r\n", kSquare + ",", kSquare + ",\n  ",
           "  0, 0 ,0,5,0,0,1,4,1,1,2,1,2,2,1,2\t\n", "+0,0,0,5e0,0,0,1,4,1,1,2,1,2,2,1,2", "\xEF\xBB\xBF" + kSquare}) {
    SCOPED_TRACE(text);
    const PlanProblem p = parseTpcap(text, "ok.csv");
    ASSERT_EQ(p.world.obstacles.size(), 1u);
    EXPECT_EQ(p.world.obstacles[0].points.size(), 4u);
    EXPECT_EQ(p.goal.x, 5.0);
  }
}

TEST(TpcapReader, AcceptsPolygonsFarFromTheOrigin) {
  const PlanProblem p = parseTpcap(
      "1e9,2e9,0,1000000005,2e9,0,1,4,1000000001,2000000001,1000000002,2000000001,1000000002,2000000002,"
      "1000000001,2000000002",
      "far.csv");
  EXPECT_EQ(p.world.obstacles.size(), 1u);
}

TEST(TpcapReader, DropsRepeatedVerticesAndCountsThem) {
  // obstacle_1 repeats vertex 2 and closes its ring, obstacle_2 is clean,
  // obstacle_3 closes its ring twice.
  const std::string text =
      "0,0,0,5,0,0,3,6,3,6,"
      "1,1,2,1,2,1,2,2,1,2,1,1,"
      "3,3,4,3,4,4,"
      "6,6,7,6,7,7,6,6,6,6,6,6";
  DroppedVertices dropped;
  const PlanProblem p = parseTpcap(text, "dup.csv", &dropped);
  ASSERT_EQ(p.world.obstacles.size(), 3u);
  EXPECT_EQ(p.world.obstacles[0].points, (std::vector<Point2>{{1, 1}, {2, 1}, {2, 2}, {1, 2}}));
  EXPECT_EQ(p.world.obstacles[1].points.size(), 3u);
  EXPECT_EQ(p.world.obstacles[2].points, (std::vector<Point2>{{6, 6}, {7, 6}, {7, 7}}));
  EXPECT_EQ(dropped.vertices, 5u);
  EXPECT_EQ(dropped.polygons, 2u);
  EXPECT_EQ(droppedVerticesNote("dup.csv", dropped), "dup.csv: 5 repeated vertices dropped in 2 polygons");
  // Without a counter the result is the same.
  EXPECT_EQ(parseTpcap(text, "dup.csv").world.obstacles[0].points, p.world.obstacles[0].points);
}

TEST(TpcapReader, ThePublicCasesHaveNoRepeatedVertices) {
  for (int n = 1; n <= 10; ++n) {
    DroppedVertices dropped;
    readTpcapFile(test::tpcapCase(n), &dropped);
    EXPECT_EQ(dropped.vertices, 0u) << "Case" << n;
  }
}

struct Malformed {
  const char* what;
  std::string text;
  std::vector<std::string> must_contain;
};

class TpcapMalformed : public testing::TestWithParam<Malformed> {};

TEST_P(TpcapMalformed, ThrowsInputErrorNamingSourceAndPosition) {
  const Malformed& c = GetParam();
  const std::string msg = errorOf(c.text);
  ASSERT_FALSE(msg.empty()) << "accepted: " << c.text;
  EXPECT_NE(msg.find("bad/Test.csv"), std::string::npos) << msg;
  for (const std::string& s : c.must_contain) EXPECT_NE(msg.find(s), std::string::npos) << msg << "\nlacks: " << s;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "message is not one line: " << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TpcapMalformed,
    testing::Values(
        Malformed{"truncated", "0,0,0,5,0,0,1,4,1,1,2,1,2,2,1", {"expected 16 numbers", "found 15", "V[16]"}},
        Malformed{"truncated in the header", "0,0,0,5", {"found 4", "V[5]"}},
        Malformed{"truncated in the counts", "0,0,0,5,0,0,3,4", {"V[7]", "3 obstacles", "V[9]"}},
        Malformed{"extra numbers", kSquare + ",7,8", {"expected 16 numbers", "found 18", "V[17]"}},
        Malformed{"NaN", "0,0,0,5,nan,0,1,4,1,1,2,1,2,2,1,2", {"V[5]", "'nan'"}},
        Malformed{"infinity", "0,0,0,5,0,0,1,4,1,1,2,1,2,inf,1,2", {"V[14]", "'inf'"}},
        Malformed{"out of range", "0,0,0,5,0,0,1,4,1,1,2,1,2,1e999,1,2", {"V[14]", "'1e999'"}},
        Malformed{"not a number", "0,0,abc,5,0,0,1,4,1,1,2,1,2,2,1,2", {"V[3]", "'abc'", "not a number"}},
        Malformed{"number with junk", "0,0,0,5,0,0,1,4,1,1,2,1,2,2,1,2x", {"V[16]", "'2x'"}},
        Malformed{"empty value", "0,0,0,5,,0,1,4,1,1,2,1,2,2,1,2", {"V[5]", "empty"}},
        Malformed{"vertex count 2", "0,0,0,5,0,0,1,2,1,1,2,1", {"V[8]", "obstacle_1", ">= 3", "got 2"}},
        Malformed{"vertex count not an integer", "0,0,0,5,0,0,1,3.5,1,1,2,1,2,2", {"V[8]", "3.5"}},
        Malformed{"negative obstacle count", "0,0,0,5,0,0,-1", {"V[7]", "non-negative integer"}},
        Malformed{"fractional obstacle count", "0,0,0,5,0,0,0.5", {"V[7]", "0.5"}},
        Malformed{"self-intersecting bow-tie",
                  "0,0,0,5,0,0,1,4,0,0,2,2,2,0,0,2",
                  {"obstacle_1", "V[9..16]", "self-intersecting"}},
        Malformed{"zero area", "0,0,0,5,0,0,1,3,0,0,1,1,2,2", {"obstacle_1", "V[9..14]", "zero area"}},
        // Repeats are dropped (see DropsRepeatedVertices): what is left is 2 points.
        Malformed{"two distinct points after the repeats",
                  "0,0,0,5,0,0,1,4,1,1,2,1,2,1,1,1",
                  {"obstacle_1", "V[9..16]", "has 2 distinct points, a polygon needs at least 3"}},
        Malformed{"one distinct point", "0,0,0,5,0,0,1,3,1,1,1,1,1,1", {"obstacle_1", "has 1 distinct point,"}},
        Malformed{"second obstacle bad",
                  "0,0,0,5,0,0,2,4,3,1,1,2,1,2,2,1,2,0,0,1,1,2,2",
                  {"obstacle_2", "V[18..23]", "zero area"}},
        // Found by fuzzing: 1e200 ± 10 is 1e200, so the workspace was a line.
        Malformed{"too far from the origin for the margin", "1e200,0,0,1e200,5,0,0", {"V[1]..V[5]", "margin"}},
        Malformed{"empty", "", {"empty"}}, Malformed{"whitespace only", " \n\t\n", {"empty"}}),
    [](const testing::TestParamInfo<Malformed>& info) {
      std::string name;
      for (const char ch : std::string(info.param.what))
        name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

TEST(TpcapReader, MissingFileIsAnInputErrorNamingIt) {
  try {
    readTpcapFile("/nonexistent/dir/Case99.csv");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/Case99.csv"), std::string::npos) << e.what();
  }
}

TEST(TpcapReader, DirectoryIsAnInputError) {
  EXPECT_THROW(readTpcapFile(std::filesystem::temp_directory_path().string()), InputError);
}

TEST(TpcapReader, ErrorsFromAFileNameTheFile) {
  const std::filesystem::path f =
      std::filesystem::temp_directory_path() / ("hypark_tpcap_" + std::to_string(::getpid()) + ".csv");
  std::ofstream(f) << "0,0,0,5,0,0,1,4,1,1,2,1,2,2,1";
  try {
    readTpcapFile(f.string());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(f);
}

TEST(TpcapCaseFiles, ListsEveryCaseOfAFolderInNumericOrder) {
  const auto dir = std::filesystem::temp_directory_path() / ("tpcap_cases_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* f : {"Case10.csv", "Case2.csv", "Case1.csv", "Casex.csv", "Case3.txt", "notes.csv"})
    std::ofstream(dir / f) << "x";
  const auto cases = tpcapCaseFiles(dir.string());
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[0].first, 1);
  EXPECT_EQ(cases[1].first, 2);
  EXPECT_EQ(cases[2].first, 10);
  EXPECT_EQ(cases[2].second, (dir / "Case10.csv").string());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  try {
    tpcapCaseFiles(dir.string());
    ADD_FAILURE() << "an empty folder must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
  EXPECT_THROW(tpcapCaseFiles(dir.string()), InputError);  // no such folder
  EXPECT_EQ(tpcapCaseFiles(test::tpcapDir()).size(), 10u);
}

}  // namespace
}  // namespace hypark
