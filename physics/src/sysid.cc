#include "dodge/physics/sysid.h"

#include <ceres/ceres.h>
#include <ceres/dynamic_autodiff_cost_function.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "dodge/physics/errors.h"

namespace dodge {

namespace {

constexpr int kResidualsPerRow = 16;  // p (3), v (3), w (3), motor speeds (4), accelerometer (3)

template <typename T>
T& ParameterRef(DynamicsParams<T>* p, SysIdParameter which) {
  switch (which) {
    case SysIdParameter::kC0:
      return p->thrust_map(0);
    case SysIdParameter::kMotorTimeConstant:
      return p->motor_time_constant;
    case SysIdParameter::kYawTorqueCoefficient:
      return p->yaw_torque_coefficient;
    case SysIdParameter::kJxx:
      return p->inertia(0, 0);
    case SysIdParameter::kJyy:
      return p->inertia(1, 1);
    case SysIdParameter::kJzz:
      return p->inertia(2, 2);
    case SysIdParameter::kDragX:
      return p->drag_linear(0);
    case SysIdParameter::kDragY:
      return p->drag_linear(1);
    case SysIdParameter::kDragZ:
      return p->drag_linear(2);
    case SysIdParameter::kRateGainX:
      return p->rate_gain(0);
    case SysIdParameter::kRateGainY:
      return p->rate_gain(1);
    case SysIdParameter::kRateGainZ:
      return p->rate_gain(2);
    case SysIdParameter::kC1:
      return p->thrust_map(1);
    case SysIdParameter::kC2:
      return p->thrust_map(2);
    case SysIdParameter::kDragCubicX:
      return p->drag_cubic(0);
    case SysIdParameter::kDragCubicY:
      return p->drag_cubic(1);
    case SysIdParameter::kDragCubicZ:
      return p->drag_cubic(2);
    case SysIdParameter::kMotorSpeedMin:
      return p->motor_speed_min;
    case SysIdParameter::kMotorSpeedMax:
      return p->motor_speed_max;
  }
  return p->thrust_map(0);
}

template <typename T>
T ParameterValue(const DynamicsParams<T>& p, SysIdParameter which) {
  return ParameterRef(const_cast<DynamicsParams<T>*>(&p), which);  // read only
}

// Each unknown is value = initial + unit (x - 1) with x starting at 1: a scale factor
// (unit = initial) for parameters that start non-zero, an offset on a typical size for those
// that may start at zero (drag: 10 % of the mass per m/s).
// c1 and c2 always take an offset on a typical size (they may be zero or change sign): a tenth
// of the hover thrust per rotor, over the hover speed for c1. Cubic drag: a hundredth of the
// mass (1 N of drag per kg at 10 m/s), searched up to ten times that.
bool IsThrustOffset(SysIdParameter which) {
  return which == SysIdParameter::kC1 || which == SysIdParameter::kC2;
}

double Unit(const DynamicsParams<double>& p, SysIdParameter which) {
  const double initial = ParameterValue(p, which);
  const double hover_thrust = p.mass * p.gravity / kNumRotors;
  const double hover_speed = std::sqrt(hover_thrust / p.thrust_map(0));
  if (which == SysIdParameter::kC1) return 0.1 * hover_thrust / hover_speed;
  if (which == SysIdParameter::kC2) return 0.1 * hover_thrust;
  if (initial != 0.0) return std::abs(initial);
  if (which == SysIdParameter::kMotorSpeedMin) return 0.1 * hover_speed;
  if (which == SysIdParameter::kDragCubicX || which == SysIdParameter::kDragCubicY ||
      which == SysIdParameter::kDragCubicZ)
    return 0.01 * p.mass;
  return 0.1 * p.mass;
}

bool IsDrag(SysIdParameter which) {
  return which == SysIdParameter::kDragX || which == SysIdParameter::kDragY ||
         which == SysIdParameter::kDragZ || which == SysIdParameter::kDragCubicX ||
         which == SysIdParameter::kDragCubicY || which == SysIdParameter::kDragCubicZ;
}

template <typename T>
QuadState<T> CastState(const QuadState<double>& s) {
  QuadState<T> out;
  out.p_WB = s.p_WB.cast<T>();
  out.q_WB = s.q_WB.cast<T>();
  out.v_WB = s.v_WB.cast<T>();
  out.w_WB_B = s.w_WB_B.cast<T>();
  out.motor_speeds = s.motor_speeds.cast<T>();
  return out;
}

template <typename T>
Command<T> CastCommand(const Command<double>& c) {
  Command<T> out;
  out.kind = c.kind == Command<double>::Kind::kRotorThrusts
                 ? Command<T>::Kind::kRotorThrusts
                 : Command<T>::Kind::kCollectiveThrustBodyRates;
  out.collective_thrust = T(c.collective_thrust);
  out.w_cmd_B = c.w_cmd_B.cast<T>();
  out.rotor_thrusts = c.rotor_thrusts.cast<T>();
  return out;
}

// A window's start state is an unknown too (multiple shooting): p, v, w, motor speeds and a
// small body-frame attitude correction d, q = q_measured (x) normalise(1, d / 2).
constexpr int kStartStateSize = 16;

template <typename T>
QuadState<T> StartState(const QuadState<double>& measured, const T* x) {
  QuadState<T> s;
  s.p_WB = Vector3<T>(x[0], x[1], x[2]);
  s.v_WB = Vector3<T>(x[3], x[4], x[5]);
  s.w_WB_B = Vector3<T>(x[6], x[7], x[8]);
  s.motor_speeds = Vector4<T>(x[9], x[10], x[11], x[12]);
  Eigen::Quaternion<T> delta(T(1), T(0.5) * x[13], T(0.5) * x[14], T(0.5) * x[15]);
  delta.normalize();
  s.q_WB = measured.q_WB.cast<T>() * delta;
  return s;
}

std::vector<double> MeasuredStart(const QuadState<double>& m, const LogSignals& signals,
                                  const Vector4<double>& hover_speeds) {
  if (!signals.motor_speeds) {
    QuadState<double> with = m;
    with.motor_speeds = hover_speeds;
    return MeasuredStart(with, LogSignals{}, hover_speeds);
  }
  return {m.p_WB.x(),
          m.p_WB.y(),
          m.p_WB.z(),
          m.v_WB.x(),
          m.v_WB.y(),
          m.v_WB.z(),
          m.w_WB_B.x(),
          m.w_WB_B.y(),
          m.w_WB_B.z(),
          m.motor_speeds(0),
          m.motor_speeds(1),
          m.motor_speeds(2),
          m.motor_speeds(3),
          0.0,
          0.0,
          0.0};
}

// Ties a window's start state to the measurement, weighted by the measurement noise.
struct StartPrior {
  std::vector<double> measured;
  std::array<double, kStartStateSize> sigma;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    for (int i = 0; i < kStartStateSize; ++i) {
      r[i] = (x[i] - T(measured[static_cast<size_t>(i)])) / sigma[static_cast<size_t>(i)];
    }
    return true;
  }
};

// One shooting window: start at the window's start state, fly the logged commands, compare.
// The unknowns are scale factors on the initial values (all near 1: well conditioned).
struct Window {
  const DynamicsParams<double>* initial;
  const std::vector<SysIdParameter>* free;
  const std::vector<LogSample>* log;
  const SysIdOptions* options;
  size_t start, steps;
  bool fits_drag;  // take the drag path, which carries the drag derivatives

