#include "dodge/policies/planning/lookahead_fan.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace dodge {

namespace {

// Closest distance from the origin to the segment a-b.
double SegmentDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  const double s = dd > 1e-12 ? std::clamp(-a.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + s * d).norm();
}

constexpr size_t kRun = 4;       // segments per bounding ball in Clearance
constexpr double kSlack = 1e-6;  // m, more than Clearance's rounding

}  // namespace

LookaheadFan::LookaheadFan(std::vector<Eigen::Vector3d> fan, const DynamicsParams<double>& d)
    : fan_(std::move(fan)),
      loop_(d, kGain, kControlDt),
      paths_(fan_.size()),
      clear1_(fan_.size()) {}

void LookaheadFan::See(const double* box, const double* slots, int count,
                       const QuadState<double>& x, const Command<double>* pending) {
  y_min_ = box[2] + FanClearance::kBoundMargin;
  y_max_ = box[3] - FanClearance::kBoundMargin;
  z_min_ = box[4] + FanClearance::kBoundMargin + FanClearance::kFloorMargin;
  z_max_ = box[5] - FanClearance::kBoundMargin;
  obstacles_.See(slots, count);
  touching_ = false;
  for (int k = 0; k < obstacles_.count(); ++k) {
    touching_ |= obstacles_.seen(k).plane && obstacles_.seen(k).reach < 1e-9;
    speed_[static_cast<size_t>(k)] = obstacles_.seen(k).vo.norm();
  }
  TrackingPredictor::State start = loop_.Start(x, pending);
  start.p.setZero();  // the path relative to the drone
  for (size_t k = 0; k < fan_.size(); ++k) {
    Path& path = paths_[k];
    TrackingPredictor::State s = start;
    path.p[0] = s.p;
    path.t[0] = 0;
    for (size_t i = 1; i <= kSteps1; ++i) {
      for (int j = 0; j < kStepsPerSample1; ++j) loop_.Step(s, fan_[k]);
      path.p[i] = s.p;
      path.t[i] = kControlDt * kStepsPerSample1 * static_cast<double>(i);
    }
    path.v_end = s.v;
    clear1_[k] = Clearance(path, 0, kEnd1, -1e18);
  }
}

// The path from velocity v toward c, from sample `from` (position and time already set) over
// `steps` samples of `dt`, integrated in kSubsteps steps between samples (exactly while within
// the acceleration limit, at constant acceleration while at it); returns the velocity at its end.
Eigen::Vector3d LookaheadFan::Fly(Path& path, size_t from, size_t steps, double dt,
                                  Eigen::Vector3d v, const Eigen::Vector3d& c) {
  const double h = dt / kSubsteps, decay = std::exp(-kGain * h);
  for (size_t i = from; i < from + steps; ++i) {
    Eigen::Vector3d p = path.p[i];
    for (int j = 0; j < kSubsteps; ++j) {
      const Eigen::Vector3d e = c - v;
      const double n = kGain * e.norm();
      if (n > kAccelLimit) {  // at the limit: constant acceleration over the substep
        const Eigen::Vector3d a = e * (kAccelLimit / e.norm());
        p += v * h + 0.5 * a * h * h;
        v += a * h;
      } else {  // within it: the loop's exponential, exactly
        p += c * h - e * ((1.0 - decay) / kGain);
        v = c - e * decay;
      }
    }
    path.p[i + 1] = p;
    path.t[i + 1] = path.t[i] + dt;
  }
  return v;
}

// The least clearance (m, beyond the reach) along samples from..to of the path, the path taken
// as straight between samples; once it is at most `floor`, what it has found so far (at most
// `floor`), so that a caller taking the largest over paths, `floor` the largest yet, gets the
// same without scoring every obstacle.
//
// The samples go in runs of kRun segments, each run within a ball (centre m at time tc, radius
// r). Relative to a sphere obstacle moving at vo, the run's points lie within r + |vo| (half the
// run's time) of rel0 + vo tc - m, and so do the segments between them; a run whose ball keeps
// the obstacle farther than the least clearance found so far (by more than kSlack, which covers
// rounding) cannot lower it and is skipped. The result is the same, bit for bit.
double LookaheadFan::Clearance(const Path& path, size_t from, size_t to, double floor) const {
  if (touching_) return -1.0;
  const Eigen::Vector3d& end = path.p[to];  // the bounds are relative to the drone
  double clearance =
      std::min({end.y() - y_min_, y_max_ - end.y(), end.z() - z_min_, z_max_ - end.z()});
  const double body = FanClearance::kBody;
  struct Run {
    size_t a, b;           // samples a..b
    Eigen::Vector3d m;     // the ball's centre
    double reach;          // its radius
    double tc, half_time;  // the run's middle time and half its duration
  };
  std::array<Run, (kEnd2 + kRun - 1) / kRun> runs;
  size_t n_runs = 0;
  for (size_t a = from; a < to; a += kRun) {
    Run& run = runs[n_runs++];
    run.a = a;
    run.b = std::min(a + kRun, to);
    Eigen::Vector3d lo = path.p[a], hi = path.p[a];
    for (size_t i = a + 1; i <= run.b; ++i) {
      lo = lo.cwiseMin(path.p[i]);
      hi = hi.cwiseMax(path.p[i]);
    }
    run.m = 0.5 * (lo + hi);
    double r2 = 0;
    for (size_t i = run.a; i <= run.b; ++i) r2 = std::max(r2, (path.p[i] - run.m).squaredNorm());
    run.reach = std::sqrt(r2);
    run.tc = 0.5 * (path.t[run.a] + path.t[run.b]);
    run.half_time = 0.5 * (path.t[run.b] - path.t[run.a]);
  }
  for (int k = 0; k < obstacles_.count() && clearance > floor; ++k) {
    const FanClearance::Seen& ob = obstacles_.seen(k);
    if (ob.plane) {
      for (size_t i = from; i <= to; ++i)
        clearance = std::min(clearance, ob.reach - body - ob.n.dot(path.p[i] - ob.vo * path.t[i]));
      continue;
    }
    const double speed = speed_[static_cast<size_t>(k)];
    for (size_t h = 0; h < n_runs; ++h) {
      const Run& run = runs[h];
      const double near = (ob.rel0 + ob.vo * run.tc - run.m).norm() - run.reach -
                          speed * run.half_time - ob.radius - body;
      if (near > clearance + kSlack) continue;
      Eigen::Vector3d prev = ob.rel0 + ob.vo * path.t[run.a] - path.p[run.a];
      for (size_t i = run.a + 1; i <= run.b; ++i) {
        const Eigen::Vector3d rel = ob.rel0 + ob.vo * path.t[i] - path.p[i];
        clearance = std::min(clearance, SegmentDistance(prev, rel) - ob.radius - body);
        prev = rel;
      }
    }
  }
  return clearance;
}

double LookaheadFan::Escape(size_t k, double enough) const {
  Path path = paths_[k];
  double best = -1e9;
  const size_t n = fan_.size();
  for (size_t i = 0; i < n && best < enough; ++i) {
    Fly(path, kEnd1, kSteps2, kSecond / kSteps2, path.v_end, fan_[(k + i) % n]);
    best = std::max(best, Clearance(path, kEnd1, kEnd2, best));
  }
  return best;
}

double LookaheadFan::Value(size_t k) const {
  const double c1 = clear1_[k];
  if (c1 < kMargin) return c1;
  const double c2 = Escape(k, kMargin2);
  return c2 >= kMargin2 ? c1 : std::min(c1, c2 + (kMargin - kMargin2));
}

}  // namespace dodge
