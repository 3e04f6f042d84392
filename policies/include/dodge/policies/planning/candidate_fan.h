// The fan of candidate velocities and the clearance model of builtin:reactive, shared by the
// planner, the candidates action of training and the candidate_clearance observation component.
//
// A candidate's clearance is the closest the drone comes, beyond its reach, to the observed
// obstacles (each moving at its current velocity) and the bounds, if it keeps its current
// velocity for kLag while the controller turns and then flies the candidate. An obstacle is its
// bounding sphere when that is its shape (its nearest surface point is as near as the sphere's);
// any other part, and every part larger than kLargest (walls, floors, terrain, shelves), is the
// plane tangent to it at its nearest surface point, moving with it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "dodge/evaluation/policy.h"

namespace dodge {

// Wanted velocities, speeds (outermost) x headings x climb angles (innermost), headings and climbs
// centred on straight ahead (+x): speed (cos c cos h, cos c sin h, sin c).
std::vector<Eigen::Vector3d> CandidateFan(const std::vector<double>& speeds, int headings,
                                          double heading_step_deg, int climbs,
                                          double climb_step_deg);

// One obstacle slot as the model reads it: centre minus drone (3), bounding radius, velocity (3),
// signed surface distance, nearest surface point minus drone (3), all in world axes. A slot whose
// surface distance exceeds kFanEmptySlot / 10 is empty, and so is every slot after it.
constexpr int kFanSlotSize = 11;
constexpr double kFanEmptySlot = 1e9;
constexpr int kFanMaxSlots = kMaxFeatureSlots;
// The obstacles component that writes `count` such slots: the nearest by signed surface
// distance, those beyond 12 m empty.
component::Obstacles FanObstacles(int count);

class FanClearance {
 public:
  static constexpr double kBody = 0.25;         // m, the drone's reach from its centre
  static constexpr double kHorizon = 1.2;       // s, after the turn
  static constexpr double kLag = 0.25;          // s, how long the velocity takes to change
  static constexpr double kLargest = 5.0;       // m: larger bounding spheres are never spheres
  static constexpr double kPlaneHorizon = 0.9;  // s, after the turn, toward a part seen as a plane
  // m: a part whose nearest surface point is farther than its bounding sphere by more is not a
  // sphere
  static constexpr double kSphereTolerance = 0.05;
  static constexpr double kBoundMargin = 0.5;  // m, wanted from every bound
  static constexpr double kFloorMargin = 0.3;  // m, wanted from the floor besides

  // Reads the first `count` slots (at most kFanMaxSlots) of `slots`, up to the first empty one.
  void See(const double* slots, int count);
  // The clearance (m) of candidate velocity v for a drone at p with velocity v_now, with `box`
  // the distances to the bounds as world_box_distance gives them (x_min - x, x_max - x, y_min - y,
  // y_max - y, z_min - z, z_max - z; the x faces are not read). The bounds count at the end of
  // the horizon, with kBoundMargin (and kFloorMargin from the floor) taken off.
  double Clearance(const Eigen::Vector3d& p, const Eigen::Vector3d& v_now, const double* box,
                   const Eigen::Vector3d& v) const;
  // Where the drone is at the end of the horizon.
  static Eigen::Vector3d End(const Eigen::Vector3d& p, const Eigen::Vector3d& v_now,
                             const Eigen::Vector3d& v) {
    return p + v_now * kLag + v * kHorizon;
  }

  // What See read: each obstacle as the model takes it.
  struct Seen {
    Eigen::Vector3d rel0, vo, n;  // centre minus drone, velocity, unit normal toward a plane
    double radius = 0.0, reach = 0.0;
    bool plane = false;  // seen as the plane tangent at its nearest surface point
  };
  int count() const { return count_; }
  const Seen& seen(int k) const { return seen_[static_cast<size_t>(k)]; }

 private:
  std::array<Seen, kFanMaxSlots> seen_;
  int count_ = 0;
};

}  // namespace dodge
