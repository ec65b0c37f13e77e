// Input as real data has it: polygons that repeat a vertex, or close their
// ring by repeating the first one, plan as if they were clean, and each
// command says so in exactly one line on stderr per file. A polygon left with
// too few distinct points is still a one-line error naming it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/hypark_command.h"
#include "support/scratch_dir.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

namespace fs = std::filesystem;
using test::CommandRun;
using test::fileText;
using test::runHypark;
using test::tempPath;

/// Case 5: 53 obstacles, planned in well under a second.
constexpr int kCase = 5;

/// The numbers of a TPCAP file, printed back exactly as they were written.
std::vector<std::string> tokens(const std::string& path) {
  std::vector<std::string> out;
  std::stringstream in(fileText(path));
  for (std::string t; std::getline(in, t, ',');) {
    t.erase(0, t.find_first_not_of(" \t\r\n"));
    t.erase(t.find_last_not_of(" \t\r\n") + 1);
    if (!t.empty()) out.push_back(t);
  }
  return out;
}

struct TpcapCase {
  std::vector<std::string> header;  // V[1..6]
  std::vector<std::vector<std::array<std::string, 2>>> polygons;
};

TpcapCase parse(const std::vector<std::string>& v) {
  TpcapCase c;
  c.header.assign(v.begin(), v.begin() + 6);
  const std::size_t m = std::stoul(v[6]);
  std::size_t at = 7 + m;
  for (std::size_t i = 0; i < m; ++i) {
    c.polygons.emplace_back();
    for (std::size_t k = 0; k < std::stoul(v[7 + i]); ++k, at += 2) c.polygons.back().push_back({v[at], v[at + 1]});
  }
  return c;
}

std::string write(const TpcapCase& c) {
  std::string s;
  for (const std::string& h : c.header) s += h + ",";
  s += std::to_string(c.polygons.size());
  for (const auto& p : c.polygons) s += "," + std::to_string(p.size());
  for (const auto& p : c.polygons)
    for (const auto& [x, y] : p) s += "," + x + "," + y;
  return s + "\n";
}

/// Every third polygon repeats its second vertex, every third (shifted) closes
/// its ring, and every third does both twice; returns how many were added.
std::size_t addRepeats(TpcapCase& c, std::size_t& polygons) {
  std::size_t added = 0;
  polygons = 0;
  for (std::size_t i = 0; i < c.polygons.size(); ++i) {
    auto& p = c.polygons[i];
    const auto first = p.front(), second = p[1];
    if (i % 3 == 0) {
      p.insert(p.begin() + 1, second);
      added += 1;
    } else if (i % 3 == 1) {
      p.push_back(first);
      added += 1;
    } else {
      p.insert(p.begin() + 1, {second, second});
      p.insert(p.end(), {first, first});
      added += 4;
    }
    ++polygons;
  }
  return added;
}

/// The same problem as a plan request: TPCAP's bounds, the default car.
std::string asProblemFile(const TpcapCase& c) {
  const auto num = [](const std::string& s) { return std::stod(s); };
  const double x0 = num(c.header[0]), y0 = num(c.header[1]), xf = num(c.header[3]), yf = num(c.header[4]);
  std::ostringstream s;
  s.precision(17);
  s << "start { x: " << c.header[0] << " y: " << c.header[1] << " theta: " << c.header[2] << " }\n"
    << "goal { x: " << c.header[3] << " y: " << c.header[4] << " theta: " << c.header[5] << " }\n"
    << "world {\n  bounds { min_x: " << std::min(x0, xf) - 10 << " min_y: " << std::min(y0, yf) - 10
    << " max_x: " << std::max(x0, xf) + 10 << " max_y: " << std::max(y0, yf) + 10 << " }\n";
  for (std::size_t i = 0; i < c.polygons.size(); ++i) {
    s << "  obstacles { kind: POLYGON id: 'obstacle_" << i + 1 << "'";
    for (const auto& [x, y] : c.polygons[i]) s << " points { x: " << x << " y: " << y << " }";
    s << " }\n";
  }
  s << "}\n";
  return s.str();
}

/// A scratch folder, removed afterwards.
struct Scratch : test::ScratchDir {
  explicit Scratch(const std::string& name) : ScratchDir("hypark_repeats_" + name) {}
};

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

/// The planned path of a `plan --json` run, as the figures that identify it.
std::string planFigures(const CommandRun& r) {
  const auto j = nlohmann::json::parse(r.out);
  return j["status"].dump() + " " + j["length_m"].dump() + " " + j["cusps"].dump() + " " + j["cost"].dump();
}

