#include "dodge/policies/planning/candidate_fan.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace dodge {

std::vector<Eigen::Vector3d> CandidateFan(const std::vector<double>& speeds, int headings,
                                          double heading_step_deg, int climbs,
                                          double climb_step_deg) {
  std::vector<Eigen::Vector3d> fan;
  fan.reserve(speeds.size() * static_cast<size_t>(std::max(0, headings * climbs)));
  const double deg = M_PI / 180.0;
  for (double speed : speeds)
    for (int h = 0; h < headings; ++h)
      for (int c = 0; c < climbs; ++c) {
        const double yaw = (h - 0.5 * (headings - 1)) * heading_step_deg * deg;
        const double climb = (c - 0.5 * (climbs - 1)) * climb_step_deg * deg;
        fan.push_back(speed * Eigen::Vector3d(std::cos(climb) * std::cos(yaw),
                                              std::cos(climb) * std::sin(yaw), std::sin(climb)));
      }
  return fan;
}

component::Obstacles FanObstacles(int count) {
  component::Obstacles obs;
  obs.count = count;
  obs.fields = {ObstacleField::kRelativePositionWorld, ObstacleField::kRadius,
                ObstacleField::kVelocityWorld, ObstacleField::kSurfaceDistance,
                ObstacleField::kClosestPointWorld};
  obs.sort = component::Obstacles::Sort::kSurfaceDistance;
  obs.clip_range = 12.0;
  obs.pad_beyond_range = true;
  obs.padding = {0, 0, 0, 0, 0, 0, 0, kFanEmptySlot, 0, 0, 0};
  return obs;
}

void FanClearance::See(const double* slots, int count) {
  count_ = 0;
  for (; count_ < std::min(count, kFanMaxSlots); ++count_) {
    const double* f = slots + kFanSlotSize * count_;
    if (f[7] > kFanEmptySlot / 10) break;
    Seen& ob = seen_[static_cast<size_t>(count_)];
    ob.rel0 = Eigen::Vector3d(f[0], f[1], f[2]);
    ob.radius = f[3];
    ob.vo = Eigen::Vector3d(f[4], f[5], f[6]);
    const Eigen::Vector3d cp(f[8], f[9], f[10]);
    ob.reach = cp.norm();
    ob.plane = ob.radius > kLargest || ob.rel0.norm() - ob.radius < ob.reach - kSphereTolerance;
    if (ob.plane && ob.reach >= 1e-9) ob.n = cp / ob.reach;
  }
}

double FanClearance::Clearance(const Eigen::Vector3d& p, const Eigen::Vector3d& v_now,
                               const double* box, const Eigen::Vector3d& v) const {
  double clearance = 1e9;
  for (int k = 0; k < count_; ++k) {
    const Seen& ob = seen_[static_cast<size_t>(k)];
    const Eigen::Vector3d& rel0 = ob.rel0;
    const Eigen::Vector3d& vo = ob.vo;
    if (ob.plane) {
      // The tangent plane at its nearest point, moving with the part: how far the drone closes
      // in on it over the two legs.
      if (ob.reach < 1e-9) {
        clearance = -1.0;
        continue;
      }
      const Eigen::Vector3d u1 = (v_now - vo) * kLag, u2 = u1 + (v - vo) * kPlaneHorizon;
      clearance =
          std::min(clearance, ob.reach - kBody - std::max({0.0, ob.n.dot(u1), ob.n.dot(u2)}));
      continue;
    }
    // Two legs: the current velocity while the controller turns (kLag), then the candidate.
    const Eigen::Vector3d dv0 = vo - v_now;
    const double t0 =
        dv0.squaredNorm() > 1e-12 ? std::clamp(-rel0.dot(dv0) / dv0.squaredNorm(), 0.0, kLag) : 0.0;
    clearance = std::min(clearance, (rel0 + dv0 * t0).norm() - ob.radius - kBody);
    const Eigen::Vector3d rel = rel0 + dv0 * kLag;
    const Eigen::Vector3d dv = vo - v;  // obstacle relative to us
    const double t =
        dv.squaredNorm() > 1e-12 ? std::clamp(-rel.dot(dv) / dv.squaredNorm(), 0.0, kHorizon) : 0.0;
    clearance = std::min(clearance, (rel + dv * t).norm() - ob.radius - kBody);
  }
  // The bounds, at the end of the horizon.
  const Eigen::Vector3d end = End(p, v_now, v);
  const double y_min = p.y() + box[2], y_max = p.y() + box[3];
  const double z_min = p.z() + box[4], z_max = p.z() + box[5];
  const double bound_gap = std::min({end.y() - y_min, y_max - end.y(),
                                     end.z() - z_min - kFloorMargin, z_max - end.z()}) -
                           kBoundMargin;
  return std::min(clearance, bound_gap);
}

}  // namespace dodge
