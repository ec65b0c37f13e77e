#include "sumo_commands/run_recorder.h"

#include <chrono>
#include <iostream>
#include <thread>

#include "core/version.h"
#include "sumo/sumo_version.h"

namespace hypark {

void RunRecorder::onInputNote(const std::string& note) { std::cerr << "hypark run: " << note << "\n"; }

void RunRecorder::onSumoStart(const std::vector<std::string>& args) {
  guard([&] { log_->writeRunHeader(command_line_, hyparkVersion(), sumoVersion(), spec_, args); });
}

void RunRecorder::onStep(const RunStep& step) {
  guard([&] { log_->writeStep(step); });
  if (step_delay_ms_ > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(step_delay_ms_));
}

}  // namespace hypark
