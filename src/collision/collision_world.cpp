#include "collision/collision_world.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "collision/convex_decomposition.h"
#include "core/path.h"
#include "core/polygon.h"

namespace hypark {

namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometry<double>>;

// Obstacles are extruded far beyond the car's height so that every 3-D
// overlap of the query shapes (all centred on z = 0) is a 2-D overlap.
constexpr double kPrismHalfHeight = 10.0;
constexpr double kQueryHeight = 2.0;

Geometry prism(const std::vector<Point2>& convex_ccw) {
  const int n = static_cast<int>(convex_ccw.size());
  auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const Point2& p : convex_ccw) verts->emplace_back(p.x, p.y, -kPrismHalfHeight);
  for (const Point2& p : convex_ccw) verts->emplace_back(p.x, p.y, kPrismHalfHeight);
  auto faces = std::make_shared<std::vector<int>>();
  // bottom (clockwise seen from above, so its normal points down), top, sides
  faces->push_back(n);
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  faces->push_back(n);
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convex<double>>(verts, n + 2, faces);
}

fcl::Transform3d planar(double x, double y, double theta) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translation() = fcl::Vector3d(x, y, 0.0);
  t.linear() = Eigen::AngleAxisd(theta, fcl::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

struct AnyCollision {
  fcl::CollisionRequestd request{1, false, 1, false, true, fcl::GST_INDEP};
  bool hit{false};
};

bool collideCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto* d = static_cast<AnyCollision*>(data);
  fcl::CollisionResultd result;
  fcl::collide(a, b, d->request, result);
  d->hit = result.isCollision();
  return d->hit;  // true stops the broad phase
}

struct NearestDistance {
  fcl::DistanceRequestd request{false, false, 1e-6, 1e-6, 1e-6, fcl::GST_INDEP};
  double min_distance{std::numeric_limits<double>::infinity()};
};

bool distanceCallback(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& dist) {
  auto* d = static_cast<NearestDistance*>(data);
  fcl::DistanceResultd result;
  fcl::distance(a, b, d->request, result);
  d->min_distance = std::min(d->min_distance, std::max(0.0, result.min_distance));
  dist = d->min_distance;
  return dist <= 0.0;
}

std::vector<Point2> ccw(std::vector<Point2> pts) {
  if (signedArea(pts) < 0) std::reverse(pts.begin(), pts.end());
  return pts;
}

}  // namespace

struct CollisionWorld::Fcl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<std::size_t> owner;  // objects[k] is a piece of obstacle owner[k]
  fcl::DynamicAABBTreeCollisionManagerd manager;
  Geometry grown_box;
  Geometry exact_box;
};

CollisionWorld::CollisionWorld(const WorldSpec& world, const CarModel& car, const CollisionConfig& config)
    : car_(car),
      config_(config),
      bounds_(world.bounds),
      // Coarser cells for huge areas keep the field within ~4 million cells.
      grid_(world, std::max(config.reduced_body_cell_m,
                            std::sqrt(std::max(0.0, world.bounds.width() * world.bounds.height()) / 4e6))),
      fcl_(std::make_unique<Fcl>()) {
  car_.validate();
  if (!(config_.margin_m > 0.0)) throw std::invalid_argument("collision margin must be > 0");
  std::vector<fcl::CollisionObjectd*> raw;
  auto add = [&](const Geometry& g, const fcl::Transform3d& tf) {
    fcl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(g, tf));
    fcl_->owner.push_back(obstacle_names_.size() - 1);
    raw.push_back(fcl_->objects.back().get());
  };
  for (const Obstacle& ob : world.obstacles) {
    obstacle_names_.push_back(ob.id.empty() ? "obstacles[" + std::to_string(obstacle_names_.size()) + "]"
                                            : "\"" + ob.id + "\"");
    switch (ob.kind) {
      case ObstacleKind::Polygon:
      case ObstacleKind::Car:
        for (const auto& piece : convexPieces(ob.points)) add(prism(ccw(piece)), fcl::Transform3d::Identity());
        break;
      case ObstacleKind::Wall: {
        // Each stretch is a box; a cylinder at every inner vertex fills the
        // wedge the boxes leave open on the outside of a bend.
        const double w = ob.width_m;
        for (std::size_t i = 0; i + 1 < ob.points.size(); ++i) {
          const Point2& a = ob.points[i];
          const Point2& b = ob.points[i + 1];
          const double len = std::hypot(b.x - a.x, b.y - a.y);
          if (len == 0.0) continue;
          add(std::make_shared<fcl::Boxd>(len, w, 2 * kPrismHalfHeight),
              planar(0.5 * (a.x + b.x), 0.5 * (a.y + b.y), std::atan2(b.y - a.y, b.x - a.x)));
        }
        for (std::size_t i = 1; i + 1 < ob.points.size(); ++i)
          add(std::make_shared<fcl::Cylinderd>(0.5 * w, 2 * kPrismHalfHeight),
              planar(ob.points[i].x, ob.points[i].y, 0.0));
        break;
      }
    }
  }
  for (auto& o : fcl_->objects) o->computeAABB();
  fcl_->manager.registerObjects(raw);
  fcl_->manager.setup();
  const double grow = 2.0 * config_.margin_m;
  fcl_->grown_box = std::make_shared<fcl::Boxd>(car_.length_m() + grow, car_.width_m + grow, kQueryHeight);
  fcl_->exact_box = std::make_shared<fcl::Boxd>(car_.length_m(), car_.width_m, kQueryHeight);
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