  template <typename T>
  bool operator()(T const* const* blocks, T* residuals) const {
    const T* scales = blocks[0];
    DynamicsParams<T> p = initial->Cast<T>();
    p.always_drag = fits_drag;
    for (size_t k = 0; k < free->size(); ++k) {
      const SysIdParameter which = (*free)[k];
      ParameterRef(&p, which) =
          T(ParameterValue(*initial, which)) + T(Unit(*initial, which)) * (scales[k] - T(1));
    }
    p.UpdateDerived();
    QuadState<T> s = StartState<T>((*log)[start].state, blocks[1]);
    for (size_t j = 0; j < steps; ++j) {
      const LogSample& now = (*log)[start + j];
      const LogSample& next = (*log)[start + j + 1];
      Step(p, CastCommand<T>(now.command), next.t - now.t, options->dynamics, &s);
      T* r = residuals + j * kResidualsPerRow;
      const LogSignals& has = options->signals;
      for (int i = 0; i < kResidualsPerRow; ++i) r[i] = T(0);  // signals the log lacks
      for (int i = 0; i < 3; ++i) {
        if (has.position) r[i] = (s.p_WB(i) - next.state.p_WB(i)) / options->position_sigma;
        if (has.velocity) r[3 + i] = (s.v_WB(i) - next.state.v_WB(i)) / options->velocity_sigma;
        if (has.body_rates)
          r[6 + i] = (s.w_WB_B(i) - next.state.w_WB_B(i)) / options->body_rate_sigma;
      }
      if (has.motor_speeds) {
        for (int i = 0; i < 4; ++i) {
          r[9 + i] = (s.motor_speeds(i) - next.state.motor_speeds(i)) / options->motor_speed_sigma;
        }
      }
      if (has.accelerometer) {
        const Vector3<T> f_B = SpecificForce_B(p, s);
        for (int i = 0; i < 3; ++i)
          r[13 + i] = (f_B(i) - next.accel_B(i)) / options->accelerometer_sigma;
      }
    }
    return true;
  }
};

}  // namespace

