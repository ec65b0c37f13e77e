#include "io/roadmap_file.h"

#include <stdexcept>

#include "core/version.h"
#include "io/input_error.h"
#include "io/input_file.h"
#include "io/output_file.h"
#include "proto/hypark.pb.h"

namespace hypark {

namespace {

pb::StoredRoadmap storedRoadmap(const RoadmapLibrary::Entry& e) {
  pb::StoredRoadmap out;
  for (const RoadmapKey::Part& p : e.key.parts) {
    pb::RoadmapKeyPart* part = out.add_key();
    part->set_name(p.name);
    part->set_digest(p.digest);
  }
  const ControlRoadmap& control = e.roadmap->control;
  for (const Point2& n : control.nodes()) {
    out.add_control_x(n.x);
    out.add_control_y(n.y);
  }
  for (const ControlRoadmap::Edge& ed : control.edges()) {
    out.add_control_u(ed.u);
    out.add_control_v(ed.v);
  }
  const ApproximateRoadmap& approx = e.roadmap->approx;
  for (const Pose2& s : approx.states()) {
    out.add_state_x(s.x);
    out.add_state_y(s.y);
    out.add_state_theta(s.theta);
  }
  for (const ApproximateRoadmap::Edge& ed : approx.edges()) {
    out.add_edge_from(ed.from);
    out.add_edge_to(ed.to);
    out.add_edge_gear(ed.gear == Gear::Forward ? 1 : -1);
    out.add_edge_length_m(ed.length_m);
  }
  out.set_min_radius_m(approx.minRadius_m());
  out.set_build_ms(e.roadmap->build_ms);
  return out;
}

/// The roadmap of `in`; std::invalid_argument says what is broken.
RoadmapLibrary::Entry roadmapEntry(const pb::StoredRoadmap& in) {
  RoadmapLibrary::Entry e;
  for (const pb::RoadmapKeyPart& p : in.key()) e.key.parts.push_back({p.name(), p.digest()});
  if (e.key.parts.empty()) throw std::invalid_argument("it has no key");
  if (in.control_x_size() != in.control_y_size() || in.control_u_size() != in.control_v_size())
    throw std::invalid_argument("its control roadmap's lists differ in length");
  if (in.state_x_size() != in.state_y_size() || in.state_x_size() != in.state_theta_size() ||
      in.edge_from_size() != in.edge_to_size() || in.edge_from_size() != in.edge_gear_size() ||
      in.edge_from_size() != in.edge_length_m_size())
    throw std::invalid_argument("its approximate roadmap's lists differ in length");
  std::vector<Point2> nodes;
  for (int i = 0; i < in.control_x_size(); ++i) nodes.push_back({in.control_x(i), in.control_y(i)});
  std::vector<ControlRoadmap::Edge> cedges;
  for (int i = 0; i < in.control_u_size(); ++i) cedges.push_back({in.control_u(i), in.control_v(i)});
  std::vector<Pose2> states;
  for (int i = 0; i < in.state_x_size(); ++i) states.push_back({in.state_x(i), in.state_y(i), in.state_theta(i)});
  std::vector<ApproximateRoadmap::Edge> edges;
  for (int i = 0; i < in.edge_from_size(); ++i) {
    const int gear = in.edge_gear(i);
    if (gear != 1 && gear != -1)
      throw std::invalid_argument("edge " + std::to_string(i) + " has gear " + std::to_string(gear));
    edges.push_back({in.edge_from(i), in.edge_to(i), gear == 1 ? Gear::Forward : Gear::Reverse, in.edge_length_m(i)});
  }
  CprmRoadmap rm;
  rm.control = ControlRoadmap::fromParts(std::move(nodes), std::move(cedges));
  rm.approx = ApproximateRoadmap::fromParts(std::move(states), std::move(edges), in.min_radius_m());
  rm.build_ms = in.build_ms();
  e.roadmap = std::make_shared<const CprmRoadmap>(std::move(rm));
  return e;
}

std::string roadmapsDigest(const pb::RoadmapFile& file) {
  std::string bytes;
  for (const pb::StoredRoadmap& r : file.roadmaps()) bytes += r.SerializeAsString();
  return sha256Hex(bytes);
}

}  // namespace

void writeRoadmapFile(const std::string& path, const RoadmapLibrary& library, const std::string& problem) {
  pb::RoadmapFile file;
  file.set_hypark_version(hyparkVersion());
  file.set_format_version(kRoadmapFormatVersion);
  file.set_problem(problem);
  for (const RoadmapLibrary::Entry& e : library.entries()) *file.add_roadmaps() = storedRoadmap(e);
  file.set_roadmaps_sha256(roadmapsDigest(file));
  std::string bytes;
  if (!file.SerializeToString(&bytes)) throw OutputError("cannot encode roadmap file " + path);
  try {
    writeOutputFile(path, bytes);
  } catch (const std::runtime_error& e) {
    throw OutputError(e.what());
  }
}

void readRoadmapFile(const std::string& path, RoadmapLibrary& library) {
  const std::string bytes = readInputFile(path, "roadmap file");
  pb::RoadmapFile file;
  if (bytes.empty() || !file.ParseFromString(bytes))
    throw InputError(path + ": not a roadmap file (it does not decode as one; truncated or another kind of file?)");
  if (file.roadmaps_sha256().empty())
    throw InputError(path + ": roadmap file is truncated or not a roadmap file (no checksum at its end)");
  if (file.format_version() != kRoadmapFormatVersion)
    throw InputError(path + ": roadmap format version " + std::to_string(file.format_version()) +
                     ", this hypark reads version " + std::to_string(kRoadmapFormatVersion) +
                     ": build it again with hypark roadmap build");
  if (roadmapsDigest(file) != file.roadmaps_sha256())
    throw InputError(path + ": roadmap file is corrupt (its checksum does not match its roadmaps)");
  for (int i = 0; i < file.roadmaps_size(); ++i) {
    try {
      const RoadmapLibrary::Entry e = roadmapEntry(file.roadmaps(i));
      library.add(e.key, e.roadmap);
    } catch (const std::invalid_argument& e) {
      throw InputError(path + ": roadmap " + std::to_string(i + 1) + " is broken: " + e.what());
    }
  }
}

void requireRoadmapFor(const RoadmapLibrary& library, const RoadmapKey& key, const std::string& path) {
  if (library.find(key)) return;
  throw InputError(path + ": the roadmap file does not match this problem: " + library.mismatch(key) +
                   " (build one for it with hypark roadmap build)");
}

}  // namespace hypark
