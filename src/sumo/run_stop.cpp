#include "sumo/run_stop.h"

#include "sumo/sumo_bridge.h"

namespace hypark {

void RunStepper::checkStop() const {
  if (!stop_->check) return;
  if (std::string why = stop_->check(); !why.empty())
    throw StopRequested{why + " at t = " + std::to_string(sumo_->time_s()) + " s"};
}

void RunStepper::step() {
  checkStop();
  sumo_->step();
}

}  // namespace hypark
