#include "batch/batch_csv.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <functional>
#include <set>
#include <string_view>
#include <system_error>

#include "io/input_error.h"
#include "io/input_file.h"

namespace hypark {
namespace {

// ---- values <-> text ----------------------------------------------------------

std::string format(const std::string& v) { return v; }
std::string format(bool v) { return v ? "true" : "false"; }

template <typename T>
std::string format(T v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form for doubles
  return {buf, r.ptr};
}

// Each parse returns what is wrong with the text, "" when it parsed.
std::string parse(std::string_view s, std::string& v) {
  v = std::string(s);
  return "";
}

std::string parse(std::string_view s, bool& v) {
  if (s == "true")
    v = true;
  else if (s == "false")
    v = false;
  else
    return "is not true or false";
  return "";
}

template <typename T>
std::string parse(std::string_view s, T& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec == std::errc::result_out_of_range) return "is out of range";
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || s.empty()) return "is not a number";
  return "";
}

// ---- the columns ----------------------------------------------------------------

/// Which part of a row a column belongs to. The columns of a group that is
/// absent from a row (a listed scenario's family parameters, a one-ego run's
/// lot figures) are all empty; a group with any column filled is read whole.
enum class Group { Row, FamilyParams, LotFigures };

/// What the grouped columns read into before they become part of the row.
struct Scratch {
  LotFamilyParams params;
  LotOutcome lot;
};

/// One column: its name, how a row writes it and how it reads it back.
struct Column {
  std::string name;
  Group group{Group::Row};
  std::function<std::string(const BatchRow&)> write;
  std::function<std::string(BatchRow&, Scratch&, std::string_view)> read;
};

template <typename T>
Column rowColumn(std::string name, T BatchRow::*field) {
  return {std::move(name), Group::Row, [field](const BatchRow& r) { return format(r.*field); },
          [field](BatchRow& r, Scratch&, std::string_view s) { return parse(s, r.*field); }};
}

template <typename T>
Column outcomeColumn(std::string name, T RunOutcome::*field) {
  return {std::move(name), Group::Row, [field](const BatchRow& r) { return format(r.outcome.*field); },
          [field](BatchRow& r, Scratch&, std::string_view s) { return parse(s, r.outcome.*field); }};
}

/// "crashed", "timeout" or the outcome's status.
Column statusColumn() {
  return {"status", Group::Row, [](const BatchRow& r) { return r.status(); },
          [](BatchRow& r, Scratch&, std::string_view s) {
            return r.setStatus(s) ? std::string() : std::string("is not a run status, crashed or timeout");
          }};
}

template <typename T>
Column paramColumn(std::string name, T LotFamilyParams::*field) {
  return {std::move(name), Group::FamilyParams,
          [field](const BatchRow& r) { return r.params ? format(*r.params.*field) : ""; },
          [field](BatchRow&, Scratch& scratch, std::string_view s) { return parse(s, scratch.params.*field); }};
}

/// A parameter only the whole_lot maneuver has: empty for the other
/// maneuvers (they refuse any value but the default), the default when read
/// back empty.
Column wholeLotParamColumn(std::string name, double LotFamilyParams::*field) {
  return {std::move(name), Group::FamilyParams,
          [field](const BatchRow& r) {
            return r.params && r.params->maneuver == "whole_lot" ? format(*r.params.*field) : "";
          },
          [field](BatchRow&, Scratch& scratch, std::string_view s) {
            return s.empty() ? std::string() : parse(s, scratch.params.*field);
          }};
}

template <typename T>
Column lotColumn(std::string name, T LotOutcome::*field) {
  return {std::move(name), Group::LotFigures, [field](const BatchRow& r) { return r.lot ? format(*r.lot.*field) : ""; },
          [field](BatchRow&, Scratch& scratch, std::string_view s) { return parse(s, scratch.lot.*field); }};
}

/// The columns of the first results.csv files: a header of just these is
/// still read (the later columns empty), so a batch folder from before the
/// whole-lot columns resumes and merges.
constexpr std::size_t kFirstVersionColumns = 43;

