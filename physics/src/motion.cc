#include "dodge/physics/motion.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>

#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"

namespace dodge {

namespace {

constexpr double kTwoPi = 6.283185307179586;

Eigen::Quaterniond Exp(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
}

class StaticMotion final : public Motion {
 public:
  StaticMotion(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
    state_.p_WO = p;
    state_.q_WO = q.normalized();
  }
  ObstacleState At(double) const override { return state_; }
  double MaxSpeed(double, double) const override { return 0.0; }
  double MaxAngularSpeed(double, double) const override { return 0.0; }
  bool IsStatic() const override { return true; }
  const char* type() const override { return "static"; }

 private:
  ObstacleState state_;
};

class ConstantVelocityMotion final : public Motion {
 public:
  ConstantVelocityMotion(const Eigen::Vector3d& p0, const Eigen::Vector3d& v, const Spin& spin,
                         const AxisBox* box)
      : p0_(p0), v_(v), spin_(spin), reflect_(box != nullptr) {
    if (box != nullptr) box_ = *box;
  }
  ObstacleState At(double t) const override {
    ObstacleState s;
    s.q_WO = spin_.At(t);
    s.w_WO_W = spin_.w_W;
    for (int i = 0; i < 3; ++i) {
      const double free = p0_(i) + v_(i) * t;
      const double length = box_.max(i) - box_.min(i);
      if (!reflect_ || v_(i) == 0.0 || length <= 0.0) {
        s.p_WO(i) = reflect_ && length <= 0.0 ? box_.min(i) : free;
        s.v_WO(i) = reflect_ && length <= 0.0 ? 0.0 : v_(i);
        continue;
      }
      // Unfold the bounces: a triangle wave of period 2 L over the box.
      const double u = std::fmod(free - box_.min(i), 2.0 * length);
      const double m = u < 0.0 ? u + 2.0 * length : u;
      const bool forward = m <= length;
      s.p_WO(i) = forward ? box_.min(i) + m : box_.min(i) + 2.0 * length - m;
      s.v_WO(i) = forward ? v_(i) : -v_(i);
    }
    return s;
  }
  double MaxSpeed(double, double) const override { return v_.norm(); }
  double MaxAngularSpeed(double, double) const override { return spin_.w_W.norm(); }
  const char* type() const override { return "constant_velocity"; }

 private:
  Eigen::Vector3d p0_, v_;
  Spin spin_;
  bool reflect_;
  AxisBox box_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

class PeriodicMotion final : public Motion {
 public:
  PeriodicMotion(const Sinusoids& path, const Spin& spin) : path_(path), spin_(spin) {}
  ObstacleState At(double t) const override {
    ObstacleState s;
    for (int i = 0; i < 3; ++i) {
      const double angle = path_.angular_frequency(i) * t + path_.phase(i);
      s.p_WO(i) = path_.centre(i) + path_.amplitude(i) * std::sin(angle);
      s.v_WO(i) = path_.amplitude(i) * path_.angular_frequency(i) * std::cos(angle);
    }
    s.q_WO = spin_.At(t);
    s.w_WO_W = spin_.w_W;
    return s;
  }
  double MaxSpeed(double, double) const override {
    return path_.amplitude.cwiseProduct(path_.angular_frequency).norm();
  }
  double MaxAngularSpeed(double, double) const override { return spin_.w_W.norm(); }
  const char* type() const override { return "periodic"; }

