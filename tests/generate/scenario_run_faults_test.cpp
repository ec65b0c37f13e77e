// runScenario when things go wrong under it: SUMO removing the ego in the
// middle of its maneuver (through libsumo's own Vehicle::remove, as another
// client of the simulation would), a stop request at a step boundary, and the
// log of such runs read back to its last record.
#include <gtest/gtest.h>
#include <libsumo/libsumo.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "io/log_writer.h"
#include "io/run_log.h"
#include "io/scenario_reader.h"
#include "sumo/scenario_run.h"
#include "support/hypark_command.h"

namespace hypark {
namespace {

/// Writes the run's log like `hypark run --log`, and at the first step at or
/// after `remove_at_s` has SUMO remove the ego.
struct RemovingLogger : RunObserver {
  LogWriter log;
  const ScenarioSpec& spec;
  double remove_at_s;
  int steps{0};
  bool removed{false};
  RemovingLogger(const std::string& path, const ScenarioSpec& s, double at) : log(path), spec(s), remove_at_s(at) {}
  void onSumoStart(const std::vector<std::string>& args) override {
    log.writeRunHeader({"test"}, "test", "", spec, args);
  }
  void onTakeOver(const TakeOver& t) override { log.writeTakeOver(t); }
  void onWorld(double t, const WorldSpec& w) override { log.writeWorld(w, t); }
  void onPlan(double t, const PlanProblem& p, const HybridConfig& c, const PlanResult& r) override {
    log.writePlan(p, c, r, t);
  }
  void onTrajectory(double t, const Trajectory& tr) override { log.writeTrajectory(tr, t); }
  void onStep(const RunStep& s) override {
    log.writeStep(s);
    ++steps;
    if (!removed && remove_at_s >= 0 && s.t_s >= remove_at_s - 1e-9) {
      libsumo::Vehicle::remove(spec.ego, libsumo::REMOVE_VAPORIZED);
      removed = true;
    }
  }
  void onOutcome(const RunOutcome& o) override {
    log.writeOutcome(o);
    log.finish();  // as hypark run does once the run has its outcome
  }
};

TEST(ScenarioRunFaults, TheEgoRemovedBySumoMidManeuverIsAnErrorOutcomeInTheLog) {
  const ScenarioSpec spec = readScenarioFile(test::shippedScenario("angled_lot"));
  const std::string path = test::tempPath("hypark_removed_ego.log");
  RunOutcome out;
  {
    RemovingLogger logger(path, spec, 6.0);  // taken over at 2.1 s, parked at about 12 s
    out = runScenario(spec, {}, logger);
    EXPECT_TRUE(logger.removed);
  }
  EXPECT_EQ(out.status, RunStatus::Error);
  EXPECT_EQ(out.reason.rfind("the ego \"ego\" left the simulation at t = 6.", 0), 0u) << out.reason;
  EXPECT_NE(out.reason.find("SUMO removed it"), std::string::npos) << out.reason;
  const RunRecord run = readRunLog(path);
  EXPECT_FALSE(run.truncated_tail);
  ASSERT_TRUE(run.outcome.has_value());
  EXPECT_EQ(run.outcome->status, RunStatus::Error);
  EXPECT_EQ(run.outcome->reason, out.reason);
  ASSERT_FALSE(run.steps.empty());
  EXPECT_NEAR(run.steps.back().t_s, 6.0, 1e-9);  // the last step is the one the ego was removed after
  std::filesystem::remove(path);
  // SUMO was closed: the next run starts and finishes normally.
  RemovingLogger again(path, spec, -1.0);
  EXPECT_EQ(runScenario(spec, {}, again).status, RunStatus::Parked);
  std::filesystem::remove(path);
}

TEST(ScenarioRunFaults, AStopRequestEndsTheRunAtTheNextStepBoundary) {
  const ScenarioSpec spec = readScenarioFile(test::shippedScenario("angled_lot"));
  const std::string path = test::tempPath("hypark_stopped.log");
  RunOutcome out;
  int steps_seen = 0;
  {
    RemovingLogger logger(path, spec, -1.0);
    // Asked before every step: stop once 30 steps have been driven.
    out = runScenario(spec, {}, logger,
                      {.check = [&] { return logger.steps >= 30 ? std::string("SIGTERM") : std::string(); }});
    steps_seen = logger.steps;
  }
  EXPECT_EQ(out.status, RunStatus::Interrupted);
  EXPECT_EQ(steps_seen, 30);  // not one step more
  EXPECT_EQ(out.steps, 30);
  EXPECT_EQ(out.reason.rfind("SIGTERM at t = 5.1", 0), 0u) << out.reason;  // take-over 2.1 s + 30 steps of 0.1 s
  const RunRecord run = readRunLog(path);
  ASSERT_TRUE(run.outcome.has_value());
  EXPECT_EQ(run.outcome->status, RunStatus::Interrupted);
  EXPECT_EQ(run.steps.size(), 30u);
  std::filesystem::remove(path);
}

TEST(ScenarioRunFaults, AStopRequestBeforeTheTakeOverStillLeavesAnOutcome) {
  const ScenarioSpec spec = readScenarioFile(test::shippedScenario("angled_lot"));
  const std::string path = test::tempPath("hypark_stopped_early.log");
  {
    RemovingLogger logger(path, spec, -1.0);
    const RunOutcome out = runScenario(spec, {}, logger, {.check = [] { return std::string("SIGINT"); }});
    EXPECT_EQ(out.status, RunStatus::Interrupted);
    EXPECT_EQ(out.reason, "SIGINT at t = 0.000000 s");
  }
  const RunRecord run = readRunLog(path);
  EXPECT_FALSE(run.take_over.has_value());
  ASSERT_TRUE(run.outcome.has_value());
  EXPECT_EQ(run.outcome->status, RunStatus::Interrupted);
  std::filesystem::remove(path);
}

/// Asks to stop (and cancels planning) the moment the first plan starts:
/// onWorld comes just before the planner is called.
struct StopWhenPlanning : RemovingLogger {
  std::atomic<bool> cancel{false};
  std::string reason;
  using RemovingLogger::RemovingLogger;
  void onWorld(double t, const WorldSpec& w) override {
    RemovingLogger::onWorld(t, w);
    reason = "SIGTERM";
    cancel = true;
  }
};

TEST(ScenarioRunFaults, AStopDuringPlanningCancelsThePlanAndInterruptsTheRun) {
  ScenarioSpec spec = readScenarioFile(test::shippedScenario("angled_lot"));
  spec.planner.time_budget_ms = 3.6e6;  // an hour: only the cancellation ends this plan early
  const std::string path = test::tempPath("hypark_cancelled_plan.log");
  RunOutcome out;
  {
    StopWhenPlanning logger(path, spec, -1.0);
    out = runScenario(spec, {}, logger, {.check = [&] { return logger.reason; }, .cancel_planning = &logger.cancel});
  }
  EXPECT_EQ(out.status, RunStatus::Interrupted);
  EXPECT_EQ(out.reason.rfind("SIGTERM at t = ", 0), 0u) << out.reason;
  const RunRecord run = readRunLog(path);
  ASSERT_EQ(run.plans.size(), 1u);  // the plan record is written, cut short
  EXPECT_EQ(run.plans[0].result.status, PlanStatus::BudgetExhausted);
  EXPECT_EQ(run.plans[0].result.reason, "cancelled before roadmap 1");
  EXPECT_TRUE(run.steps.empty());
  ASSERT_TRUE(run.outcome.has_value());
  EXPECT_EQ(run.outcome->status, RunStatus::Interrupted);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hypark
