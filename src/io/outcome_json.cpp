#include "io/outcome_json.h"

#include <nlohmann/json.hpp>

#include "io/input_error.h"
#include "io/outcome_json_object.h"

namespace hypark {

// Encode and decode stand side by side so that a field added to one is seen
// missing from the other (and the round-trip test fails).

nlohmann::json outcomeJsonObject(const RunOutcome& r) {
  nlohmann::json j;
  j["status"] = toString(r.status);
  j["reason"] = r.reason;
  j["goal"] = r.goal_kind;
  j["take_over_s"] = r.take_over_s;
  j["plan_ms"] = r.plan_ms;
  j["length_m"] = r.length_m;
  j["cusps"] = r.cusps;
  j["maneuver_s"] = r.maneuver_s;
  j["duration_s"] = r.duration_s;
  j["final_pos_err_m"] = r.final_pos_err_m;
  j["final_heading_err_deg"] = r.final_heading_err_deg;
  j["min_clearance_m"] = r.min_clearance_m;
  j["collisions"] = {{"hypark", r.collisions_hypark}, {"sumo", r.collisions_sumo}};
  j["yield_s"] = r.yield_s;
  j["replans"] = r.replans;
  j["lane_blocked_s"] = r.lane_blocked_s;
  j["steps"] = r.steps;
  j["max_command_err_m"] = r.max_command_err_m;
  j["traffic"] = {{"delay_s", r.traffic_delay_s}, {"vehicles_delayed", r.vehicles_delayed},
                  {"max_queue", r.max_queue},     {"live_lane_intrusion_m", r.live_lane_intrusion_m},
                  {"live_lane_s", r.live_lane_s}, {"longest_live_lane_s", r.longest_live_lane_s}};
  return j;
}

std::string outcomeJsonLine(const RunOutcome& r, const std::string& scenario, std::uint64_t seed) {
  nlohmann::json j = outcomeJsonObject(r);
  j["scenario"] = scenario;
  j["seed"] = seed;
  return j.dump();
}

RunOutcome outcomeFromJsonObject(const nlohmann::json& j) {
  RunOutcome r;
  try {
    if (!j.is_object()) throw InputError("outcome JSON is not an object: " + j.dump());
    const std::string status = j.value("status", std::string(toString(RunStatus::Error)));
    const std::optional<RunStatus> known = runStatusFromString(status);
    if (!known) throw InputError("outcome status \"" + status + "\" is unknown");
    r.status = *known;
    r.reason = j.value("reason", "");
    r.goal_kind = j.value("goal", "");
    r.take_over_s = j.value("take_over_s", 0.0);
    r.plan_ms = j.value("plan_ms", 0.0);
    r.length_m = j.value("length_m", 0.0);
    r.cusps = j.value("cusps", 0);
    r.maneuver_s = j.value("maneuver_s", 0.0);
    r.duration_s = j.value("duration_s", 0.0);
    r.final_pos_err_m = j.value("final_pos_err_m", 0.0);
    r.final_heading_err_deg = j.value("final_heading_err_deg", 0.0);
    r.min_clearance_m = j.value("min_clearance_m", 0.0);
    if (j.contains("collisions")) {
      r.collisions_hypark = j["collisions"].value("hypark", 0);
      r.collisions_sumo = j["collisions"].value("sumo", 0);
    }
    r.yield_s = j.value("yield_s", 0.0);
    r.replans = j.value("replans", 0);
    r.lane_blocked_s = j.value("lane_blocked_s", 0.0);
    r.steps = j.value("steps", 0);
    r.max_command_err_m = j.value("max_command_err_m", 0.0);
    if (j.contains("traffic")) {
      const nlohmann::json& t = j["traffic"];
      r.traffic_delay_s = t.value("delay_s", 0.0);
      r.vehicles_delayed = t.value("vehicles_delayed", 0);
      r.max_queue = t.value("max_queue", 0);
      r.live_lane_intrusion_m = t.value("live_lane_intrusion_m", 0.0);
      r.live_lane_s = t.value("live_lane_s", 0.0);
      r.longest_live_lane_s = t.value("longest_live_lane_s", 0.0);
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("unreadable outcome JSON: ") + e.what());
  }
  return r;
}

RunOutcome parseOutcomeJson(const std::string& line) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("unreadable outcome JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError("outcome JSON is not an object: " + line);
  return outcomeFromJsonObject(j);
}

}  // namespace hypark
