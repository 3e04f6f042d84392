// builtin:lookahead, a two-segment planner for fast flight. Like builtin:reactive it scores a fan
// of wanted velocities against the observed obstacles (each moving at its current velocity), but
// it predicts the drone's path with the velocity loop it flies by (gain, acceleration limit and a
// delay) instead of a fixed turn lag, and it takes a candidate only when some second candidate,
// flown from where the first one leaves the drone, keeps a margin as well: it does not fly into a
// place it cannot leave. The constants were chosen at 10-17 m/s on the open field's medium and
// hard test suites, then checked on training seeds (README, "Policies").
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "builtin.h"
#include "dodge/evaluation/candidate_fan.h"
#include "dodge/evaluation/csv.h"
#include "dodge/physics/tracking.h"

namespace dodge {

namespace {

// The closed-loop model: after kDelay at the current velocity, a = kGain (c - v), at most
// kAccelLimit long, integrated in kSubsteps steps between samples (exactly while within the
// limit, at constant acceleration while at it); kSteps1 samples over the first
// segment, kSteps2 over the second. Between samples the path to an obstacle is taken as straight.
constexpr double kGain = 4.0;         // 1/s, the velocity loop's gain (Act uses the same)
constexpr double kAccelLimit = 30.0;  // m/s^2
constexpr double kDelay = 0.1;        // s: the action delay and the attitude's response
constexpr double kFirst = 0.8;        // s, the first segment (after the delay)
constexpr double kSecond = 1.2;       // s, the second segment
constexpr size_t kSteps1 = 8, kSteps2 = 8;
constexpr int kSubsteps = 5;
// Wanted speeds as fractions of the cruise speed, and the score's weights (per m/s of change, per
// m off the cruise height, per m off the centre line).
constexpr std::array<double, 5> kSpeedFractions{1.0, 0.85, 0.7, 0.5, 0.3};
constexpr double kChangeWeight = 0.1, kHeightWeight = 0.1, kSideWeight = 0.03;
constexpr double kMargin = 0.4;    // m, wanted beyond the drone's reach over the first segment
constexpr double kMargin2 = 0.25;  // m, over the second
constexpr double kSafePreference = 1000.0;
constexpr double kBody = FanClearance::kBody;
constexpr double kCruiseZ = 2.5;

struct Path {
  std::array<Eigen::Vector3d, kSteps1 + kSteps2 + 2> p;  // relative to the drone's position now
  std::array<double, kSteps1 + kSteps2 + 2> t;
  Eigen::Vector3d v_end;  // velocity at the end of the first segment
};

// Closest distance from the origin to the segment a-b.
double SegmentDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  const double s = dd > 1e-12 ? std::clamp(-a.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + s * d).norm();
}

class Lookahead final : public Policy {
 public:
  Lookahead(const VehicleParams& vehicle, double speed, int slots)
      : vehicle_(vehicle), slots_(slots) {
    spec_.name = "lookahead (" + FormatDouble(speed) + " m/s, " + std::to_string(slots) + " slots)";
    spec_.source = "builtin:lookahead";
    spec_.observation = PlannerObservation(slots);
    std::vector<double> speeds;
    for (double f : kSpeedFractions) speeds.push_back(f * speed);
    fan_ = CandidateFan(speeds, 9, 15.0, 5, 15.0);
  }
  const PolicySpec& spec() const override { return spec_; }
  Command<double> Act(const double* o, PolicyState*) const override {
    const StateView s(o);
    return TrackAcceleration(vehicle_.dynamics(), s.R, kGain * (Plan(o) - s.v), 0.0);
  }
  std::optional<Eigen::Vector3d> WantedVelocity(const double* o, PolicyState*) const override {
    return Plan(o);
  }
  std::vector<VelocityOption> VelocityPreferences(const double* o, PolicyState*) const override {
    std::vector<VelocityOption> options;
    Plan(o, &options);
    return options;
  }

 private:
  struct Scene {
    FanClearance obstacles;  // read by its See: the same spheres and planes as builtin:reactive
    bool touching = false;   // a part seen as a plane has its nearest point at the drone's centre
    Eigen::Vector3d p;
    double y_min, y_max, z_min, z_max;  // bounds minus the drone's position, margins in
  };

  Scene See(const double* o) const {
    Scene sc;
    sc.p = Eigen::Vector3d(o[0], o[1], o[2]);
    const double* box = o + kStateSize;
    sc.y_min = box[2] + FanClearance::kBoundMargin;
    sc.y_max = box[3] - FanClearance::kBoundMargin;
    sc.z_min = box[4] + FanClearance::kBoundMargin + FanClearance::kFloorMargin;
    sc.z_max = box[5] - FanClearance::kBoundMargin;
    sc.obstacles.See(box + 6, slots_);
    for (int k = 0; k < sc.obstacles.count(); ++k)
      sc.touching |= sc.obstacles.seen(k).plane && sc.obstacles.seen(k).reach < 1e-9;
    return sc;
  }

