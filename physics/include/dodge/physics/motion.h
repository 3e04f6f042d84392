// Scripted obstacle motion: each model is an exact, immutable function of episode time
// (restarting at t = 0 every episode) giving an obstacle's pose and velocity, plus the bounds
// that continuous collision checking needs (speed bounds over an interval, the instants where
// the obstacle appears, vanishes or jumps). Shared read-only by all episodes and threads.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace dodge {

struct ObstacleState {
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WO = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_WO = Eigen::Vector3d::Zero();    // m/s, world frame
  Eigen::Vector3d w_WO_W = Eigen::Vector3d::Zero();  // rad/s, world frame
  bool present = true;                               // false while the obstacle is out of the world
};

class Motion {
 public:
  virtual ~Motion() = default;
  virtual ObstacleState At(double t) const = 0;
  // Upper bounds of |v_WO| and |w_WO| over [t0, t1] (not necessarily tight).
  virtual double MaxSpeed(double t0, double t1) const = 0;
  virtual double MaxAngularSpeed(double t0, double t1) const = 0;
  // Instants in (t0, t1], ascending, where the pose or the presence jumps (velocity-only jumps
  // such as reflections and bounces are not listed: the path stays continuous).
  virtual std::vector<double> Jumps(double t0, double t1) const;
  virtual bool IsStatic() const { return false; }
  virtual const char* type() const = 0;
};

using MotionPtr = std::shared_ptr<const Motion>;

// An optional constant spin shared by the analytic models: q(t) = exp(w t) q0, w in world axes.
struct Spin {
  Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond At(double t) const;
};

MotionPtr MakeStaticMotion(const Eigen::Vector3d& p_WO, const Eigen::Quaterniond& q_WO);

// p(t) = p0 + v t; with a reflection box the centre bounces off its faces (per axis, elastic).
struct AxisBox {
  Eigen::Vector3d min, max;
};
MotionPtr MakeConstantVelocityMotion(const Eigen::Vector3d& p0, const Eigen::Vector3d& v,
                                     const Spin& spin, const AxisBox* reflect_in);

// p_i(t) = c_i + A_i sin(w_i t + phi_i) per axis. Circles, sines and Lissajous figures are
// all of this form; see the helpers below.
struct Sinusoids {
  Eigen::Vector3d centre, amplitude, angular_frequency, phase;
};
MotionPtr MakePeriodicMotion(const Sinusoids& path, const Spin& spin);
// A circle of `radius` about `centre` in the plane normal to `axis`, one turn per `period`
// seconds, counter-clockwise about `axis`. Angle 0 is the direction of world x projected onto
// the plane (world y if `axis` is along x); the obstacle starts at angle `phase` (rad).
Sinusoids CirclePath(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius,
                     double period, double phase);

// Launched from p0 at `launch_time` with velocity v0 under gravity g (along -z). Before the
// launch it waits at p0 (or is absent). With `bounce`, the centre bounces at height bounce_z
// with restitution e (vertical speed multiplied by e); once a bounce is slower than 1 mm/s
// it slides on at constant horizontal velocity.
struct BallisticParams {
  Eigen::Vector3d p0, v0;
  double launch_time = 0.0;
  double gravity = 9.8066;
  bool absent_before_launch = false;
  bool bounce = false;
  double bounce_z = 0.0;
  double restitution = 0.5;
};
MotionPtr MakeBallisticMotion(const BallisticParams& params, const Spin& spin);

// Time-stamped poses, interpolated linearly (position) and by slerp (orientation). Rows with
// present = false mark the obstacle absent: it is absent on every segment touching such a row.
struct PoseSample {
  double t = 0.0;
  Eigen::Vector3d p_WO = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WO = Eigen::Quaterniond::Identity();
  bool present = true;
};
enum class SampleEnds { kHold, kLoop, kPingPong };
// Throws InputError (with `where` in the message) on no rows, non-increasing times or no row
// present; a single row holds still.
MotionPtr MakeSampledMotion(std::vector<PoseSample> samples, SampleEnds ends,
                            const std::string& where);

// `base` started `offset` seconds into its own time: At(t) = base.At(t + offset), offset >= 0.
// Replays a recorded obstacle from a given phase (DodgeDrone never reset its obstacles).
MotionPtr MakeTimeShiftedMotion(MotionPtr base, double offset);

}  // namespace dodge