 private:
  Sinusoids path_;
  Spin spin_;
};

class BallisticMotion final : public Motion {
 public:
  BallisticMotion(const BallisticParams& params, const Spin& spin) : p_(params), spin_(spin) {
    // Precompute the flights between bounces: start time, start position, start velocity.
    flights_.push_back({p_.launch_time, p_.p0, p_.v0});
    if (!p_.bounce) return;
    for (int bounce = 0; bounce < 1000; ++bounce) {
      const Flight& f = flights_.back();
      // Time to fall from z to bounce_z: z + vz s - g s^2 / 2 = bounce_z, positive root.
      const double dz = f.p.z() - p_.bounce_z;
      const double disc = f.v.z() * f.v.z() + 2.0 * p_.gravity * dz;
      if (disc < 0.0) break;
      const double s = (f.v.z() + std::sqrt(disc)) / p_.gravity;
      if (!(s > 0.0)) break;
      const double impact_speed = std::abs(f.v.z() - p_.gravity * s);
      Flight next;
      next.t = f.t + s;
      next.p = f.p + f.v * s;
      next.p.z() = p_.bounce_z;
      next.v = f.v;
      next.v.z() = p_.restitution * impact_speed;
      pre_bounce_speed_.push_back(Eigen::Vector3d(f.v.x(), f.v.y(), -impact_speed).norm());
      if (next.v.z() < 1e-3) {  // at rest vertically: slide on
        next.v.z() = 0.0;
        flights_.push_back(next);
        sliding_ = true;
        break;
      }
      flights_.push_back(next);
    }
  }
  ObstacleState At(double t) const override {
    ObstacleState s;
    s.q_WO = spin_.At(t);
    s.w_WO_W = spin_.w_W;
    if (t < p_.launch_time) {
      s.p_WO = p_.p0;
      s.present = !p_.absent_before_launch;
      return s;
    }
    const size_t k = FlightAt(t);
    const Flight& f = flights_[k];
    const double dt = t - f.t;
    const bool falling = !(sliding_ && k + 1 == flights_.size());
    const double g = falling ? p_.gravity : 0.0;
    s.p_WO = f.p + f.v * dt;
    s.p_WO.z() -= 0.5 * g * dt * dt;
    s.v_WO = f.v;
    s.v_WO.z() -= g * dt;
    return s;
  }
  double MaxSpeed(double t0, double t1) const override {
    // |v|^2 is convex in t on each flight, and bounces only slow the obstacle down: the
    // maximum is at an end of the interval, at the launch or just before a bounce inside it.
    double best = std::max(At(t0).v_WO.norm(), At(t1).v_WO.norm());
    if (p_.launch_time > t0 && p_.launch_time <= t1) best = std::max(best, p_.v0.norm());
    for (size_t k = 1; k < flights_.size(); ++k) {
      if (flights_[k].t > t0 && flights_[k].t <= t1)
        best = std::max(best, pre_bounce_speed_[k - 1]);
    }
    return best;
  }
  double MaxAngularSpeed(double, double) const override { return spin_.w_W.norm(); }
  std::vector<double> Jumps(double t0, double t1) const override {
    if (p_.absent_before_launch && p_.launch_time > t0 && p_.launch_time <= t1) {
      return {p_.launch_time};
    }
    return {};
  }
  const char* type() const override { return "ballistic"; }

 private:
  struct Flight {
    double t;
    Eigen::Vector3d p, v;
  };
  size_t FlightAt(double t) const {
    size_t k = 0;
    while (k + 1 < flights_.size() && flights_[k + 1].t <= t) ++k;
    return k;
  }

