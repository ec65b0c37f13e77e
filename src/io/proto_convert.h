#pragma once

// Conversions between hypark's C++ types and the messages of proto/hypark.proto.
// This is the one io header that exposes generated protobuf types; the layers
// below io never see them.
//
// Round trips C++ → proto → C++ are exact: doubles are copied bit for bit and
// every field of the C++ types has a proto field. Two documented exceptions:
// strings that are not valid UTF-8 (proto3 refuses to parse them back) are
// stored with U+FFFD for each invalid byte, and PlanResult::input_costs is kept
// in input_metrics[i].cost, so it round-trips when it has one cost per input
// metrics entry (what the planner produces).
//
// fromProto() throws InputError naming the field for values that have no C++
// counterpart (an unspecified gear or obstacle kind, an unknown status, a
// negative or non-finite segment length). Callers reading a file prefix it
// with the file name.

#include <string>

#include "collision/obstacle.h"
#include "core/car_model.h"
#include "core/path.h"
#include "core/path_metrics.h"
#include "core/pose2.h"
#include "core/segment.h"
#include "plan/plan_problem.h"
#include "plan/plan_result.h"
#include "plan/planner_config.h"
#include "proto/hypark.pb.h"
#include "scenario/run_observer.h"
#include "scenario/run_outcome.h"
#include "scenario/scenario_spec.h"

namespace hypark {

/// `s` with every byte that is not part of a valid UTF-8 sequence replaced by
/// U+FFFD. proto3 refuses to parse string fields that are not UTF-8, so every
/// string put into a message goes through this (a Latin-1 file name would
/// otherwise make a whole log unreadable).
std::string validUtf8(const std::string& s);

pb::Pose2 toProto(const Pose2& p);
Pose2 fromProto(const pb::Pose2& m);

pb::Point2 toProto(const Point2& p);
Point2 fromProto(const pb::Point2& m);

pb::Gear toProto(Gear g);
Gear fromProto(pb::Gear g);

pb::Segment toProto(const Segment& s);
Segment fromProto(const pb::Segment& m);

pb::Path toProto(const Path& p);
Path fromProto(const pb::Path& m);

pb::Vehicle toProto(const CarModel& car);
CarModel fromProto(const pb::Vehicle& m);

pb::Obstacle toProto(const Obstacle& o);
Obstacle fromProto(const pb::Obstacle& m);

pb::Bounds toProto(const Bounds& b);
Bounds fromProto(const pb::Bounds& m);

pb::World toProto(const WorldSpec& w);
WorldSpec fromProto(const pb::World& m);

pb::LaneStrip toProto(const LaneStrip& l);
LaneStrip fromProto(const pb::LaneStrip& m);

/// An absent vehicle becomes CarModel{} (the TPCAP car); absent poses and
/// world are zero (problem_reader decides whether that is acceptable).
pb::PlanRequest toProto(const PlanProblem& p);
PlanProblem fromProto(const pb::PlanRequest& m);

/// `cost` fills PathMetrics.cost, which has no place in the C++ struct.
pb::PathMetrics toProto(const PathMetrics& m, double cost = 0.0);
/// The cost field is ignored: read it from the message.
PathMetrics fromProto(const pb::PathMetrics& m);

/// "solved", "start_in_collision", ... (plan/plan_result.h toString) and back.
PlanStatus statusFromString(const std::string& s);

pb::PlanResult toProto(const PlanResult& r);
PlanResult fromProto(const pb::PlanResult& m);

/// `objective` is written as the name of the cost preset the weights equal, or
/// "custom"; on reading, the weights are authoritative and objective is ignored.
pb::PlannerConfig toProto(const HybridConfig& c);
/// A single C-PRM run: written as a HybridConfig with k = 1 and threads = 1.
pb::PlannerConfig toProto(const CprmConfig& c);
HybridConfig fromProto(const pb::PlannerConfig& m);

/// Planner flags of a scenario or a batch configuration: unset stays unset.
pb::PlannerSettings toProto(const PlannerSettings& s);
PlannerSettings fromProto(const pb::PlannerSettings& m);

/// The scenario of `hypark run`; toProto writes every execution setting (the
/// defaults filled in) so a log states what was used.
pb::Scenario toProto(const ScenarioSpec& s);
ScenarioSpec fromProto(const pb::Scenario& m);

pb::SumoPose toProto(const SumoPose& p);
SumoPose fromProto(const pb::SumoPose& m);
pb::TakeOver toProto(const TakeOver& t);
TakeOver fromProto(const pb::TakeOver& m);
/// `t_s`: the simulation time the trajectory starts at.
pb::Trajectory toProto(const Trajectory& t, double t_s);
Trajectory fromProto(const pb::Trajectory& m);
pb::Step toProto(const RunStep& s);
RunStep fromProto(const pb::Step& m);
pb::Outcome toProto(const RunOutcome& o);
RunOutcome fromProto(const pb::Outcome& m);

}  // namespace hypark
