#include "plan/roadmap_key.h"

#include <openssl/evp.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace hypark {

namespace {

/// Canonical bytes of a part: every number in a fixed width, little-endian,
/// doubles by their bit pattern (so -0.0 and 0.0 differ, as they may in a build).
class CanonicalBytes {
 public:
  void add(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
  }
  void add(double v) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    add(bits);
  }
  void add(int v) { add(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  void add(const std::string& s) {
    add(static_cast<std::uint64_t>(s.size()));
    bytes_ += s;
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

RoadmapKey::Part part(std::string name, const CanonicalBytes& b) { return {std::move(name), sha256Hex(b.bytes())}; }

}  // namespace

std::string sha256Hex(std::string_view bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 failed (OpenSSL libcrypto)");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (unsigned int i = 0; i < len; ++i) {
    hex.push_back(kHex[md[i] >> 4]);
    hex.push_back(kHex[md[i] & 0xF]);
  }
  return hex;
}

std::string RoadmapKey::digest() const {
  CanonicalBytes b;
  for (const Part& p : parts) {
    b.add(p.name);
    b.add(p.digest);
  }
  return sha256Hex(b.bytes());
}

std::string RoadmapKey::firstDifference(const RoadmapKey& other) const {
  if (parts.size() != other.parts.size()) return "parts";
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i].name != other.parts[i].name) return "parts";
    if (parts[i].digest != other.parts[i].digest) return parts[i].name;
  }
  return "";
}

RoadmapWorldKey roadmapWorldKey(const WorldSpec& world, const CarModel& car, const CollisionConfig& collision) {
  RoadmapWorldKey key;
  CanonicalBytes format;
  format.add(kRoadmapFormatVersion);
  key.parts.push_back(part("format", format));
  // Ids are kept: they name what the start or goal overlaps, not the roadmap,
  // but two worlds that differ only in them are rare and a rebuild is cheap.
  CanonicalBytes obstacles;
  obstacles.add(static_cast<std::uint64_t>(world.obstacles.size()));
  for (const Obstacle& o : world.obstacles) {
    obstacles.add(static_cast<int>(o.kind));
    obstacles.add(o.id);
    obstacles.add(o.width_m);
    obstacles.add(static_cast<std::uint64_t>(o.points.size()));
    for (const Point2& p : o.points) {
      obstacles.add(p.x);
      obstacles.add(p.y);
    }
  }
  key.parts.push_back(part("obstacles", obstacles));
  CanonicalBytes bounds;
  for (const double v : {world.bounds.min_x, world.bounds.min_y, world.bounds.max_x, world.bounds.max_y}) bounds.add(v);
  key.parts.push_back(part("bounds", bounds));
  CanonicalBytes c;
  for (const double v : {car.wheelbase_m, car.front_overhang_m, car.rear_overhang_m, car.width_m, car.max_steer_rad})
    c.add(v);
  key.parts.push_back(part("car", c));
  CanonicalBytes col;
  col.add(collision.margin_m);
  col.add(collision.reduced_body_cell_m);
  key.parts.push_back(part("collision", col));
  return key;
}

RoadmapKey roadmapKey(const RoadmapWorldKey& world_key, const CprmConfig& config) {
  RoadmapKey key{world_key.parts};
  // What ControlRoadmap::build and ApproximateRoadmap::build read of the config.
  CanonicalBytes settings;
  settings.add(config.control_nodes_per_100m2);
  settings.add(config.max_control_nodes);
  settings.add(config.narrow_passage_share);
  settings.add(config.connect_radius_m);
  settings.add(config.max_neighbours);
  key.parts.push_back(part("roadmap settings", settings));
  CanonicalBytes seed;
  seed.add(config.seed);
  key.parts.push_back(part("seed", seed));
  return key;
}

}  // namespace hypark
