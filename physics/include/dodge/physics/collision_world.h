// The collision world: static and moving obstacles with their true shapes, and the drone's
// true body (central box + rotor discs, vehicle.h), answering the queries the evaluator needs:
//   - the first contact along one control step, continuously in time (`swept`), or at the
//     step's end only (`body`, and DodgeDrone's `point`: the drone's centre);
//   - the signed surface distance from the drone body to one object, or to the K nearest.
// Immutable after construction and safe to query from many threads at once.
//
// Which backend answers which query (both wrapped here; nothing outside includes them):
//   - broad phase over static objects: Bullet's AABB tree (btDbvt);
//   - signed distance and penetration, drone part vs sphere, box, capsule or cylinder: Bullet
//     GJK + EPA (btGjkEpaSolver2) with zero margins, spheres and capsules as their point or
//     segment core plus the radius;
//   - distance, drone part vs triangle mesh: FCL's BVH (OBBRSS) distance; 0 when overlapping
//     (FCL gives no depth for meshes);
//   - swept contact, every pair: ours, conservative advancement over the distances above;
//   - rays: Bullet's rayTestSingle (btDbvt for static candidates) for boxes, capsules,
//     cylinders and meshes; spheres analytically (Bullet's convex cast stops short of them).
// FCL's continuous collision and its signed-distance EPA are not used: the first crashes
// against meshes, the second aborts on an internal assertion for disc-sphere penetration
// (reproduced on these machines).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dodge/physics/motion.h"
#include "dodge/physics/shapes.h"
#include "dodge/physics/vehicle.h"

namespace dodge {

enum class CollisionMode { kPoint, kBody, kSwept };

// Every backend query option the world sets, in one line for results headers.
std::string CollisionBackendDescription();
const char* ToString(CollisionMode mode);
CollisionMode ParseCollisionMode(const std::string& text);  // throws InputError

struct WorldObject {
  std::string id;
  Shape shape;
  MotionPtr motion;  // static objects use MakeStaticMotion
};

// The drone at one sub-step boundary. Between two keyframes the drone moves exactly as the
// model integrates it: p(s) = p_k + v_k s + a s^2 / 2 with a = (v_k+1 - v_k) / h, and the
// attitude by slerp (within ~1e-6 rad of the RK4 attitude for a 2.5 ms sub-step).
struct DroneKeyframe {
  double t = 0.0;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
};

struct Contact {
  double t = 0.0;                                      // s, time of first contact
  size_t object = 0;                                   // index into the world's objects
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();   // on the obstacle's surface
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();  // unit, from the obstacle toward the drone
  double distance = 0.0;  // signed surface distance at t (<= tolerance; < 0 when penetrating)
};

struct ObjectDistance {
  size_t object = 0;
  double distance = 0.0;  // signed: negative when penetrating (0 for meshes)
  Eigen::Vector3d point_on_drone_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_on_object_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_object_W = Eigen::Vector3d::Zero();  // velocity of the object's origin
  bool present = true;
};

struct RayHit {
  size_t object = 0;
  double distance = 0.0;  // m from the ray's origin
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_W = Eigen::Vector3d::Zero();  // surface normal, against the ray
};

struct CollisionOptions {
  // Swept contact reports a contact once the surfaces are this close (m); conservative
  // advancement never steps past a contact, so the reported time is at most
  // tolerance / closing speed early.
  double contact_tolerance = 1e-4;
};

class CollisionWorld {
 public:
  CollisionWorld(std::vector<WorldObject> objects, const VehicleParams& vehicle,
                 const CollisionOptions& options = {});
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  size_t num_objects() const;
  const WorldObject& object(size_t i) const;
  const CollisionOptions& options() const;
  // Radius of a sphere about the body origin containing the whole drone body.
  double drone_bounding_radius() const;
  // The vehicle's dynamics, for observations that predict its motion.
  const DynamicsParams<double>& dynamics() const;

  // First contact during the control step spanned by `path` (at least two keyframes).
  std::optional<Contact> FirstContact(const std::vector<DroneKeyframe>& path,
                                      CollisionMode mode) const;

  // Signed distance from the drone body at (p_WB, q_WB) to object i at time t.
  ObjectDistance Distance(size_t object, const Eigen::Vector3d& p_WB,
                          const Eigen::Quaterniond& q_WB, double t) const;
  // The k objects nearest to the drone body by signed surface distance at time t (present
  // objects only), nearest first; ties in object order.
  std::vector<ObjectDistance> Nearest(const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB,
                                      double t, size_t k) const;

  // The first surface a ray from `from_W` toward `to_W` hits at time t (obstacles posed at t),
  // within the segment; for a later depth sensor.
  std::optional<RayHit> CastRay(const Eigen::Vector3d& from_W, const Eigen::Vector3d& to_W,
                                double t) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dodge