  BallisticParams p_;
  Spin spin_;
  std::vector<Flight> flights_;
  std::vector<double> pre_bounce_speed_;
  bool sliding_ = false;
};

// One episode step asks each moving obstacle for its state at the same instants several times
// (swept contact, clearance, observation): a small per-thread cache of the last answers, keyed
// by a unique motion id (never reused, unlike addresses) and the exact time, saves the repeats.
// A pure function's memo: results are bit-identical with or without it.
struct SampleCacheEntry {
  uint64_t id = 0;
  double t = 0.0;
  ObstacleState state;
};
std::atomic<uint64_t> next_sampled_motion_id{1};

class SampledMotion final : public Motion {
 public:
  SampledMotion(std::vector<PoseSample> samples, SampleEnds ends)
      : id_(next_sampled_motion_id.fetch_add(1)), rows_(std::move(samples)), ends_(ends) {
    for (auto& r : rows_) r.q_WO.normalize();
    segment_speed_.resize(rows_.size() - 1, 0.0);
    segment_rate_.resize(rows_.size() - 1, 0.0);
    for (size_t k = 0; k + 1 < rows_.size(); ++k) {
      if (!SegmentPresent(k)) continue;
      const double dt = rows_[k + 1].t - rows_[k].t;
      segment_speed_[k] = (rows_[k + 1].p_WO - rows_[k].p_WO).norm() / dt;
      segment_rate_[k] = rows_[k].q_WO.angularDistance(rows_[k + 1].q_WO) / dt;
    }
    max_speed_ = *std::max_element(segment_speed_.begin(), segment_speed_.end());
    max_rate_ = *std::max_element(segment_rate_.begin(), segment_rate_.end());
    for (size_t k = 1; k + 1 < rows_.size(); ++k) {
      has_presence_changes_ = has_presence_changes_ || SegmentPresent(k - 1) != SegmentPresent(k);
    }
    // Each segment's rotation rate (world axes), the shortest rotation as slerp takes it.
    segment_w_.assign(rows_.size() - 1, Eigen::Vector3d::Zero());
    for (size_t k = 0; k + 1 < rows_.size(); ++k) {
      const PoseSample& a = rows_[k];
      const PoseSample& b = rows_[k + 1];
      if (a.q_WO.coeffs() == b.q_WO.coeffs()) continue;
      const Eigen::AngleAxisd delta(b.q_WO * a.q_WO.conjugate());
      double angle = delta.angle();
      Eigen::Vector3d axis = delta.axis();
      if (angle > M_PI) {
        angle = 2.0 * M_PI - angle;
        axis = -axis;
      }
      segment_w_[k] = axis * (angle / (b.t - a.t));
    }
    const double step = (rows_.back().t - rows_.front().t) / static_cast<double>(rows_.size() - 1);
    bool uniform = true;
    for (size_t k = 0; k + 1 < rows_.size() && uniform; ++k) {
      uniform = std::abs(rows_[k + 1].t - rows_[k].t - step) <= 1e-9 * step;
    }
    if (uniform) uniform_step_ = step;
  }

  ObstacleState At(double t) const override {
    thread_local std::array<SampleCacheEntry, 512> cache;
    SampleCacheEntry& entry = cache[id_ % cache.size()];
    if (entry.id == id_ && entry.t == t) return entry.state;
    entry.id = id_;
    entry.t = t;
    entry.state = Compute(t);
    return entry.state;
  }

 private:
  ObstacleState Compute(double t) const {
    double direction = 1.0;
    const double s = SampleTime(t, &direction);
    const size_t k = SegmentAt(s);
    const PoseSample& a = rows_[k];
    const PoseSample& b = rows_[k + 1];
    ObstacleState out;
    out.present = SegmentPresent(k);
    if (!out.present) {
      out.p_WO = (a.present ? a : b).p_WO;
      return out;
    }
    const double dt = b.t - a.t;
    const double u = std::clamp((s - a.t) / dt, 0.0, 1.0);
    out.p_WO = a.p_WO + u * (b.p_WO - a.p_WO);
    // Recordings often keep one attitude: no slerp (and no rotation rate) then.
    const bool same_q = a.q_WO.coeffs() == b.q_WO.coeffs();
    out.q_WO = same_q ? a.q_WO : a.q_WO.slerp(u, b.q_WO);
    const bool holding = t < rows_.front().t || (ends_ == SampleEnds::kHold && t > rows_.back().t);
    if (!holding && same_q) {
      out.v_WO = direction * (b.p_WO - a.p_WO) / dt;
    } else if (!holding) {
      out.v_WO = direction * (b.p_WO - a.p_WO) / dt;
      out.w_WO_W = direction * segment_w_[k];
    }
    return out;
  }

 public:
  double MaxSpeed(double t0, double t1) const override {
    return BoundOver(t0, t1, segment_speed_, max_speed_);
  }
  double MaxAngularSpeed(double t0, double t1) const override {
    return BoundOver(t0, t1, segment_rate_, max_rate_);
  }