std::size_t CollisionWorld::pieceCount() const { return fcl_->objects.size(); }

bool CollisionWorld::footprintInBounds(const Pose2& pose, double grow_m) const {
  // The footprint is convex and the bounds a box: inside iff every corner is.
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double back = -car_.rear_overhang_m - grow_m;
  const double front = car_.wheelbase_m + car_.front_overhang_m + grow_m;
  const double half = 0.5 * car_.width_m + grow_m;
  for (const double lx : {back, front})
    for (const double ly : {-half, half})
      if (!bounds_.contains({pose.x + c * lx - s * ly, pose.y + s * lx + c * ly})) return false;
  return true;
}

bool CollisionWorld::boxCollides(const Pose2& pose, bool grown) const {
  const double off = car_.centerOffset_m();
  fcl::CollisionObjectd query(
      grown ? fcl_->grown_box : fcl_->exact_box,
      planar(pose.x + off * std::cos(pose.theta), pose.y + off * std::sin(pose.theta), pose.theta));
  AnyCollision data;
  fcl_->manager.collide(&query, &data, collideCallback);
  return data.hit;
}

std::string CollisionWorld::blockerOf(const Pose2& pose, bool grown) const {
  const double grow = grown ? config_.margin_m : 0.0;
  if (!footprintInBounds(pose, grow)) return "the bounds";
  const double off = car_.centerOffset_m();
  const fcl::CollisionObjectd query(
      grown ? fcl_->grown_box : fcl_->exact_box,
      planar(pose.x + off * std::cos(pose.theta), pose.y + off * std::sin(pose.theta), pose.theta));
  // Piece by piece, without the broad phase: only asked when a pose is
  // already known to collide, to say with what.
  for (std::size_t k = 0; k < fcl_->objects.size(); ++k) {
    fcl::CollisionResultd result;
    fcl::collide(&query, fcl_->objects[k].get(), fcl::CollisionRequestd(), result);
    if (result.isCollision()) return "obstacle " + obstacle_names_[fcl_->owner[k]];
  }
  return "";
}

bool CollisionWorld::collides(const Pose2& pose) const {
  // The grown box lies within the margin of the exact one: free when the
  // cover is that far from everything.
  if (coverBound_m(pose) >= config_.margin_m) return false;
  return !footprintInBounds(pose, config_.margin_m) || boxCollides(pose, true);
}

bool CollisionWorld::collidesExact(const Pose2& pose) const {
  return !footprintInBounds(pose, 0.0) || boxCollides(pose, false);
}

double CollisionWorld::sampleStep_m(double curvature) const {
  return 2.0 * config_.margin_m / (1.0 + std::abs(curvature) * car_.maxCornerRadius_m());
}

bool CollisionWorld::probeCollides(const Path& p, double spacing_m) const {
  for (const PathSample& smp : p.sample(spacing_m))
    if (collides(smp.pose)) return true;
  return false;
}

double CollisionWorld::freeDistance_m(const Pose2& pose) const {
  return std::max(0.0, clearance(pose) - config_.margin_m);
}

