#include "dodge/physics/thrust_stand.h"

#include <ceres/ceres.h>

#include <cmath>

#include "dodge/physics/errors.h"

namespace dodge {

namespace {

struct ThrustResidual {
  double w, thrust;
  template <typename T>
  bool operator()(const T* abc, T* r) const {
    r[0] = abc[0] * T(w * w) + abc[1] * T(w) + abc[2] - T(thrust);
    return true;
  }
};

struct QuadraticResidual {
  double w, thrust;
  template <typename T>
  bool operator()(const T* a, T* r) const {
    r[0] = a[0] * T(w * w) - T(thrust);
    return true;
  }
};

struct TorqueResidual {
  double thrust, torque;
  template <typename T>
  bool operator()(const T* kappa, T* r) const {
    r[0] = kappa[0] * T(thrust) - T(torque);
    return true;
  }
};

// Solves, then returns the standard errors: sqrt(diag(J^T J)^-1 * SSR / (n - p)).
std::vector<double> SolveWithErrors(ceres::Problem* problem, double* block, int size,
                                    size_t residuals, double* rms) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  options.function_tolerance = 1e-16;
  options.gradient_tolerance = 1e-16;
  options.parameter_tolerance = 1e-16;
  options.max_num_iterations = 50;
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem, &summary);
  const double ssr = 2.0 * summary.final_cost;
  *rms = std::sqrt(ssr / static_cast<double>(residuals));
  ceres::Covariance::Options cov_options;
  cov_options.algorithm_type = ceres::DENSE_SVD;
  ceres::Covariance covariance(cov_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{block, block}};
  std::vector<double> errors(static_cast<size_t>(size), 0.0);
  if (!covariance.Compute(blocks, problem)) {
    throw InputError(
        "thrust-stand fit: the table does not determine the parameters "
        "(too few distinct speeds?)");
  }
  std::vector<double> cov(static_cast<size_t>(size * size));
  covariance.GetCovarianceBlock(block, block, cov.data());
  const double dof = static_cast<double>(residuals) - size;
  for (int i = 0; i < size; ++i) {
    errors[static_cast<size_t>(i)] = std::sqrt(cov[static_cast<size_t>(i * size + i)] * ssr / dof);
  }
  return errors;
}

}  // namespace

ThrustStandFit FitThrustStand(const std::vector<ThrustStandSample>& samples, ThrustTerms terms) {
  const int p = terms == ThrustTerms::kFull ? 3 : 1;
  if (samples.size() < static_cast<size_t>(p) + 2) {
    throw InputError("thrust-stand fit: need at least " + std::to_string(p + 2) + " rows, found " +
                     std::to_string(samples.size()));
  }
  double w_scale = 0.0;
  for (const auto& s : samples) w_scale = std::max(w_scale, s.speed);
  if (!(w_scale > 0.0)) throw InputError("thrust-stand fit: every speed is 0");

  ThrustStandFit fit;
  fit.samples = samples.size();
  {
    // Unknowns scaled by the largest speed so the normal equations stay well conditioned:
    // thrust = a (w / w_s)^2 + b (w / w_s) + c.
    double abc[3] = {0.0, 0.0, 0.0};
    ceres::Problem problem;
    for (const auto& s : samples) {
      const double w = s.speed / w_scale;
      if (terms == ThrustTerms::kFull) {
        problem.AddResidualBlock(
            new ceres::AutoDiffCostFunction<ThrustResidual, 1, 3>(new ThrustResidual{w, s.thrust}),
            nullptr, abc);
      } else {
        problem.AddResidualBlock(new ceres::AutoDiffCostFunction<QuadraticResidual, 1, 1>(
                                     new QuadraticResidual{w, s.thrust}),
                                 nullptr, abc);
      }
    }
    std::vector<double> errors = SolveWithErrors(&problem, abc, p, samples.size(), &fit.thrust_rms);
    errors.resize(3, 0.0);
    fit.c0 = {abc[0] / (w_scale * w_scale), errors[0] / (w_scale * w_scale)};
    fit.c1 = {abc[1] / w_scale, errors[1] / w_scale};
    fit.c2 = {abc[2], errors[2]};
  }
  size_t with_torque = 0;
  for (const auto& s : samples) with_torque += s.torque.has_value() ? 1u : 0u;
  if (with_torque > 0) {
    if (with_torque != samples.size()) {
      throw InputError("thrust-stand fit: torque is given on some rows only");
    }
    double kappa[1] = {0.0};
    ceres::Problem problem;
    for (const auto& s : samples) {
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<TorqueResidual, 1, 1>(
                                   new TorqueResidual{s.thrust, *s.torque}),
                               nullptr, kappa);
    }
    double rms = 0.0;
    const std::vector<double> errors = SolveWithErrors(&problem, kappa, 1, samples.size(), &rms);
    fit.yaw_torque_coefficient = FittedValue{kappa[0], errors[0]};
    fit.torque_rms = rms;
  }
  return fit;
}

}  // namespace dodge
