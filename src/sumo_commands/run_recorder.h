#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/log_writer.h"
#include "plan/maneuver_planner.h"
#include "scenario/run_observer.h"
#include "scenario/scenario_spec.h"

namespace hypark {

/// Writes what the run reports into the log as it happens, and keeps the
/// last plan for the picture. An output that fails stops being written; the
/// error is reported after the run (the simulation is not cut short by it).
class RunRecorder : public RunObserver {
 public:
  RunRecorder(LogWriter* log, const ScenarioSpec& spec, const std::vector<std::string>& command_line,
              double step_delay_ms = 0.0)
      : log_(log), spec_(spec), command_line_(command_line), step_delay_ms_(step_delay_ms) {}
  void onInputNote(const std::string& note) override;
  void onSumoStart(const std::vector<std::string>& args) override;
  void onVehicle(const std::string& id) override {
    if (log_) log_->setVehicle(id);
  }
  void onTakeOver(const TakeOver& t) override {
    guard([&] { log_->writeTakeOver(t); });
  }
  void onWorld(double t, const WorldSpec& world) override {
    guard([&] { log_->writeWorld(world, t); });
  }
  void onPlan(double t, const PlanProblem& problem, const HybridConfig& config, const PlanResult& result) override {
    last_problem_ = problem;
    last_result_ = result;
    guard([&] { log_->writePlan(problem, config, result, t); });
  }
  void onTrajectory(double t, const Trajectory& trajectory) override {
    guard([&] { log_->writeTrajectory(trajectory, t); });
  }
  void onStep(const RunStep& step) override;
  void onOutcome(const RunOutcome& outcome) override {
    guard([&] { log_->writeOutcome(outcome); });
  }
  const std::optional<PlanProblem>& lastProblem() const { return last_problem_; }
  const PlanResult& lastResult() const { return last_result_; }
  const std::string& error() const { return error_; }

 private:
  template <typename F>
  void guard(F&& f) {
    if (!log_ || !error_.empty()) return;
    try {
      f();
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }
  LogWriter* log_;
  const ScenarioSpec& spec_;
  const std::vector<std::string>& command_line_;
  double step_delay_ms_;
  std::optional<PlanProblem> last_problem_;
  PlanResult last_result_;
  std::string error_;
};

}  // namespace hypark
