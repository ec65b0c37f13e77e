#pragma once

#include <string>
#include <vector>

#include "core/pose2.h"

namespace hypark {

// Helpers shared by the writers of SUMO scenario folders (tpcap_scenario,
// lot_generator).

/// What a scenario folder's `.sumocfg` names: its input files (relative to
/// it) and the simulated time.
struct SumoConfigXml {
  std::string net_file;
  std::string route_files;
  std::string additional_files;
  long begin_s{0};
  long end_s{0};
  double step_length_s{0.1};
  /// Starts the file with `<?xml version="1.0" encoding="UTF-8"?>`.
  bool xml_declaration{true};
};

/// The `.sumocfg` text: the inputs, the time (begin, end, step length) and no step log.
std::string sumoConfigXml(const SumoConfigXml& config);

/// A string literal of the protobuf text format.
std::string textFormatString(const std::string& s);

/// `s` quoted for /bin/sh.
std::string shellQuote(const std::string& s);

/// The first "Error:" line of a tool's output, else its first line that is
/// not a warning, else "no output".
std::string firstErrorLine(const std::string& output);

/// Runs `netconvert ARGS` (in `work_dir` when it is not empty) with its output
/// captured. Throws std::runtime_error "netconvert not found (...)" when it is
/// missing and "netconvert failed on WHAT: <first error line>" when it fails.
void runNetconvert(const std::string& args, const std::string& what, const std::string& work_dir = "");

/// The lane position (SUMO's, i.e. scaled to the lane's length attribute) of
/// the point of lane `lane_id`'s shape in the .net.xml `net` nearest to `p`;
/// throws std::runtime_error "NET: lane LANE misses WHAT by D m" when `p` is
/// farther than `tolerance_m` from it, or when the lane is missing or bad.
double lanePosition(const std::string& net, const std::string& lane_id, const Point2& p, double tolerance_m,
                    const std::string& what);

}  // namespace hypark
