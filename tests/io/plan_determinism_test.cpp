// The same inputs and seed give the same plan, bit for bit, whatever the
// machine's load and the number of threads: the planner counts its work and
// uses the wall clock only as a safety stop (issue 14).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "io/tpcap_reader.h"
#include "plan/maneuver_planner.h"
#include "support/tpcap_dir.h"

namespace hypark {
namespace {

PlanResult plan(const PlanProblem& p, int threads) {
  HybridConfig cfg;
  cfg.k = 6;
  cfg.threads = threads;
  cfg.cprm.seed = 3;
  return planManeuver(p, cfg);
}

void expectSamePlan(const PlanResult& a, const PlanResult& b, const std::string& label) {
  ASSERT_EQ(a.status, b.status) << label << ": " << b.reason;
  EXPECT_EQ(a.path.segments(), b.path.segments()) << label;
  EXPECT_EQ(a.cost, b.cost) << label;
  EXPECT_EQ(a.roadmap.lazy_iterations, b.roadmap.lazy_iterations) << label;
  EXPECT_EQ(a.shortcut.candidates, b.shortcut.candidates) << label;
}

TEST(PlanDeterminism, SamePlanUnderLoadAndWithAnyThreads) {
  for (const int c : {7, 9}) {
    const PlanProblem p = readTpcapFile(test::tpcapCase(c));
    const PlanResult idle = plan(p, 2);
    ASSERT_TRUE(idle.solved()) << p.name << ": " << idle.reason;
    expectSamePlan(idle, plan(p, 1), p.name + ", one thread");
    // Two busy threads per core beside the planner.
    std::atomic<bool> stop{false};
    std::vector<std::thread> hogs;
    const unsigned n = 2 * std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < n; ++i)
      hogs.emplace_back([&stop] {
        volatile unsigned long x = 0;
        while (!stop.load(std::memory_order_relaxed)) x = x + 1;
      });
    const PlanResult loaded = plan(p, 2);
    stop = true;
    for (std::thread& t : hogs) t.join();
    expectSamePlan(idle, loaded, p.name + ", under load");
  }
}

}  // namespace
}  // namespace hypark