  // The path from velocity v0 toward c, from sample `from` (position and time already set) over
  // `steps` samples of `dt`; returns the velocity at its end.
  static Eigen::Vector3d Fly(Path& path, size_t from, size_t steps, double dt, Eigen::Vector3d v,
                             const Eigen::Vector3d& c) {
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

  // The least clearance (m, beyond the reach) along samples from..to of the path; once it is at
  // most `floor`, what it has found so far (at most `floor`), so that a caller taking the
  // largest over paths, `floor` the largest yet, gets the same without scoring every obstacle.
  static double Clearance(const Scene& sc, const Path& path, size_t from, size_t to,
                          double floor = -1e18) {
    if (sc.touching) return -1.0;
    const Eigen::Vector3d& end = path.p[to];  // the bounds are relative to the drone
    double clearance =
        std::min({end.y() - sc.y_min, sc.y_max - end.y(), end.z() - sc.z_min, sc.z_max - end.z()});
    for (int k = 0; k < sc.obstacles.count() && clearance > floor; ++k) {
      const FanClearance::Seen& ob = sc.obstacles.seen(k);
      if (ob.plane) {
        for (size_t i = from; i <= to; ++i)
          clearance =
              std::min(clearance, ob.reach - kBody - ob.n.dot(path.p[i] - ob.vo * path.t[i]));
        continue;
      }
      Eigen::Vector3d prev = ob.rel0 + ob.vo * path.t[from] - path.p[from];
      for (size_t i = from + 1; i <= to; ++i) {
        const Eigen::Vector3d rel = ob.rel0 + ob.vo * path.t[i] - path.p[i];
        clearance = std::min(clearance, SegmentDistance(prev, rel) - ob.radius - kBody);
        prev = rel;
      }
    }
    return clearance;
  }

  Eigen::Vector3d Plan(const double* o, std::vector<VelocityOption>* options = nullptr) const {
    const Scene sc = See(o);
    const Eigen::Vector3d v_now(o[3], o[4], o[5]);
    const int n = static_cast<int>(fan_.size());
    const size_t end1 = kSteps1 + 1, end2 = end1 + kSteps2;
    // First segments: the delay at the current velocity, then the candidate.
    std::vector<Path> paths(static_cast<size_t>(n));
    std::vector<double> score(static_cast<size_t>(n)), clear1(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
      Path& path = paths[static_cast<size_t>(k)];
      path.p[0] = Eigen::Vector3d::Zero();
      path.t[0] = 0;
      path.p[1] = v_now * kDelay;
      path.t[1] = kDelay;
      path.v_end = Fly(path, 1, kSteps1, kFirst / kSteps1, v_now, fan_[static_cast<size_t>(k)]);
      clear1[static_cast<size_t>(k)] = Clearance(sc, path, 0, end1);
      const Eigen::Vector3d& c = fan_[static_cast<size_t>(k)];
      const Eigen::Vector3d end = sc.p + path.p[end1] + c * kSecond;
      score[static_cast<size_t>(k)] = c.x() - kChangeWeight * (c - v_now).norm() -
                                      kHeightWeight * std::abs(end.z() - kCruiseZ) -
                                      kSideWeight * std::abs(end.y());
    }
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return score[static_cast<size_t>(a)] > score[static_cast<size_t>(b)];
    });
    // The best second segment's clearance after first segment k, or the first one's that keeps
    // kMargin2.
    auto escape = [&](int k) {
      Path path = paths[static_cast<size_t>(k)];
      double best = -1e9;
      for (int j = 0; j < n; ++j) {
        Fly(path, end1, kSteps2, kSecond / kSteps2, path.v_end, fan_[static_cast<size_t>(j)]);
        best = std::max(best, Clearance(sc, path, end1, end2, best));
        if (best >= kMargin2) break;
      }
      return best;
    };
    if (options) options->resize(static_cast<size_t>(n));
    int chosen = -1, fallback = order[0];
    double fallback_clearance = -1e18;
    for (int k : order) {
      const double c1 = clear1[static_cast<size_t>(k)];
      double preference = c1;
      if (c1 >= kMargin) {
        const double c2 = escape(k);
        if (c2 >= kMargin2) {
          if (chosen < 0) chosen = k;
          preference = kSafePreference + score[static_cast<size_t>(k)];
        } else {
          preference = std::min(c1, c2);
        }
      }
      if (preference < kSafePreference && preference > fallback_clearance) {
        fallback_clearance = preference;
        fallback = k;
      }
      if (options) {
        (*options)[static_cast<size_t>(k)] = {fan_[static_cast<size_t>(k)], preference};
      } else if (chosen >= 0) {
        break;
      }
    }
    return fan_[static_cast<size_t>(chosen >= 0 ? chosen : fallback)];
  }

  VehicleParams vehicle_;
  int slots_;
  std::vector<Eigen::Vector3d> fan_;
  PolicySpec spec_;
};

}  // namespace

std::shared_ptr<const Policy> MakeLookaheadPolicy(const VehicleParams& vehicle, double speed,
                                                  int slots) {
  return std::make_shared<Lookahead>(vehicle, speed, slots);
}

}  // namespace dodge