const char* ToString(SysIdParameter p) {
  switch (p) {
    case SysIdParameter::kC0:
      return "c0";
    case SysIdParameter::kMotorTimeConstant:
      return "motor_time_constant";
    case SysIdParameter::kYawTorqueCoefficient:
      return "yaw_torque_coefficient";
    case SysIdParameter::kJxx:
      return "Jxx";
    case SysIdParameter::kJyy:
      return "Jyy";
    case SysIdParameter::kJzz:
      return "Jzz";
    case SysIdParameter::kDragX:
      return "drag_linear_x";
    case SysIdParameter::kDragY:
      return "drag_linear_y";
    case SysIdParameter::kDragZ:
      return "drag_linear_z";
    case SysIdParameter::kRateGainX:
      return "rate_gain_x";
    case SysIdParameter::kRateGainY:
      return "rate_gain_y";
    case SysIdParameter::kRateGainZ:
      return "rate_gain_z";
    case SysIdParameter::kC1:
      return "c1";
    case SysIdParameter::kC2:
      return "c2";
    case SysIdParameter::kDragCubicX:
      return "drag_cubic_x";
    case SysIdParameter::kDragCubicY:
      return "drag_cubic_y";
    case SysIdParameter::kDragCubicZ:
      return "drag_cubic_z";
    case SysIdParameter::kMotorSpeedMin:
      return "motor_speed_min";
    case SysIdParameter::kMotorSpeedMax:
      return "motor_speed_max";
  }
  return "?";
}

std::string LogSignals::Describe() const {
  std::string out;
  auto add = [&](bool on, const char* name) {
    if (on) out += (out.empty() ? "" : ", ") + std::string(name);
  };
  add(position, "position");
  add(attitude, "attitude");
  add(velocity, "velocity");
  add(body_rates, "body rates");
  add(motor_speeds, "motor speeds");
  add(accelerometer, "accelerometer");
  return out.empty() ? "none" : out;
}

std::vector<SysIdParameter> ExtraSysIdParameters() {
  return {SysIdParameter::kC1,           SysIdParameter::kC2,
          SysIdParameter::kDragCubicX,   SysIdParameter::kDragCubicY,
          SysIdParameter::kDragCubicZ,   SysIdParameter::kMotorSpeedMin,
          SysIdParameter::kMotorSpeedMax};
}