const std::vector<Column>& columns() {
  static const std::vector<Column> cols = [] {
    std::vector<Column> c;
    c.push_back(rowColumn("index", &BatchRow::index));
    c.push_back(rowColumn("run_id", &BatchRow::run_id));
    c.push_back(rowColumn("scenario", &BatchRow::scenario));
    c.push_back(rowColumn("family", &BatchRow::family));
    c.push_back(paramColumn("layout", &LotFamilyParams::layout));
    c.push_back(paramColumn("rows", &LotFamilyParams::rows));
    c.push_back(paramColumn("spaces_per_row", &LotFamilyParams::spaces_per_row));
    c.push_back(paramColumn("space_width_m", &LotFamilyParams::space_width_m));
    c.push_back(paramColumn("space_length_m", &LotFamilyParams::space_length_m));
    c.push_back(paramColumn("aisle_width_m", &LotFamilyParams::aisle_width_m));
    c.push_back(paramColumn("occupancy", &LotFamilyParams::occupancy));
    c.push_back(paramColumn("goal_space", &LotFamilyParams::goal_space));
    c.push_back(paramColumn("maneuver", &LotFamilyParams::maneuver));
    c.push_back(paramColumn("traffic_per_hour", &LotFamilyParams::traffic_per_hour));
    c.push_back(paramColumn("traffic_direction", &LotFamilyParams::traffic_direction));
    c.push_back(paramColumn("family_seed", &LotFamilyParams::seed));
    c.push_back(rowColumn("expected_solvable", &BatchRow::expected_solvable));
    c.push_back(rowColumn("seed", &BatchRow::seed));
    c.push_back(rowColumn("config", &BatchRow::config));
    c.push_back(statusColumn());
    c.push_back(outcomeColumn("reason", &RunOutcome::reason));
    c.push_back(outcomeColumn("plan_ms", &RunOutcome::plan_ms));
    c.push_back(outcomeColumn("length_m", &RunOutcome::length_m));
    c.push_back(outcomeColumn("cusps", &RunOutcome::cusps));
    c.push_back(outcomeColumn("maneuver_s", &RunOutcome::maneuver_s));
    c.push_back(outcomeColumn("duration_s", &RunOutcome::duration_s));
    c.push_back(outcomeColumn("final_pos_err_m", &RunOutcome::final_pos_err_m));
    c.push_back(outcomeColumn("final_heading_err_deg", &RunOutcome::final_heading_err_deg));
    c.push_back(outcomeColumn("min_clearance_m", &RunOutcome::min_clearance_m));
    c.push_back(outcomeColumn("collisions_hypark", &RunOutcome::collisions_hypark));
    c.push_back(outcomeColumn("collisions_sumo", &RunOutcome::collisions_sumo));
    c.push_back(outcomeColumn("yield_s", &RunOutcome::yield_s));
    c.push_back(outcomeColumn("replans", &RunOutcome::replans));
    c.push_back(outcomeColumn("lane_blocked_s", &RunOutcome::lane_blocked_s));
    c.push_back(outcomeColumn("traffic_delay_s", &RunOutcome::traffic_delay_s));
    c.push_back(outcomeColumn("vehicles_delayed", &RunOutcome::vehicles_delayed));
    c.push_back(outcomeColumn("max_queue", &RunOutcome::max_queue));
    c.push_back(outcomeColumn("live_lane_intrusion_m", &RunOutcome::live_lane_intrusion_m));
    c.push_back(outcomeColumn("live_lane_s", &RunOutcome::live_lane_s));
    c.push_back(outcomeColumn("longest_live_lane_s", &RunOutcome::longest_live_lane_s));
    c.push_back(rowColumn("wall_s", &BatchRow::wall_s));
    c.push_back(rowColumn("max_rss_kb", &BatchRow::max_rss_kb));
    c.push_back(rowColumn("log_file", &BatchRow::log_file));
    // Later columns go after these, so that the first ones keep their places.
    c.push_back(wholeLotParamColumn("arrivals_per_hour", &LotFamilyParams::arrivals_per_hour));
    c.push_back(wholeLotParamColumn("simulated_s", &LotFamilyParams::simulated_s));
    c.push_back(wholeLotParamColumn("mean_stay_s", &LotFamilyParams::mean_stay_s));
    c.push_back(lotColumn("lot_maneuvers_done", &LotOutcome::maneuvers_done));
    c.push_back(lotColumn("lot_maneuvers_failed", &LotOutcome::maneuvers_failed));
    c.push_back(lotColumn("lot_refused", &LotOutcome::refused));
    c.push_back(lotColumn("lot_median_maneuver_s", &LotOutcome::median_maneuver_s));
    c.push_back(lotColumn("lot_max_maneuver_s", &LotOutcome::max_maneuver_s));
    c.push_back(lotColumn("lot_aisle_blocked_s", &LotOutcome::aisle_blocked_s));
    c.push_back(lotColumn("lot_max_queue", &LotOutcome::max_queue));
    c.push_back(lotColumn("lot_through_delay_s", &LotOutcome::through_delay_s));
    c.push_back(lotColumn("lot_longest_hold_s", &LotOutcome::longest_hold_s));
    c.push_back(lotColumn("lot_deadlocks", &LotOutcome::deadlocks));
    c.push_back(lotColumn("lot_simulated_s", &LotOutcome::simulated_s));
    c.push_back(lotColumn("lot_sumo_lane_overlaps", &LotOutcome::sumo_lane_overlaps));
    return c;
  }();
  return cols;
}

// ---- records ------------------------------------------------------------------

std::string quoted(const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) return field;
  std::string out = "\"";
  for (const char c : field) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string joined(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    line += quoted(fields[i]);
  }
  return line + '\n';
}

/// A record's text (without its newline) and the line it starts on.
struct Record {
  std::string_view text;
  int line{1};
};

