#include "ompl_bench/best_paths.h"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace hypark::bench {

void writeBestPaths(const std::string& file, const BestPaths& best) {
  std::ofstream out(file, std::ios::trunc);
  out.imbue(std::locale::classic());
  out << std::setprecision(17);
  for (const auto& [problem, planners] : best)
    for (const auto& [planner, b] : planners) {
      out << problem << '\t' << planner << '\t' << b.caption << '\t' << b.path.size();
      for (const Segment& s : b.path.segments())
        out << ' ' << s.start.x << ' ' << s.start.y << ' ' << s.start.theta << ' ' << s.length_m << ' ' << s.curvature
            << ' ' << sign(s.gear);
      out << '\n';
    }
  if (!out) throw std::runtime_error("cannot write " + file);
}

BestPaths readBestPaths(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  BestPaths best;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string x; std::getline(fields, x, '\t');) f.push_back(x);
    if (f.size() != 4) throw std::runtime_error(file + ":" + std::to_string(n) + ": expected 4 tab-separated fields");
    std::istringstream nums(f[3]);
    nums.imbue(std::locale::classic());
    std::size_t count = 0;
    nums >> count;
    std::vector<Segment> segments(count);
    for (Segment& s : segments) {
      double gear = 0.0;
      nums >> s.start.x >> s.start.y >> s.start.theta >> s.length_m >> s.curvature >> gear;
      s.gear = gear > 0 ? Gear::Forward : Gear::Reverse;
    }
    if (!nums) throw std::runtime_error(file + ":" + std::to_string(n) + ": broken segment list");
    best[f[0]][f[1]] = BestPath{f[2], Path(std::move(segments))};
  }
  return best;
}

}  // namespace hypark::bench
