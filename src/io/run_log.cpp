#include "io/run_log.h"

#include <algorithm>

#include "io/input_error.h"
#include "io/log_reader.h"
#include "io/proto_convert.h"

namespace hypark {

namespace {

void addVehicleRecord(RunRecord& log, const pb::LogRecord& r) {
  auto it = std::find_if(log.vehicles.begin(), log.vehicles.end(),
                         [&](const VehicleRecord& v) { return v.vehicle == r.vehicle(); });
  if (it == log.vehicles.end()) {
    log.vehicles.push_back({});
    log.vehicles.back().vehicle = r.vehicle();
    it = log.vehicles.end() - 1;
  }
  VehicleRecord& v = *it;
  switch (r.record_case()) {
    case pb::LogRecord::kWorld:
      v.worlds.push_back({r.world().t_s(), fromProto(r.world())});
      break;
    case pb::LogRecord::kPlan:
      v.plans.push_back(
          {r.plan().t_s(), fromProto(r.plan().request()), fromProto(r.plan().config()), fromProto(r.plan().result())});
      break;
    case pb::LogRecord::kTakeOver:
      v.take_overs.push_back(fromProto(r.take_over()));
      break;
    case pb::LogRecord::kTrajectory:
      v.trajectories.push_back({r.trajectory().t_s(), fromProto(r.trajectory())});
      break;
    case pb::LogRecord::kStep:
      v.steps.push_back(fromProto(r.step()));
      break;
    case pb::LogRecord::kOutcome:
      v.outcomes.push_back(fromProto(r.outcome()));
      break;
    case pb::LogRecord::kHeader:
    case pb::LogRecord::RECORD_NOT_SET:
      break;
  }
}

}  // namespace

RunRecord readRunLog(const std::string& path) { return toRunRecord(readLog(path), path); }

RunRecord toRunRecord(const LogReadResult& raw, const std::string& path) {
  RunRecord log;
  log.truncated_tail = raw.truncated_tail;
  log.warning = raw.warning;
  for (std::size_t i = 0; i < raw.records.size(); ++i) {
    const pb::LogRecord& r = raw.records[i];
    try {
      if (!r.vehicle().empty()) {
        addVehicleRecord(log, r);
        continue;
      }
      switch (r.record_case()) {
        case pb::LogRecord::kHeader: {
          const pb::Header& h = r.header();
          LogHeader& o = log.header;
          o.format_version = h.format_version();
          o.hypark_version = h.hypark_version();
          o.protobuf_version = h.protobuf_version();
          o.sumo_version = h.sumo_version();
          o.command_line.assign(h.command_line().begin(), h.command_line().end());
          o.created_utc = h.created_utc();
          if (h.has_scenario()) o.scenario = fromProto(h.scenario());
          o.sumo_args.assign(h.sumo_args().begin(), h.sumo_args().end());
          o.seed = h.seed();
          break;
        }
        case pb::LogRecord::kWorld:
          log.worlds.push_back({r.world().t_s(), fromProto(r.world())});
          break;
        case pb::LogRecord::kPlan:
          log.plans.push_back({r.plan().t_s(), fromProto(r.plan().request()), fromProto(r.plan().config()),
                               fromProto(r.plan().result())});
          break;
        case pb::LogRecord::kTakeOver:
          log.take_over = fromProto(r.take_over());
          break;
        case pb::LogRecord::kTrajectory:
          log.trajectories.push_back({r.trajectory().t_s(), fromProto(r.trajectory())});
          break;
        case pb::LogRecord::kStep:
          log.steps.push_back(fromProto(r.step()));
          break;
        case pb::LogRecord::kOutcome:
          log.outcome = fromProto(r.outcome());
          break;
        case pb::LogRecord::RECORD_NOT_SET:
          break;  // a record kind of a newer minor version: skipped
      }
    } catch (const InputError& e) {
      throw InputError(path + ": record " + std::to_string(i + 1) + ": " + e.what());
    }
  }
  return log;
}

}  // namespace hypark