/// Splits at newlines outside quoted fields (a quote opens one only at the
/// start of a field; a doubled quote inside one is a literal quote), so a
/// stray quote in a plain field does not swallow the lines after it: it is
/// reported when the record's fields are split. The unterminated tail, an
/// interrupted write, is dropped.
std::vector<Record> records(std::string_view text) {
  enum class State { FieldStart, Plain, Quoted, QuoteInQuoted };
  std::vector<Record> out;
  State state = State::FieldStart;
  int line = 1, start_line = 1;
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (state == State::Quoted) {
      if (c == '"') state = State::QuoteInQuoted;
      continue;
    }
    if (state == State::QuoteInQuoted && c == '"') {  // a doubled quote
      state = State::Quoted;
      continue;
    }
    if (c == ',') {
      state = State::FieldStart;
    } else if (c == '\n') {
      std::string_view rec = text.substr(start, i - start);
      if (!rec.empty() && rec.back() == '\r') rec.remove_suffix(1);  // CRLF, e.g. after a spreadsheet
      out.push_back({rec, start_line});
      start = i + 1;
      start_line = line;
      state = State::FieldStart;
    } else if (state == State::FieldStart) {
      state = c == '"' ? State::Quoted : State::Plain;
    } else if (state == State::QuoteInQuoted) {
      state = State::Plain;  // malformed: text after a closing quote, reported by fields()
    }
  }
  return out;
}

/// The fields of one record, strictly by RFC 4180; "" or what is wrong.
std::string fields(std::string_view rec, std::vector<std::string>& out) {
  out.clear();
  std::size_t i = 0;
  for (;;) {
    std::string field;
    if (i < rec.size() && rec[i] == '"') {
      for (++i;; ++i) {
        if (i >= rec.size()) return "unterminated quoted field " + std::to_string(out.size() + 1);
        if (rec[i] == '"') {
          if (i + 1 < rec.size() && rec[i + 1] == '"') {
            field += '"';
            ++i;
          } else {
            ++i;
            break;
          }
        } else {
          field += rec[i];
        }
      }
      if (i < rec.size() && rec[i] != ',')
        return "unexpected character after the closing quote of field " + std::to_string(out.size() + 1);
    } else {
      const std::size_t end = std::min(rec.find(',', i), rec.size());
      field = std::string(rec.substr(i, end - i));
      if (field.find('"') != std::string::npos) return "quote inside unquoted field " + std::to_string(out.size() + 1);
      i = end;
    }
    out.push_back(std::move(field));
    if (i >= rec.size()) return "";
    ++i;  // the comma
  }
}

}  // namespace

const std::vector<std::string>& csvColumns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Column& c : columns()) n.push_back(c.name);
    return n;
  }();
  return names;
}

std::string csvHeader() { return joined(csvColumns()); }

std::string csvRow(const BatchRow& row) {
  std::vector<std::string> f;
  for (const Column& c : columns()) f.push_back(c.write(row));
  return joined(f);
}

std::vector<BatchRow> parseCsv(const std::string& text, const std::string& source) {
  const std::vector<Column>& cols = columns();
  const std::vector<Record> recs = records(text);
  auto fail = [&](int line, const std::string& what) {
    return InputError(source + ":" + std::to_string(line) + ": " + what);
  };
  if (recs.empty()) throw fail(1, "no complete header line (expected index,run_id,...)");
  std::vector<std::string> f;
  if (const std::string bad = fields(recs[0].text, f); !bad.empty()) throw fail(recs[0].line, bad);
  const std::vector<std::string> first_version(csvColumns().begin(), csvColumns().begin() + kFirstVersionColumns);
  if (f != csvColumns() && f != first_version) {
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (i >= f.size() || f[i] != cols[i].name)
        throw fail(recs[0].line, "not a results.csv header: column " + std::to_string(i + 1) + " is '" +
                                     (i < f.size() ? f[i] : "") + "', expected '" + cols[i].name + "'");
    throw fail(recs[0].line, "not a results.csv header: " + std::to_string(f.size()) + " columns, expected " +
                                 std::to_string(cols.size()));
  }
  const std::size_t present = f.size();
  std::vector<BatchRow> rows;
  rows.reserve(recs.size() - 1);
  for (std::size_t r = 1; r < recs.size(); ++r) {
    const int line = recs[r].line;
    if (const std::string bad = fields(recs[r].text, f); !bad.empty()) throw fail(line, bad);
    if (f.size() != present)
      throw fail(line, std::to_string(f.size()) + " columns, expected " + std::to_string(present));
    std::set<Group> filled;
    for (std::size_t i = 0; i < present; ++i)
      if (!f[i].empty()) filled.insert(cols[i].group);
    BatchRow row;
    Scratch scratch;
    for (std::size_t i = 0; i < present; ++i) {
      if (cols[i].group != Group::Row && !filled.count(cols[i].group)) continue;
      if (const std::string bad = cols[i].read(row, scratch, f[i]); !bad.empty())
        throw fail(line, "column " + cols[i].name + ": '" + f[i] + "' " + bad);
    }
    if (filled.count(Group::FamilyParams)) row.params = scratch.params;
    if (filled.count(Group::LotFigures)) row.setLotFigures(scratch.lot);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<BatchRow> readCsvFile(const std::string& path) {
  return parseCsv(readInputFile(path, "results CSV"), path);
}

}  // namespace hypark
