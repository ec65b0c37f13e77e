#include "io/log_json.h"

#include <google/protobuf/util/json_util.h>

#include <cstdio>
#include <stdexcept>

namespace hypark {

namespace {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string orDash(const std::string& s) { return s.empty() ? "-" : s; }

}  // namespace

std::string recordToJson(const pb::LogRecord& record, bool pretty) {
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = pretty;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = true;
  std::string json;
  const auto status = google::protobuf::util::MessageToJsonString(record, &json, options);
  // Only a message that is not a hypark message could fail here.
  if (!status.ok()) throw std::runtime_error("cannot convert log record to JSON: " + status.ToString());
  // Pretty output ends with a newline, one-line output does not: make both end alike.
  while (!json.empty() && json.back() == '\n') json.pop_back();
  return json;
}

std::string summarizeLog(const LogReadResult& log) {
  std::string out;
  int headers = 0;
  int worlds = 0;
  int plans = 0;
  std::string plan_lines;
  for (const pb::LogRecord& r : log.records) {
    switch (r.record_case()) {
      case pb::LogRecord::kHeader: {
        ++headers;
        const pb::Header& h = r.header();
        std::string cmd;
        for (const std::string& a : h.command_line()) cmd += (cmd.empty() ? "" : " ") + a;
        out += "header: format " + std::to_string(h.format_version()) + ", hypark " + orDash(h.hypark_version()) +
               ", protobuf " + orDash(h.protobuf_version()) + ", sumo " + orDash(h.sumo_version()) + ", created " +
               orDash(h.created_utc()) + "\n";
        out += "  command line: " + orDash(cmd) + "\n";
        break;
      }
      case pb::LogRecord::kWorld:
        ++worlds;
        break;
      case pb::LogRecord::kPlan: {
        ++plans;
        const pb::PlanResult& res = r.plan().result();
        plan_lines += "  plan " + orDash(r.plan().request().name()) + ": " + orDash(res.status());
        // An unsolved query has no path: a length of 0 would read as a result.
        if (res.solved())
          plan_lines +=
              ", length " + fixed(res.metrics().length_m(), 2) + " m, cusps " + std::to_string(res.metrics().cusps());
        else
          plan_lines += ", length -, cusps -";
        plan_lines += ", plan " + fixed(res.plan_ms(), 1) + " ms";
        if (!res.solved() && !res.reason().empty()) plan_lines += " (" + res.reason() + ")";
        plan_lines += "\n";
        break;
      }
      case pb::LogRecord::RECORD_NOT_SET:
        break;
    }
  }
  out += "records: " + std::to_string(log.records.size()) + " (" + std::to_string(headers) + " header, " +
         std::to_string(worlds) + " world, " + std::to_string(plans) + " plan)\n";
  out += plan_lines;
  if (log.truncated_tail) out += "warning: " + log.warning + "\n";
  return out;
}

}  // namespace hypark
