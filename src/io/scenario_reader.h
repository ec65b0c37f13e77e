#pragma once

#include <string>

#include "scenario/scenario_spec.h"

namespace hypark {

/// Reads a `hypark run` scenario: `path` is a scenario file in protobuf text
/// format (message hypark.pb.Scenario) or a folder holding `scenario.pbtxt`.
/// The sumocfg path becomes relative to the file's folder; an empty `name`
/// becomes the folder's name. Throws InputError "FILE:LINE:COLUMN: ..." for
/// syntax errors and unknown fields, "FILE: FIELD ..." for bad values (see
/// validateScenario).
ScenarioSpec readScenarioFile(const std::string& path);

/// readScenarioFile for the text of a scenario file already in memory: `file`
/// names it in messages, and relative paths are taken relative to its folder.
ScenarioSpec parseScenario(const std::string& text, const std::string& file);

/// Checks the spec before anything reaches SUMO and throws InputError
/// "SOURCE: FIELD ..." naming the first bad field: no sumocfg, ego or goal; a
/// negative space index; an empty lane; a non-finite number; a non-positive
/// limit or horizon; an unknown objective; a boundary that is not a simple
/// polygon of non-zero area, or a goal_pose outside the boundary.
void validateScenario(const ScenarioSpec& spec, const std::string& source);

/// The spec in text format, as readScenarioFile reads it back (logs keep it).
std::string scenarioText(const ScenarioSpec& spec);

}  // namespace hypark