std::string SignalsCannotDetermine(SysIdParameter p, const LogSignals& s,
                                   Command<double>::Kind commands) {
  const bool translation = s.position || s.velocity || s.accelerometer;
  const bool rotation = s.body_rates || s.attitude;
  const bool rotor_commands = commands == Command<double>::Kind::kRotorThrusts;
  switch (p) {
    case SysIdParameter::kC0:
    case SysIdParameter::kC1:
    case SysIdParameter::kC2:
      // Commands reach the rotors through the inverse of the same thrust map: without a
      // measured motor speed the map cancels out. And mass is given: thrust is only known
      // relative to it, through the translational motion.
      if (!s.motor_speeds)
        return "needs measured motor speeds (commands pass through the inverse of the same "
               "thrust map, which cancels it)";
      if (!translation) return "needs position, velocity or the accelerometer";
      return "";
    case SysIdParameter::kMotorTimeConstant:
      if (!s.motor_speeds && !translation && !rotation) return "needs any measured motion";
      return "";
    case SysIdParameter::kMotorSpeedMin:
    case SysIdParameter::kMotorSpeedMax:
      if (!s.motor_speeds) return "needs measured motor speeds";
      return "";
    case SysIdParameter::kYawTorqueCoefficient:
    case SysIdParameter::kJxx:
    case SysIdParameter::kJyy:
    case SysIdParameter::kJzz:
      if (!rotation) return "needs body rates or attitude";
      // A collective-thrust + body-rate command is allocated with the same inertia and yaw
      // coefficient the rotors then act with: they cancel unless the motor speeds are seen.
      if (!s.motor_speeds && !rotor_commands)
        return "needs measured motor speeds (or per-rotor thrust commands): with body-rate "
               "commands the controller's own inertia and torque map cancel it";
      return "";
    case SysIdParameter::kDragX:
    case SysIdParameter::kDragY:
    case SysIdParameter::kDragZ:
    case SysIdParameter::kDragCubicX:
    case SysIdParameter::kDragCubicY:
    case SysIdParameter::kDragCubicZ:
      if (!(s.position || s.velocity) || !s.attitude)
        return "needs the velocity through the air: position or velocity, and attitude";
      return "";
    case SysIdParameter::kRateGainX:
    case SysIdParameter::kRateGainY:
    case SysIdParameter::kRateGainZ:
      if (rotor_commands) return "needs body-rate commands (the log commands rotor thrusts)";
      if (!rotation) return "needs body rates or attitude";
      return "";
  }
  return "";
}

std::vector<SysIdParameter> AllSysIdParameters() {
  return {SysIdParameter::kC0,
          SysIdParameter::kMotorTimeConstant,
          SysIdParameter::kYawTorqueCoefficient,
          SysIdParameter::kJxx,
          SysIdParameter::kJyy,
          SysIdParameter::kJzz,
          SysIdParameter::kDragX,
          SysIdParameter::kDragY,
          SysIdParameter::kDragZ,
          SysIdParameter::kRateGainX,
          SysIdParameter::kRateGainY,
          SysIdParameter::kRateGainZ};
}

SysIdResult FitFlightLog(const std::vector<LogSample>& log, const VehicleParams& initial,
                         const std::vector<SysIdParameter>& free, const SysIdOptions& options) {
  return FitFlightLogs({log}, initial, free, options);
}

double MeanOpenLoopError(const std::vector<LogSample>& log, const DynamicsParams<double>& dynamics,
                         double horizon, double spacing, const DynamicsOptions& options) {
  double total = 0.0;
  int count = 0;
  for (size_t start = 0; start < log.size(); ++start) {
    if (start > 0 && log[start].t - log[0].t < count * spacing) continue;
    QuadState<double> s = log[start].state;
    size_t k = start;
    while (k + 1 < log.size() && log[k + 1].t - log[start].t <= horizon + 1e-9) {
      Step(dynamics, log[k].command, log[k + 1].t - log[k].t, options, &s);
      ++k;
    }
    if (log[k].t - log[start].t < horizon - 1e-9) break;  // ran out of log
    total += (s.p_WB - log[k].state.p_WB).norm();
    ++count;
  }
  return count == 0 ? -1.0 : total / count;
}

