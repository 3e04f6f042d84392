#include "dodge/physics/tracking.h"

#include <algorithm>
#include <cmath>

namespace dodge {

Command<double> TrackAcceleration(const DynamicsParams<double>& d, const Eigen::Matrix3d& R_WB,
                                  const Eigen::Vector3d& a_cmd_W, double yaw_des) {
  using G = TrackingGains;
  const double a_max = G::kThrustFraction * d.collective_thrust_max;
  Eigen::Vector3d a_des = a_cmd_W + Eigen::Vector3d(0, 0, d.gravity);
  a_des.z() = std::max(a_des.z(), G::kMinUpward * d.gravity);
  if (a_des.norm() > a_max) a_des *= a_max / a_des.norm();
  const Eigen::Vector3d z_b = R_WB.col(2);
  const Eigen::Vector3d z_des = a_des.normalized();
  const double thrust = std::clamp(a_des.dot(z_b), 0.0, d.collective_thrust_max);
  const Eigen::Vector3d err_B = R_WB.transpose() * z_b.cross(z_des);
  const double yaw = std::atan2(R_WB(1, 0), R_WB(0, 0));
  const double yaw_err = std::remainder(yaw_des - yaw, 2.0 * M_PI);
  Eigen::Vector3d w(G::kAttitude * err_B.x(), G::kAttitude * err_B.y(), G::kYaw * yaw_err);
  w = w.cwiseMax(-d.body_rate_limit).cwiseMin(d.body_rate_limit);
  return Command<double>::Ctbr(thrust, w);
}

}  // namespace dodge
