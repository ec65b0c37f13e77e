#include "sumo/run_inputs.h"

#include <algorithm>

#include "sumo/goal_resolution.h"

namespace hypark {

namespace {

bool hasOption(const std::vector<std::string>& args, const std::string& name) {
  return std::find(args.begin(), args.end(), name) != args.end();
}

}  // namespace

RunInputs readRunInputs(const ScenarioSpec& spec, RunObserver& observer) {
  RunInputs in;
  in.files = readSumoConfig(spec.sumocfg);
  for (const std::string& f : in.files.additional_files) {
    std::vector<ParkingAreaXml> a = readParkingAreas(f);
    in.areas.insert(in.areas.end(), a.begin(), a.end());
  }
  in.vehicles = readRouteVehicles(in.files.route_files);
  for (const std::string& id : spec.managed_parking_areas)
    if (std::none_of(in.areas.begin(), in.areas.end(), [&](const ParkingAreaXml& a) { return a.id == id; })) {
      std::string known;
      for (const ParkingAreaXml& a : in.areas) known += (known.empty() ? "" : ", ") + a.id;
      throw SumoInputError("managed_parking_areas: unknown parking area \"" + id + "\" (the additional files have " +
                           (known.empty() ? std::string("none") : known) + ")");
    }
  if (!spec.managesLot() &&
      std::none_of(in.vehicles.begin(), in.vehicles.end(), [&](const RouteVehicle& v) { return v.id == spec.ego; })) {
    std::string list;
    for (const std::string& f : in.files.route_files) list += (list.empty() ? "" : ", ") + f;
    throw SumoInputError("unknown ego \"" + spec.ego + "\": no <vehicle> or <trip> with that id in " +
                         (list.empty() ? std::string("the routes (none listed in ") + spec.sumocfg + ")" : list));
  }
  if (const auto* g = std::get_if<ParkInGoal>(&spec.goal); g && g->space_index >= 0) findParkingLot(*g, in.areas);
  // Before SUMO: it crashes on some of these, or says only "Process Error".
  for (const std::string& note : checkSumoInputs(in.files, spec.ego, spec.ignore_polygon_types))
    observer.onInputNote(note);
  in.desired_max_speeds = readVTypeDesiredMaxSpeeds(in.files);
  return in;
}

std::vector<std::string> sumoArgs(const ScenarioSpec& spec, const RunInputs& inputs, const std::string& fcd_file) {
  std::vector<std::string> args{
      "-c", spec.sumocfg, "--collision.action", "warn", "--collision.mingap-factor", "0", "--no-step-log", "true"};
  if (!inputs.files.step_length_s && !hasOption(spec.sumo_args, "--step-length")) {
    args.push_back("--step-length");
    args.push_back("0.1");
  }
  if (!fcd_file.empty()) {
    args.push_back("--fcd-output");
    args.push_back(fcd_file);
  }
  args.insert(args.end(), spec.sumo_args.begin(), spec.sumo_args.end());
  return args;
}

}  // namespace hypark
