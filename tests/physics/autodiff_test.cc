// The model is templated so that the system-identification fit can differentiate it with
// ceres::Jet: check Jet derivatives of a 1 s flight against central finite differences.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "dodge/physics/quadrotor.h"
#include "dodge/physics/vehicle.h"

namespace dodge {
namespace {

using Jet = ceres::Jet<double, 4>;

// Final state of a 1 s manoeuvre as a vector (p, v, w, motor speeds).
template <typename T>
Eigen::Matrix<T, 13, 1> Fly(const DynamicsParams<T>& p) {
  QuadState<T> s;
  s.p_WB = Vector3<T>(T(0), T(0), T(1));
  s.motor_speeds = Vector4<T>::Constant(T(900.0));
  const DynamicsOptions options;
  for (int k = 0; k < 50; ++k) {
    const double phase = 0.1 * k;
    const Command<T> cmd =
        Command<T>::Ctbr(T(11.0 + 4.0 * std::sin(phase)),
                         Vector3<T>(T(2.0 * std::sin(phase)), T(-1.5 * std::cos(phase)), T(0.8)));
    Step(p, cmd, 0.02, options, &s);
  }
  Eigen::Matrix<T, 13, 1> out;
  out << s.p_WB, s.v_WB, s.w_WB_B, s.motor_speeds;
  return out;
}

// The four parameters a fit would estimate: c0, tau, kappa, Jxx.
void Set(DynamicsParams<double>* p, int i, double value) {
  switch (i) {
    case 0:
      p->thrust_map(0) = value;
      break;
    case 1:
      p->motor_time_constant = value;
      break;
    case 2:
      p->yaw_torque_coefficient = value;
      break;
    default:
      p->inertia(0, 0) = value;
      break;
  }
}
double Get(const DynamicsParams<double>& p, int i) {
  switch (i) {
    case 0:
      return p.thrust_map(0);
    case 1:
      return p.motor_time_constant;
    case 2:
      return p.yaw_torque_coefficient;
    default:
      return p.inertia(0, 0);
  }
}

TEST(Autodiff, JetDerivativesMatchFiniteDifferences) {
  const DynamicsParams<double> base = VehicleParams::Preset("dodgedrone").dynamics();
  DynamicsParams<Jet> jet_params = base.Cast<Jet>();
  jet_params.thrust_map(0).v[0] = 1.0;
  jet_params.motor_time_constant.v[1] = 1.0;
  jet_params.yaw_torque_coefficient.v[2] = 1.0;
  jet_params.inertia(0, 0).v[3] = 1.0;
  jet_params.UpdateDerived();
  const Eigen::Matrix<Jet, 13, 1> out = Fly(jet_params);

  const Eigen::Matrix<double, 13, 1> nominal = Fly(base);
  // Same values as the double instantiation (Eigen orders some double sums differently).
  for (int r = 0; r < 13; ++r)
    EXPECT_NEAR(out(r).a, nominal(r), 1e-12 * std::max(1.0, std::abs(nominal(r))));

  for (int i = 0; i < 4; ++i) {
    const double x = Get(base, i);
    const double h = 1e-5 * x;
    DynamicsParams<double> plus = base, minus = base;
    Set(&plus, i, x + h);
    Set(&minus, i, x - h);
    plus.UpdateDerived();
    minus.UpdateDerived();
    const Eigen::Matrix<double, 13, 1> fd = (Fly(plus) - Fly(minus)) / (2 * h);
    // Compare sensitivities to a relative parameter change, x d(out)/dx: the parameters span
    // six orders of magnitude, and the finite difference is good to ~1e-10 in these units.
    for (int r = 0; r < 13; ++r) {
      const double ad_scaled = x * out(r).v[i];
      const double fd_scaled = x * fd(r);
      EXPECT_NEAR(ad_scaled, fd_scaled, 1e-8 + 1e-5 * std::abs(fd_scaled))
          << "parameter " << i << " output " << r;
    }
    EXPECT_GT((x * fd).norm(), 1e-3) << "parameter " << i << " has no effect on the flight";
  }
}

}  // namespace
}  // namespace dodge
