#include "io/batch_spec_reader.h"

#include <glob.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/text_format.h>
#include <google/protobuf/util/delimited_message_util.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "io/input_error.h"
#include "io/input_file.h"
#include "io/proto_convert.h"
#include "io/text_format_errors.h"
#include "proto/hypark.pb.h"

namespace hypark {

namespace {

namespace fs = std::filesystem;

bool isGlob(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

std::vector<std::string> expandGlob(const std::string& pattern) {
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

ScenarioFileLookup fileSystemLookup() {
  return {expandGlob, [](const std::string& p) {
            std::error_code ec;
            return fs::exists(p, ec);
          }};
}

BatchSpec readBatchSpec(const std::string& path) { return parseBatchSpec(readInputFile(path, "batch spec"), path); }

BatchSpec parseBatchSpec(const std::string& text, const std::string& path, const ScenarioFileLookup& files) {
  pb::BatchSpec m;
  FirstErrorCollector errors;
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, &m))
    throw InputError(path + ":" + (errors.message().empty() ? std::string("1:1: cannot parse") : errors.message()));
  auto fail = [&](const std::string& what) { return InputError(path + ": " + what); };
  const fs::path folder = fs::path(path).parent_path();
  auto resolve = [&](const std::string& p) {
    return (fs::path(p).is_relative() && !folder.empty() ? folder / p : fs::path(p)).lexically_normal().string();
  };
  BatchSpec s;
  for (int i = 0; i < m.scenarios_size(); ++i) {
    const std::string entry = resolve(m.scenarios(i));
    if (isGlob(entry)) {
      const auto found = files.glob(entry);
      if (found.empty()) throw fail("scenarios[" + std::to_string(i) + "] \"" + m.scenarios(i) + "\" matches nothing");
      s.scenarios.insert(s.scenarios.end(), found.begin(), found.end());
    } else {
      if (!files.exists(entry))
        throw fail("scenarios[" + std::to_string(i) + "] \"" + m.scenarios(i) + "\" does not exist");
      s.scenarios.push_back(entry);
    }
  }
  std::set<std::string> family_names;
  for (int i = 0; i < m.families_size(); ++i) {
    const pb::LotFamily& f = m.families(i);
    if (f.name().empty()) throw fail("families[" + std::to_string(i) + "] has no name");
    if (!family_names.insert(f.name()).second) throw fail("two families are named \"" + f.name() + "\"");
    LotFamilyGrid g;
    g.name = f.name();
    g.layout.assign(f.layout().begin(), f.layout().end());
    g.rows.assign(f.rows().begin(), f.rows().end());
    g.spaces_per_row.assign(f.spaces_per_row().begin(), f.spaces_per_row().end());
    g.space_width_m.assign(f.space_width_m().begin(), f.space_width_m().end());
    g.space_length_m.assign(f.space_length_m().begin(), f.space_length_m().end());
    g.aisle_width_m.assign(f.aisle_width_m().begin(), f.aisle_width_m().end());
    g.occupancy.assign(f.occupancy().begin(), f.occupancy().end());
    g.goal_space.assign(f.goal_space().begin(), f.goal_space().end());
    g.maneuver.assign(f.maneuver().begin(), f.maneuver().end());
    g.traffic_per_hour.assign(f.traffic_per_hour().begin(), f.traffic_per_hour().end());
    g.traffic_direction.assign(f.traffic_direction().begin(), f.traffic_direction().end());
    g.arrivals_per_hour.assign(f.arrivals_per_hour().begin(), f.arrivals_per_hour().end());
    g.simulated_s.assign(f.simulated_s().begin(), f.simulated_s().end());
    g.mean_stay_s.assign(f.mean_stay_s().begin(), f.mean_stay_s().end());
    // Out-of-range values make a row that says why (the batch goes on); a
    // value that is no number at all is a broken spec.
    for (const auto& [values, field] : {std::pair{&g.space_width_m, "space_width_m"},
                                        {&g.space_length_m, "space_length_m"},
                                        {&g.aisle_width_m, "aisle_width_m"},
                                        {&g.occupancy, "occupancy"},
                                        {&g.traffic_per_hour, "traffic_per_hour"},
                                        {&g.arrivals_per_hour, "arrivals_per_hour"},
                                        {&g.simulated_s, "simulated_s"},
                                        {&g.mean_stay_s, "mean_stay_s"}})
      for (std::size_t k = 0; k < values->size(); ++k)
        if (!std::isfinite((*values)[k]))
          throw fail("families[" + std::to_string(i) + "] (\"" + f.name() + "\") " + field + "[" + std::to_string(k) +
                     "] = " + std::to_string((*values)[k]) + " is not a finite number");
    s.families.push_back(std::move(g));
  }
  if (m.seeds_size() > 0) s.seeds.assign(m.seeds().begin(), m.seeds().end());
  if (m.configs_size() > 0) {
    s.configs.clear();
    std::set<std::string> names;
    for (int i = 0; i < m.configs_size(); ++i) {
      const pb::BatchConfig& c = m.configs(i);
      if (c.name().empty()) throw fail("configs[" + std::to_string(i) + "] has no name");
      if (c.name().find_first_of(",\"\n|/") != std::string::npos)
        throw fail("configs[" + std::to_string(i) + "] name \"" + c.name() + "\" may not hold , \" | / or a newline");
      if (!names.insert(c.name()).second) throw fail("two configs are named \"" + c.name() + "\"");
      s.configs.push_back({c.name(), fromProto(c.planner()), {c.extra_args().begin(), c.extra_args().end()}});
    }
  }
  if (m.jobs() < 0 || m.jobs() > 256) throw fail("jobs must be in 1..256, got " + std::to_string(m.jobs()));
  if (m.jobs() > 0) s.jobs = m.jobs();
  if (!std::isfinite(m.time_limit_s()) || m.time_limit_s() < 0)
    throw fail("time_limit_s must be > 0, got " + std::to_string(m.time_limit_s()));
  if (m.time_limit_s() > 0) s.time_limit_s = m.time_limit_s();
  if (!m.output().empty()) s.output = resolve(m.output());
  if (s.scenarios.empty() && s.families.empty()) throw fail("nothing to run: no scenarios and no families");
  return s;
}

namespace {

pb::BatchResultRow toProto(const BatchRow& r) {
  pb::BatchResultRow m;
  m.set_index(r.index);
  m.set_run_id(validUtf8(r.run_id));
  m.set_scenario(validUtf8(r.scenario));
  m.set_family(validUtf8(r.family));
  m.set_generated(r.params.has_value());
  if (r.params) {
    const LotFamilyParams& p = *r.params;
    m.set_layout(p.layout);
    m.set_rows(p.rows);
    m.set_spaces_per_row(p.spaces_per_row);
    m.set_space_width_m(p.space_width_m);
    m.set_space_length_m(p.space_length_m);
    m.set_aisle_width_m(p.aisle_width_m);
    m.set_occupancy(p.occupancy);
    m.set_goal_space(p.goal_space);
    m.set_maneuver(p.maneuver);
    m.set_traffic_per_hour(p.traffic_per_hour);
    m.set_traffic_direction(p.traffic_direction);
    if (p.maneuver == "whole_lot") {  // the other maneuvers have only the defaults
      m.set_arrivals_per_hour(p.arrivals_per_hour);
      m.set_simulated_s(p.simulated_s);
      m.set_mean_stay_s(p.mean_stay_s);
    }
  }
  if (r.lot) {
    const LotOutcome& lot = *r.lot;
    pb::BatchLotFigures& f = *m.mutable_lot();
    f.set_maneuvers_done(lot.maneuvers_done);
    f.set_maneuvers_failed(lot.maneuvers_failed);
    f.set_refused(lot.refused);
    f.set_median_maneuver_s(lot.median_maneuver_s);
    f.set_max_maneuver_s(lot.max_maneuver_s);
    f.set_aisle_blocked_s(lot.aisle_blocked_s);
    f.set_max_queue(lot.max_queue);
    f.set_through_delay_s(lot.through_delay_s);
    f.set_longest_hold_s(lot.longest_hold_s);
    f.set_deadlocks(lot.deadlocks);
    f.set_simulated_s(lot.simulated_s);
    f.set_sumo_lane_overlaps(lot.sumo_lane_overlaps);
  }
  m.set_expected_solvable(r.expected_solvable);
  m.set_seed(r.seed);
  m.set_config(validUtf8(r.config));
  m.set_status(r.status());
  m.set_reason(validUtf8(r.outcome.reason));
  m.set_plan_ms(r.outcome.plan_ms);
  m.set_length_m(r.outcome.length_m);
  m.set_cusps(r.outcome.cusps);
  m.set_maneuver_s(r.outcome.maneuver_s);
  m.set_duration_s(r.outcome.duration_s);
  m.set_final_pos_err_m(r.outcome.final_pos_err_m);
  m.set_final_heading_err_deg(r.outcome.final_heading_err_deg);
  m.set_min_clearance_m(r.outcome.min_clearance_m);
  m.set_collisions_hypark(r.outcome.collisions_hypark);
  m.set_collisions_sumo(r.outcome.collisions_sumo);
  m.set_yield_s(r.outcome.yield_s);
  m.set_replans(r.outcome.replans);
  m.set_lane_blocked_s(r.outcome.lane_blocked_s);
  m.set_traffic_delay_s(r.outcome.traffic_delay_s);
  m.set_vehicles_delayed(r.outcome.vehicles_delayed);
  m.set_max_queue(r.outcome.max_queue);
  m.set_live_lane_intrusion_m(r.outcome.live_lane_intrusion_m);
  m.set_live_lane_s(r.outcome.live_lane_s);
  m.set_longest_live_lane_s(r.outcome.longest_live_lane_s);
  m.set_wall_s(r.wall_s);
  m.set_max_rss_kb(r.max_rss_kb);
  m.set_log_file(validUtf8(r.log_file));
  return m;
}

BatchRow fromProto(const pb::BatchResultRow& m) {
  BatchRow r;
  r.index = m.index();
  r.run_id = m.run_id();
  r.scenario = m.scenario();
  r.family = m.family();
  if (m.generated())
    r.params = LotFamilyParams{
        .layout = m.layout(),
        .rows = m.rows(),
        .spaces_per_row = m.spaces_per_row(),
        .space_width_m = m.space_width_m(),
        .space_length_m = m.space_length_m(),
        .aisle_width_m = m.aisle_width_m(),
        .occupancy = m.occupancy(),
        .goal_space = m.goal_space(),
        .maneuver = m.maneuver(),
        .traffic_per_hour = m.traffic_per_hour(),
        // A row written before the field existed: the street of then.
        .traffic_direction =
            m.traffic_direction().empty() ? LotFamilyParams{}.traffic_direction : m.traffic_direction(),
        .seed = m.seed(),
        .arrivals_per_hour = m.has_arrivals_per_hour() ? m.arrivals_per_hour() : LotFamilyParams{}.arrivals_per_hour,
        .simulated_s = m.has_simulated_s() ? m.simulated_s() : LotFamilyParams{}.simulated_s,
        .mean_stay_s = m.has_mean_stay_s() ? m.mean_stay_s() : LotFamilyParams{}.mean_stay_s};
  r.expected_solvable = m.expected_solvable();
  r.seed = m.seed();
  r.config = m.config();
  if (!r.setStatus(m.status()))
    throw InputError("batch row " + m.run_id() + ": status \"" + m.status() + "\" is unknown");
  r.outcome.reason = m.reason();
  r.outcome.plan_ms = m.plan_ms();
  r.outcome.length_m = m.length_m();
  r.outcome.cusps = m.cusps();
  r.outcome.maneuver_s = m.maneuver_s();
  r.outcome.duration_s = m.duration_s();
  r.outcome.final_pos_err_m = m.final_pos_err_m();
  r.outcome.final_heading_err_deg = m.final_heading_err_deg();
  r.outcome.min_clearance_m = m.min_clearance_m();
  r.outcome.collisions_hypark = m.collisions_hypark();
  r.outcome.collisions_sumo = m.collisions_sumo();
  r.outcome.yield_s = m.yield_s();
  r.outcome.replans = m.replans();
  r.outcome.lane_blocked_s = m.lane_blocked_s();
  r.outcome.traffic_delay_s = m.traffic_delay_s();
  r.outcome.vehicles_delayed = m.vehicles_delayed();
  r.outcome.max_queue = m.max_queue();
  r.outcome.live_lane_intrusion_m = m.live_lane_intrusion_m();
  r.outcome.live_lane_s = m.live_lane_s();
  r.outcome.longest_live_lane_s = m.longest_live_lane_s();
  r.wall_s = m.wall_s();
  r.max_rss_kb = m.max_rss_kb();
  r.log_file = m.log_file();
  if (m.has_lot()) {
    const pb::BatchLotFigures& f = m.lot();
    LotOutcome lot;
    lot.maneuvers_done = f.maneuvers_done();
    lot.maneuvers_failed = f.maneuvers_failed();
    lot.refused = f.refused();
    lot.median_maneuver_s = f.median_maneuver_s();
    lot.max_maneuver_s = f.max_maneuver_s();
    lot.aisle_blocked_s = f.aisle_blocked_s();
    lot.max_queue = f.max_queue();
    lot.through_delay_s = f.through_delay_s();
    lot.longest_hold_s = f.longest_hold_s();
    lot.deadlocks = f.deadlocks();
    lot.simulated_s = f.simulated_s();
    lot.sumo_lane_overlaps = f.sumo_lane_overlaps();
    r.setLotFigures(lot);
  }
  return r;
}

}  // namespace

void writeBatchResultsPb(const std::string& path, const std::vector<BatchRow>& rows) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError("cannot write " + path + ": cannot create " + tmp + ": " + std::strerror(errno));
    for (const BatchRow& r : rows)
      if (!google::protobuf::util::SerializeDelimitedToOstream(toProto(r), &out))
        throw OutputError("cannot write " + path + ": serialization failed");
    out.flush();
    if (!out) throw OutputError("cannot write " + path + ": write failed (disk full?)");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw OutputError("cannot write " + path + ": cannot rename " + tmp + " over it: " + why);
  }
}

std::vector<BatchRow> readBatchResultsPb(const std::string& path) {
  const std::string data = readInputFile(path, "batch results");
  google::protobuf::io::ArrayInputStream in(data.data(), static_cast<int>(data.size()));
  std::vector<BatchRow> rows;
  for (;;) {
    pb::BatchResultRow m;
    bool clean_eof = false;
    if (!google::protobuf::util::ParseDelimitedFromZeroCopyStream(&m, &in, &clean_eof)) {
      if (clean_eof) break;
      throw InputError(path + ": corrupt row after row " + std::to_string(rows.size()));
    }
    try {
      rows.push_back(fromProto(m));
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
  }
  return rows;
}

}  // namespace hypark
