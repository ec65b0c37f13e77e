#include "io/lot_outcome_json.h"

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "io/input_error.h"
#include "io/outcome_json_object.h"

namespace hypark {

// Encode and decode stand side by side so that a field added to one is seen
// missing from the other (and the round-trip test fails).

std::string lotOutcomeJsonLine(const LotOutcome& lot, const std::string& scenario, std::uint64_t seed) {
  nlohmann::json j;
  j["scenario"] = scenario;
  j["seed"] = seed;
  j["status"] = toString(lot.status);
  j["reason"] = lot.reason;
  j["collisions"] = {
      {"hypark", lot.collisions_hypark}, {"sumo", lot.collisions_sumo}, {"sumo_lane_overlaps", lot.sumo_lane_overlaps}};
  j["lot"] = {{"maneuvers_done", lot.maneuvers_done},
              {"maneuvers_failed", lot.maneuvers_failed},
              {"refused", lot.refused},
              {"median_maneuver_s", lot.median_maneuver_s},
              {"max_maneuver_s", lot.max_maneuver_s},
              {"aisle_blocked_s", lot.aisle_blocked_s},
              {"max_queue", lot.max_queue},
              {"through_delay_s", lot.through_delay_s},
              {"longest_hold_s", lot.longest_hold_s},
              {"deadlocks", lot.deadlocks},
              {"simulated_s", lot.simulated_s},
              {"plan_ms", lot.plan_ms}};
  nlohmann::json maneuvers = nlohmann::json::array();
  for (const LotManeuver& m : lot.maneuvers) {
    maneuvers.push_back({{"vehicle", m.vehicle}, {"kind", m.kind}, {"outcome", outcomeJsonObject(m.outcome)}});
  }
  j["maneuvers"] = maneuvers;
  return j.dump();
}

namespace {

/// Reads the members of one JSON object, every one required; `path` (e.g.
/// "lot.", "maneuvers[3].") prefixes the field in what a refusal says.
class RequiredFields {
 public:
  RequiredFields(const nlohmann::json& object, std::string path) : object_(object), path_(std::move(path)) {}

  const nlohmann::json& member(const char* key) const {
    const auto it = object_.find(key);
    if (it == object_.end()) throw refusal(key, "is missing");
    return *it;
  }
  const nlohmann::json& object(const char* key) const {
    const nlohmann::json& v = member(key);
    if (!v.is_object()) throw refusal(key, "is not an object: " + v.dump());
    return v;
  }
  std::string text(const char* key) const {
    const nlohmann::json& v = member(key);
    if (!v.is_string()) throw refusal(key, "is not a string: " + v.dump());
    return v.get<std::string>();
  }
  int count(const char* key) const {
    const nlohmann::json& v = member(key);
    // Unsigned first: 2^64 - 1 read as a signed number would be -1.
    const bool fits = v.is_number_unsigned()
                          ? v.get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<int>::max())
                          : v.is_number_integer() && v.get<std::int64_t>() >= std::numeric_limits<int>::min() &&
                                v.get<std::int64_t>() <= std::numeric_limits<int>::max();
    if (!fits) throw refusal(key, "is not an integer: " + v.dump());
    return v.get<int>();
  }
  double number(const char* key) const {
    const nlohmann::json& v = member(key);
    if (!v.is_number()) throw refusal(key, "is not a number: " + v.dump());
    return v.get<double>();
  }
  InputError refusal(const char* key, const std::string& what) const {
    return InputError("lot outcome JSON: " + path_ + key + " " + what);
  }

 private:
  const nlohmann::json& object_;
  std::string path_;
};

}  // namespace

bool isLotOutcomeJson(const std::string& line) {
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.contains("lot");
}

LotOutcome parseLotOutcomeJson(const std::string& line) {
  LotOutcome lot;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("unreadable lot outcome JSON: ") + e.what());
  }
  if (!j.is_object()) throw InputError("lot outcome JSON is not an object: " + line);
  const RequiredFields top(j, "");
  const std::string status = top.text("status");
  const std::optional<RunStatus> known = runStatusFromString(status);
  if (!known) throw top.refusal("status", "\"" + status + "\" is unknown");
  lot.status = *known;
  lot.reason = top.text("reason");

  const RequiredFields collisions(top.object("collisions"), "collisions.");
  lot.collisions_hypark = collisions.count("hypark");
  lot.collisions_sumo = collisions.count("sumo");
  lot.sumo_lane_overlaps = collisions.count("sumo_lane_overlaps");

  const RequiredFields figures(top.object("lot"), "lot.");
  lot.maneuvers_done = figures.count("maneuvers_done");
  lot.maneuvers_failed = figures.count("maneuvers_failed");
  lot.refused = figures.count("refused");
  lot.median_maneuver_s = figures.number("median_maneuver_s");
  lot.max_maneuver_s = figures.number("max_maneuver_s");
  lot.aisle_blocked_s = figures.number("aisle_blocked_s");
  lot.max_queue = figures.count("max_queue");
  lot.through_delay_s = figures.number("through_delay_s");
  lot.longest_hold_s = figures.number("longest_hold_s");
  lot.deadlocks = figures.count("deadlocks");
  lot.simulated_s = figures.number("simulated_s");
  lot.plan_ms = figures.number("plan_ms");

  const nlohmann::json& maneuvers = top.member("maneuvers");
  if (!maneuvers.is_array()) throw top.refusal("maneuvers", "is not an array: " + maneuvers.dump());
  for (std::size_t i = 0; i < maneuvers.size(); ++i) {
    const std::string path = "maneuvers[" + std::to_string(i) + "]";
    if (!maneuvers[i].is_object()) throw top.refusal(path.c_str(), "is not an object: " + maneuvers[i].dump());
    const RequiredFields m(maneuvers[i], path + ".");
    LotManeuver maneuver;
    maneuver.vehicle = m.text("vehicle");
    maneuver.kind = m.text("kind");
    try {
      maneuver.outcome = outcomeFromJsonObject(m.object("outcome"));
    } catch (const InputError& e) {
      throw m.refusal("outcome", std::string("is unreadable: ") + e.what());
    }
    lot.maneuvers.push_back(std::move(maneuver));
  }
  return lot;
}

}  // namespace hypark