SysIdResult FitFlightLogs(const std::vector<std::vector<LogSample>>& logs,
                          const VehicleParams& initial, const std::vector<SysIdParameter>& free,
                          const SysIdOptions& options) {
  const size_t w = static_cast<size_t>(options.window_steps);
  if (free.empty()) throw InputError("log fit: no parameter to fit");
  if (options.window_steps < 1) throw InputError("log fit: windows need at least one step");
  const LogSignals& has = options.signals;
  if ((has.position || has.velocity) && !has.attitude)
    throw InputError(
        "log fit: position or velocity without the attitude (qw..qz): world-frame "
        "signals need it to turn the thrust; add the attitude columns");
  if (!has.position && !has.velocity && !has.body_rates && !has.attitude && !has.motor_speeds &&
      !has.accelerometer)
    throw InputError("log fit: the logs carry no measured signal");
  const Command<double>::Kind command_kind = logs.empty() || logs.front().empty()
                                                 ? Command<double>::Kind::kCollectiveThrustBodyRates
                                                 : logs.front().front().command.kind;
  {
    std::string cannot;
    for (const SysIdParameter p : free) {
      const std::string why = SignalsCannotDetermine(p, has, command_kind);
      if (!why.empty())
        cannot += (cannot.empty() ? "" : "; ") + std::string(ToString(p)) + " " + why;
    }
    if (!cannot.empty())
      throw InputError("log fit: logs with " + has.Describe() + " cannot determine " + cannot +
                       "; keep them at their initial values (--fix, or leave them out of --also)");
  }
  const DynamicsParams<double> nominal = initial.dynamics();
  const Vector4<double> hover_speeds = initial.HoverMotorSpeeds();
  std::vector<double> scales(free.size(), 1.0);
  ceres::Problem problem;
  SysIdResult result;
  std::array<double, kStartStateSize> sigma;
  for (int i = 0; i < 3; ++i) {
    sigma[static_cast<size_t>(i)] = options.position_sigma;
    sigma[static_cast<size_t>(3 + i)] = options.velocity_sigma;
    sigma[static_cast<size_t>(6 + i)] = options.body_rate_sigma;
    sigma[static_cast<size_t>(13 + i)] = options.attitude_sigma;
  }
  for (int i = 0; i < 4; ++i) sigma[static_cast<size_t>(9 + i)] = options.motor_speed_sigma;
  // Start-state components no signal measures: the motor speeds stay unknowns with a wide
  // prior about hover (the motion determines them), body rates seen through the attitude only
  // likewise; what no residual depends on (p without position, v without position or
  // velocity, the attitude without its columns, rates without rates or attitude) is held.
  std::vector<int> held;
  for (int i = 0; i < 4; ++i)
    if (!has.motor_speeds) sigma[static_cast<size_t>(9 + i)] = 1e4;
  for (int i = 0; i < 3; ++i) {
    if (!has.body_rates) sigma[static_cast<size_t>(6 + i)] = 1e3;
    if (!has.position) held.push_back(i);
    if (!has.position && !has.velocity) held.push_back(3 + i);
    if (!has.body_rates && !has.attitude) held.push_back(6 + i);
    if (!has.attitude) held.push_back(13 + i);
  }
  std::sort(held.begin(), held.end());
  // Residuals that measure something, per row (the others are identically zero).
  const int observed_per_row =
      3 * (has.position + has.velocity + has.body_rates + has.accelerometer) + 4 * has.motor_speeds;
  size_t windows = 0;
  for (const auto& log : logs) {
    for (size_t start = 0; start + w < log.size(); start += w) ++windows;
  }
  std::vector<std::vector<double>> starts;
  starts.reserve(windows);  // stable addresses for Ceres
  std::vector<ceres::ResidualBlockId> window_blocks;
  const bool fits_drag = std::any_of(free.begin(), free.end(), IsDrag);
  for (const auto& log : logs) {
    for (size_t start = 0; start + w < log.size(); start += w) {
      starts.push_back(MeasuredStart(log[start].state, has, hover_speeds));
      double* x0 = starts.back().data();
      auto* cost = new ceres::DynamicAutoDiffCostFunction<Window, 4>(
          new Window{&nominal, &free, &log, &options, start, w, fits_drag});
      cost->AddParameterBlock(static_cast<int>(free.size()));
      cost->AddParameterBlock(kStartStateSize);
      cost->SetNumResiduals(static_cast<int>(w) * kResidualsPerRow);
      window_blocks.push_back(
          problem.AddResidualBlock(cost, new ceres::HuberLoss(3.0), scales.data(), x0));
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<StartPrior, kStartStateSize, kStartStateSize>(
              new StartPrior{starts.back(), sigma}),
          nullptr, x0);
      if (!held.empty()) problem.SetManifold(x0, new ceres::SubsetManifold(kStartStateSize, held));
      ++result.windows;
    }
  }
  if (result.windows == 0) {
    throw InputError("log fit: no log holds one window of " + std::to_string(w + 1) + " rows");
  }
  for (size_t k = 0; k < free.size(); ++k) {
    // Scales between 0.2x and 5x; drag offsets from 0 (no negative drag) to 10x the unit.
    const bool zero_start = ParameterValue(nominal, free[k]) == 0.0;
    // c1 and c2 are offsets of +-10 typical sizes (either sign).
    const bool offset = IsThrustOffset(free[k]);
    problem.SetParameterLowerBound(scales.data(), static_cast<int>(k),
                                   offset                          ? -9.0
                                   : zero_start && IsDrag(free[k]) ? 1.0
                                                                   : 0.2);
    problem.SetParameterUpperBound(scales.data(), static_cast<int>(k),
                                   offset || zero_start ? 11.0 : 5.0);
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_SCHUR;  // start states eliminated per window
  solver.logging_type = ceres::SILENT;
  solver.max_num_iterations = 50;
  solver.function_tolerance = 1e-12;
  solver.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  result.iterations = static_cast<int>(summary.iterations.size());

  // Residual statistics per signal at the solution (unweighted, SI units).
  const size_t n = result.windows * w;
  {
    double sp = 0, sv = 0, sw = 0, sm = 0, sa = 0;
    std::vector<double> residuals, all;
    ceres::Problem::EvaluateOptions eval;
    eval.apply_loss_function = false;
    problem.Evaluate(eval, nullptr, &all, nullptr, nullptr);
    eval.residual_blocks = window_blocks;
    problem.Evaluate(eval, nullptr, &residuals, nullptr, nullptr);
    for (size_t row = 0; row < n; ++row) {
      const double* r = residuals.data() + row * kResidualsPerRow;
      for (int i = 0; i < 3; ++i) {
        sp += r[i] * r[i];
        sv += r[3 + i] * r[3 + i];
        sw += r[6 + i] * r[6 + i];
      }
      for (int i = 0; i < 4; ++i) sm += r[9 + i] * r[9 + i];
      for (int i = 0; i < 3; ++i) sa += r[13 + i] * r[13 + i];
    }
    const double rows = static_cast<double>(n);
    result.rms_position = std::sqrt(sp / (3 * rows)) * options.position_sigma;
    result.rms_velocity = std::sqrt(sv / (3 * rows)) * options.velocity_sigma;
    result.rms_body_rate = std::sqrt(sw / (3 * rows)) * options.body_rate_sigma;
    result.rms_motor_speed = std::sqrt(sm / (4 * rows)) * options.motor_speed_sigma;
    result.rms_accelerometer = std::sqrt(sa / (3 * rows)) * options.accelerometer_sigma;
    // Covariance of the scales, scaled by the reduced chi-square of the weighted residuals.
    double ssr = 0;
    for (double r : all) ssr += r * r;
    // Degrees of freedom: the residuals that measure something, plus one prior per free
    // start-state component, less the unknowns (the parameters and those components).
    const double dof = static_cast<double>(n) * observed_per_row - static_cast<double>(free.size());
    ceres::Covariance::Options cov_options;
    cov_options.algorithm_type = ceres::SPARSE_QR;
    ceres::Covariance covariance(cov_options);
    const std::vector<std::pair<const double*, const double*>> blocks = {
        {scales.data(), scales.data()}};
    {
      // A parameter the residuals do not depend on at all (its Jacobian column is zero) is
      // not determined: name it before the covariance fails on the rank deficiency.
      ceres::CRSMatrix jacobian;
      ceres::Problem::EvaluateOptions jac_options;
      jac_options.parameter_blocks = {scales.data()};
      problem.Evaluate(jac_options, nullptr, nullptr, nullptr, &jacobian);
      std::vector<double> column(free.size(), 0.0);
      for (size_t i = 0; i < jacobian.values.size(); ++i) {
        const double v = jacobian.values[i];
        column[static_cast<size_t>(jacobian.cols[i])] += v * v;
      }
      const double largest = *std::max_element(column.begin(), column.end());
      std::string none;
      for (size_t k = 0; k < free.size(); ++k) {
        if (!(column[k] > 1e-16 * largest)) {
          none += (none.empty() ? "" : ", ") + std::string(ToString(free[k]));
        }
      }
      if (!none.empty()) {
        throw InputError("log fit: the logs do not determine " + none +
                         " (no effect on any logged signal); excite those axes, add logs, or "
                         "keep them with --fix");
      }
    }
    if (!covariance.Compute(blocks, &problem)) {
      throw InputError(
          "log fit: the logs do not determine the parameters together (their "
          "effects are not independent); add excitation or --fix some");
    }
    std::vector<double> cov(free.size() * free.size());
    covariance.GetCovarianceBlock(scales.data(), scales.data(), cov.data());
    result.dynamics = nominal;
    for (size_t k = 0; k < free.size(); ++k) {
      const double x0 = ParameterValue(nominal, free[k]);
      const double unit = Unit(nominal, free[k]);
      SysIdEstimate e;
      e.parameter = free[k];
      e.initial = x0;
      e.fitted.value = x0 + unit * (scales[k] - 1.0);
      e.fitted.standard_error = unit * std::sqrt(cov[k * free.size() + k] * ssr / dof);
      ParameterRef(&result.dynamics, free[k]) = e.fitted.value;
      result.estimates.push_back(e);
    }
    result.dynamics.UpdateDerived();
  }
  // A parameter stopped by the upper end of its search range is not a fit: say so.
  std::string at_limit;
  for (size_t k = 0; k < free.size(); ++k) {
    const double upper = problem.GetParameterUpperBound(scales.data(), static_cast<int>(k));
    if (scales[k] >= upper - 1e-6) {
      const double value =
          ParameterValue(nominal, free[k]) + Unit(nominal, free[k]) * (upper - 1.0);
      at_limit += (at_limit.empty() ? "" : ", ") + std::string(ToString(free[k])) + " (" +
                  std::to_string(value) + ")";
    }
  }
  if (!at_limit.empty())
    throw InputError("log fit: " + at_limit +
                     " reached the upper end of the search range; start from an initial vehicle "
                     "closer to the truth");
  // Refuse what the logs do not determine, rather than return a number that means nothing.
  std::string undetermined;
  for (const SysIdEstimate& e : result.estimates) {
    // Relative to the value, or to the typical size for parameters that may be zero.
    const double relative =
        e.fitted.standard_error / std::max(std::abs(e.fitted.value), Unit(nominal, e.parameter));
    if (!(relative <= options.max_relative_error)) {
      char text[96];
      std::snprintf(text, sizeof(text), "%s%s (standard error %.3g %%)",
                    undetermined.empty() ? "" : ", ", ToString(e.parameter), 100 * relative);
      undetermined += text;
    }
  }
  if (!undetermined.empty()) {
    throw InputError("log fit: the logs do not determine " + undetermined +
                     "; excite those axes more, add logs, or keep them with --fix");
  }
  return result;
}

}  // namespace dodge