  std::vector<double> Jumps(double t0, double t1) const override {
    // Walk the segment boundaries crossed in (t0, t1] in episode time. Most recordings have
    // no presence changes and no teleporting wrap: nothing to walk (the common, hot case).
    if (!has_presence_changes_ && ends_ != SampleEnds::kLoop) return {};
    std::vector<double> out;
    const double first = rows_.front().t, last = rows_.back().t, span = last - first;
    auto add_cycle = [&](double offset, bool reversed) {
      // Boundaries of one pass through the rows, in episode time.
      for (size_t k = 1; k + 1 < rows_.size(); ++k) {
        if (SegmentPresent(k - 1) == SegmentPresent(k)) continue;
        const double te = reversed ? offset + (last - rows_[k].t) : offset + (rows_[k].t - first);
        if (te > t0 && te <= t1) out.push_back(te);
      }
    };
    if (ends_ == SampleEnds::kHold) {
      add_cycle(first, false);
    } else {
      const double period = ends_ == SampleEnds::kLoop ? span : 2.0 * span;
      const double start = std::floor((std::max(t0, first) - first) / period);
      for (double c = std::max(0.0, start); first + c * period <= t1; c += 1.0) {
        const double base = first + c * period;
        add_cycle(base, false);
        if (ends_ == SampleEnds::kPingPong) {
          add_cycle(base + span, true);
        } else if (c > 0.0 && base > t0 && base <= t1 && !SamePose(rows_.front(), rows_.back())) {
          out.push_back(base);  // the loop's wrap teleports from the last row to the first
        }
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  const char* type() const override { return "samples"; }

 private:
  static bool SamePose(const PoseSample& a, const PoseSample& b) {
    return a.present == b.present && a.p_WO == b.p_WO && a.q_WO.coeffs() == b.q_WO.coeffs();
  }
  bool SegmentPresent(size_t k) const { return rows_[k].present && rows_[k + 1].present; }

  // Sample time for episode time t; direction -1 on a ping-pong's way back.
  double SampleTime(double t, double* direction) const {
    const double first = rows_.front().t, last = rows_.back().t, span = last - first;
    *direction = 1.0;
    if (t <= first) return first;
    switch (ends_) {
      case SampleEnds::kHold:
        return std::min(t, last);
      case SampleEnds::kLoop:
        return first + std::fmod(t - first, span);
      case SampleEnds::kPingPong: {
        const double u = std::fmod(t - first, 2.0 * span);
        if (u <= span) return first + u;
        *direction = -1.0;
        return last - (u - span);
      }
    }
    return first;
  }
  size_t SegmentAt(double s) const {
    if (uniform_step_ > 0.0) {
      // Evenly spaced rows (every recording and generated trajectory): a guess by division,
      // corrected by at most one row either way against the rows' own times.
      const double guess = std::floor((s - rows_.front().t) / uniform_step_);
      size_t k = static_cast<size_t>(std::clamp(guess, 0.0, static_cast<double>(rows_.size() - 2)));
      while (k > 0 && rows_[k].t > s) --k;
      while (k + 2 < rows_.size() && rows_[k + 1].t <= s) ++k;
      return k;
    }
    const auto it = std::upper_bound(rows_.begin(), rows_.end(), s,
                                     [](double x, const PoseSample& r) { return x < r.t; });
    const size_t k = static_cast<size_t>(it - rows_.begin());
    return std::clamp<size_t>(k == 0 ? 0 : k - 1, 0, rows_.size() - 2);
  }
  double BoundOver(double t0, double t1, const std::vector<double>& per_segment,
                   double global) const {
    double d0 = 1.0, d1 = 1.0;
    const double s0 = SampleTime(t0, &d0), s1 = SampleTime(t1, &d1);
    // Within one forward pass (no wrap or turn in between) only the covered segments count.
    if (d0 > 0.0 && d1 > 0.0 && s1 >= s0 && t1 - t0 <= s1 - s0 + 1e-12) {
      double best = 0.0;
      for (size_t k = SegmentAt(s0); k <= SegmentAt(s1); ++k) best = std::max(best, per_segment[k]);
      return best;
    }
    return global;
  }

  uint64_t id_;
  std::vector<PoseSample> rows_;
  SampleEnds ends_;
  bool has_presence_changes_ = false;
  double uniform_step_ = 0.0;  // row spacing when all rows are evenly spaced, else 0
  std::vector<Eigen::Vector3d> segment_w_;
  std::vector<double> segment_speed_, segment_rate_;
  double max_speed_ = 0.0, max_rate_ = 0.0;
};

}  // namespace

std::vector<double> Motion::Jumps(double, double) const { return {}; }

namespace {

class TimeShiftedMotion final : public Motion {
 public:
  TimeShiftedMotion(MotionPtr base, double offset) : base_(std::move(base)), offset_(offset) {}
  ObstacleState At(double t) const override { return base_->At(t + offset_); }
  double MaxSpeed(double t0, double t1) const override {
    return base_->MaxSpeed(t0 + offset_, t1 + offset_);
  }
  double MaxAngularSpeed(double t0, double t1) const override {
    return base_->MaxAngularSpeed(t0 + offset_, t1 + offset_);
  }
  std::vector<double> Jumps(double t0, double t1) const override {
    std::vector<double> out = base_->Jumps(t0 + offset_, t1 + offset_);
    for (double& t : out) t -= offset_;
    // Rounding in the shift must not move an instant outside (t0, t1].
    for (double& t : out) t = std::clamp(t, std::nextafter(t0, t1), t1);
    return out;
  }
  bool IsStatic() const override { return base_->IsStatic(); }
  const char* type() const override { return base_->type(); }

 private:
  MotionPtr base_;
  double offset_;
};

}  // namespace

MotionPtr MakeTimeShiftedMotion(MotionPtr base, double offset) {
  DODGE_CHECK(base != nullptr && offset >= 0.0 && std::isfinite(offset), "time shift");
  if (offset == 0.0) return base;
  return std::make_shared<TimeShiftedMotion>(std::move(base), offset);
}

Eigen::Quaterniond Spin::At(double t) const {
  if (w_W.isZero(0.0)) return q0.normalized();
  return (Exp(w_W * t) * q0).normalized();
}

MotionPtr MakeStaticMotion(const Eigen::Vector3d& p_WO, const Eigen::Quaterniond& q_WO) {
  return std::make_shared<StaticMotion>(p_WO, q_WO);
}

MotionPtr MakeConstantVelocityMotion(const Eigen::Vector3d& p0, const Eigen::Vector3d& v,
                                     const Spin& spin, const AxisBox* reflect_in) {
  return std::make_shared<ConstantVelocityMotion>(p0, v, spin, reflect_in);
}

MotionPtr MakePeriodicMotion(const Sinusoids& path, const Spin& spin) {
  return std::make_shared<PeriodicMotion>(path, spin);
}

Sinusoids CirclePath(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double radius,
                     double period, double phase) {
  const Eigen::Vector3d n = axis.normalized();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX() - n.x() * n;
  if (u.norm() < 1e-9) u = Eigen::Vector3d::UnitY() - n.y() * n;
  u.normalize();
  const Eigen::Vector3d v = n.cross(u);
  // r (u_i cos a + v_i sin a) = R_i sin(a + phi_i), R_i = r |(u_i, v_i)|, phi_i = atan2(u_i, v_i)
  Sinusoids s;
  s.centre = centre;
  for (int i = 0; i < 3; ++i) {
    s.amplitude(i) = radius * std::hypot(u(i), v(i));
    s.phase(i) = std::atan2(u(i), v(i)) + phase;
    s.angular_frequency(i) = kTwoPi / period;
  }
  return s;
}

MotionPtr MakeBallisticMotion(const BallisticParams& params, const Spin& spin) {
  return std::make_shared<BallisticMotion>(params, spin);
}

MotionPtr MakeSampledMotion(std::vector<PoseSample> samples, SampleEnds ends,
                            const std::string& where) {
  if (samples.empty()) throw InputError(where + ": expected at least 1 sample, found none");
  if (samples.size() == 1) {
    // One recorded pose: the obstacle stays there (and the model needs a segment).
    PoseSample again = samples[0];
    again.t += 1.0;
    samples.push_back(again);
  }
  for (size_t k = 1; k < samples.size(); ++k) {
    if (!(samples[k].t > samples[k - 1].t)) {
      throw InputError(where + ": sample times must increase; row " + std::to_string(k + 1) +
                       " has t = " + std::to_string(samples[k].t) + " after " +
                       std::to_string(samples[k - 1].t));
    }
  }
  bool any_present = false;
  for (const auto& s : samples) any_present = any_present || s.present;
  if (!any_present) throw InputError(where + ": every sample marks the obstacle absent");
  return std::make_shared<SampledMotion>(std::move(samples), ends);
}

}  // namespace dodge