TEST(RepeatedVertices, ATpcapFileWithRepeatsPlansLikeTheCleanOneAndSaysSoOnce) {
  const Scratch scratch("tpcap");
  TpcapCase c = parse(tokens(test::tpcapCase(kCase)));
  std::size_t polygons = 0;
  const std::size_t added = addRepeats(c, polygons);
  ASSERT_GT(polygons, 50u);
  const std::string file = scratch.write("Case5_repeats.csv", write(c));

  const CommandRun clean = runHypark("plan --tpcap " + test::tpcapCase(kCase) + " --seed 3 --json");
  const CommandRun repeated = runHypark("plan --tpcap " + file + " --seed 3 --json");
  ASSERT_EQ(clean.status, 0) << clean.err;
  ASSERT_EQ(repeated.status, 0) << repeated.err;
  EXPECT_EQ(clean.err, "") << "the public case has no repeats";
  EXPECT_EQ(repeated.err, "hypark plan: " + file + ": " + std::to_string(added) + " repeated vertices dropped in " +
                              std::to_string(polygons) + " polygons\n");
  EXPECT_EQ(planFigures(repeated), planFigures(clean)) << "the cleaned problem is the clean one";
}

TEST(RepeatedVertices, AProblemFileWithRepeatsPlansLikeTheCleanOneAndSaysSoOnce) {
  const Scratch scratch("problem");
  const TpcapCase clean_case = parse(tokens(test::tpcapCase(kCase)));
  TpcapCase c = clean_case;
  std::size_t polygons = 0;
  const std::size_t added = addRepeats(c, polygons);
  const std::string clean_file = scratch.write("clean.pbtxt", asProblemFile(clean_case));
  const std::string file = scratch.write("repeats.pbtxt", asProblemFile(c));

  const CommandRun clean = runHypark("plan --problem " + clean_file + " --seed 3 --json");
  const CommandRun repeated = runHypark("plan --problem " + file + " --seed 3 --json");
  ASSERT_EQ(clean.status, 0) << clean.err;
  ASSERT_EQ(repeated.status, 0) << repeated.err;
  EXPECT_EQ(clean.err, "");
  EXPECT_EQ(repeated.err, "hypark plan: " + file + ": " + std::to_string(added) + " repeated vertices dropped in " +
                              std::to_string(polygons) + " polygons\n");
  EXPECT_EQ(planFigures(repeated), planFigures(clean));
}

TEST(RepeatedVertices, TooFewDistinctPointsAfterDroppingIsAnErrorNamingThePolygon) {
  const Scratch scratch("bad");
  TpcapCase c = parse(tokens(test::tpcapCase(kCase)));
  // obstacle_7 becomes a there-and-back sliver: A B B A.
  auto& p = c.polygons[6];
  p = {p[0], p[1], p[1], p[0]};
  const std::string csv = scratch.write("sliver.csv", write(c));
  const CommandRun tpcap = runHypark("plan --tpcap " + csv);
  EXPECT_EQ(tpcap.status, 1) << tpcap.err;
  EXPECT_EQ(lines(tpcap.err), 1u) << tpcap.err;
  for (const std::string& part : {csv, std::string("obstacle_7"), std::string("has 2 distinct points")})
    EXPECT_NE(tpcap.err.find(part), std::string::npos) << tpcap.err << "lacks: " << part;

  const std::string pbtxt = scratch.write("sliver.pbtxt", asProblemFile(c));
  const CommandRun problem = runHypark("plan --problem " + pbtxt);
  EXPECT_EQ(problem.status, 1) << problem.err;
  EXPECT_EQ(lines(problem.err), 1u) << problem.err;
  for (const std::string& part :
       {pbtxt, std::string("world.obstacles[6] (id \"obstacle_7\")"), std::string("has 2 distinct points")})
    EXPECT_NE(problem.err.find(part), std::string::npos) << problem.err << "lacks: " << part;
}

TEST(RepeatedVertices, ASumoLotWithRepeatedShapePointsRunsAndSaysSoOncePerFile) {
  const Scratch scratch("lot");
  fs::remove_all(scratch.dir());
  fs::copy(test::shippedScenario("angled_lot"), scratch.dir(), fs::copy_options::recursive);
  const std::string add = scratch.path("angled.add.xml");
  std::string text = fileText(add);
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"shape=\"13,-8.89 52.16,-8.89\"",
                                            "shape=\"13,-8.89 13,-8.89 52.16,-8.89 52.16,-8.89\""},
        {"shape=\"13,3.5 52.16,3.5\"", "shape=\"13,3.5 13,3.5 52.16,3.5\""}}) {
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  scratch.write("angled.add.xml", text);
  const CommandRun r = runHypark("run " + scratch.dir());
  EXPECT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("hypark run: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("angled.add.xml: 3 repeated vertices dropped in 2 polygons\n"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hypark