double CollisionWorld::boundsClearance(const Pose2& pose) const {
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  const double back = -car_.rear_overhang_m;
  const double front = car_.wheelbase_m + car_.front_overhang_m;
  const double half = 0.5 * car_.width_m;
  // A linear function on a convex polygon is smallest at a corner, so the
  // nearest approach of the footprint to each side is a corner's.
  double slack = std::numeric_limits<double>::infinity();
  for (const double lx : {back, front})
    for (const double ly : {-half, half}) {
      const double x = pose.x + c * lx - s * ly, y = pose.y + s * lx + c * ly;
      slack = std::min({slack, x - bounds_.min_x, bounds_.max_x - x, y - bounds_.min_y, bounds_.max_y - y});
    }
  return std::max(0.0, slack);
}

double CollisionWorld::freeLength_m(const Segment& seg) const {
  if (collides(seg.start)) return 0.0;
  const double lipschitz = 1.0 + std::abs(seg.curvature) * car_.maxCornerRadius_m();
  const double step = sampleStep_m(seg.curvature);
  // Near obstacles a distance query buys less than a step, so after a short
  // advance the next few poses are only checked (a check is ~3× cheaper).
  constexpr int kDenseRun = 8;
  double s = 0.0;
  int dense_left = 0;
  while (s < seg.length_m) {
    if (dense_left == 0) {
      // The exact distance, not the distance field's bound: the poses
      // sampled then move continuously with the inputs, and a problem
      // shifted by a rounding error samples (and plans) the same.
      const double safe = freeDistance_m(seg.poseAt(s)) / lipschitz;
      if (safe >= step) {
        s = std::min(seg.length_m, s + safe);
        continue;
      }
      dense_left = kDenseRun;
    }
    --dense_left;
    const double next = std::min(seg.length_m, s + step);
    if (collides(seg.poseAt(next))) return s;
    s = next;
  }
  return seg.length_m;
}

bool CollisionWorld::collides(const Segment& s) const {
  if (collides(s.start) || collides(s.end())) return true;
  return freeLength_m(s) < s.length_m;
}

bool CollisionWorld::collides(const Path& p) const {
  for (const Segment& s : p.segments())
    if (collides(s)) return true;
  return false;
}

bool CollisionWorld::bodyMayTravel(const Pose2& a, const Pose2& b) const {
  const double off = car_.centerOffset_m();
  auto centre = [&](const Pose2& p) { return Point2{p.x + off * std::cos(p.theta), p.y + off * std::sin(p.theta)}; };
  return grid_.discMayTravel(centre(a), centre(b), 0.5 * car_.width_m);
}

double CollisionWorld::clearance(const Pose2& pose) const {
  const double to_bounds = boundsClearance(pose);
  // Out of (or touching) the bounds: no obstacle can be nearer than that.
  if (to_bounds == 0.0) return 0.0;
  return std::min(to_bounds, obstacleClearance(pose));
}

double CollisionWorld::coverBound_m(const Pose2& pose) const {
  // kCoverDiscs discs along the axis cover the footprint, each an equal
  // slice of its length: the footprint is at least as far from everything
  // (bounds included, the field holds them) as the nearest disc's centre
  // less its radius. Eight discs overshoot the car's sides by ~5 cm (three
  // did by 30), so a pose half a metre from a thin divider is settled here
  // instead of by an FCL distance query; a lookup costs far less than one.
  constexpr int kCoverDiscs = 8;
  const double slice = car_.length_m() / kCoverDiscs;
  const double radius = std::hypot(0.5 * slice, 0.5 * car_.width_m);
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double back = car_.centerOffset_m() - 0.5 * car_.length_m() + 0.5 * slice;
  double bound = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kCoverDiscs; ++k) {
    const double along = back + k * slice;
    bound = std::min(bound, grid_.lowerBoundDistance({pose.x + along * c, pose.y + along * s}) - radius);
  }
  return bound;
}

double CollisionWorld::clearanceBelow(const Pose2& pose, double cap) const {
  const double bound = coverBound_m(pose);
  return bound >= cap ? bound : clearance(pose);
}

double CollisionWorld::obstacleClearance(const Pose2& pose) const {
  const double off = car_.centerOffset_m();
  fcl::CollisionObjectd query(
      fcl_->exact_box, planar(pose.x + off * std::cos(pose.theta), pose.y + off * std::sin(pose.theta), pose.theta));
  if (fcl_->objects.empty()) return std::numeric_limits<double>::infinity();
  AnyCollision hit;
  fcl_->manager.collide(&query, &hit, collideCallback);
  if (hit.hit) return 0.0;
  NearestDistance data;
  fcl_->manager.distance(&query, &data, distanceCallback);
  return data.min_distance;
}

}  // namespace hypark
