// The two-segment clearance model of builtin:lookahead, shared by the planner and the
// candidate_clearance observation component's `model: lookahead`.
//
// The drone's path toward a candidate velocity c is predicted with the loop the planner flies
// by (a = kGain (c - v) through TrackAcceleration, 50 Hz, one step of action delay: the
// evaluator's default; other delays are not modelled), by TrackingPredictor: the attitude's and
// the motors' response included, from the drone's state, motor speeds and pending command, for
// kFirst (the first segment). A candidate's first clearance is
// the least clearance (beyond the drone's reach FanClearance::kBody) along that path from the
// observed obstacles, each moving at its current velocity and seen as FanClearance::See sees it
// (a sphere, or the plane tangent at its nearest point), and from the bounds at the segment's
// end. Its escape is the best clearance of a second segment of kSecond, flown toward any
// candidate from where the first one ends, by the velocity loop alone (a = kGain (c - v), at
// most kAccelLimit long).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "dodge/policies/planning/candidate_fan.h"
#include "dodge/physics/tracking.h"

namespace dodge {

class LookaheadFan {
 public:
  static constexpr double kGain = 4.0;               // 1/s, the velocity loop's gain
  static constexpr double kAccelLimit = 30.0;        // m/s^2, in the second segment
  static constexpr double kControlDt = 0.02;         // s, the loop's step (50 Hz)
  static constexpr double kFirst = 0.9;              // s, the first segment
  static constexpr double kSecond = 1.2;             // s, the second segment
  static constexpr size_t kSteps1 = 9, kSteps2 = 8;  // samples over each segment
  static constexpr int kStepsPerSample1 = 5;         // control steps between first samples
  static constexpr int kSubsteps = 5;                // integration steps between second samples
  static constexpr double kMargin = 0.4;             // m, the planner's wanted first clearance
  static constexpr double kMargin2 = 0.25;           // m, its wanted escape

  // The loop flown by the vehicle of `d`.
  LookaheadFan(std::vector<Eigen::Vector3d> fan, const DynamicsParams<double>& d);

  // Reads `box` (the six distances world_box_distance gives) and the first `count` FanObstacles
  // slots, and flies every candidate's first segment from the drone's state x and the command
  // pending (TrackingPredictor::Start).
  void See(const double* box, const double* slots, int count, const QuadState<double>& x,
           const Command<double>* pending);
  const std::vector<Eigen::Vector3d>& fan() const { return fan_; }
  double first_clearance(size_t k) const { return clear1_[k]; }
  // Where candidate k's first segment ends, relative to the drone now.
  const Eigen::Vector3d& first_end(size_t k) const { return paths_[k].p[kEnd1]; }
  // The best escape after candidate k's first segment; once some second segment keeps `enough`,
  // the clearance of the first that does (candidates tried from k on, in fan order, wrapping).
  double Escape(size_t k, double enough) const;
  // The candidate_clearance value of candidate k: its first clearance when that keeps kMargin
  // and its escape kMargin2, else the smaller of its first clearance and its escape plus
  // (kMargin - kMargin2); so the planner's rule holds exactly when the value is >= kMargin.
  double Value(size_t k) const;

 private:
  static constexpr size_t kEnd1 = kSteps1, kEnd2 = kEnd1 + kSteps2;
  struct Path {
    std::array<Eigen::Vector3d, kEnd2 + 1> p;  // relative to the drone's position now
    std::array<double, kEnd2 + 1> t;
    Eigen::Vector3d v_end;  // velocity at the end of the first segment
  };
  static Eigen::Vector3d Fly(Path& path, size_t from, size_t steps, double dt, Eigen::Vector3d v,
                             const Eigen::Vector3d& c);
  double Clearance(const Path& path, size_t from, size_t to, double floor) const;

  std::vector<Eigen::Vector3d> fan_;
  TrackingPredictor loop_;
  FanClearance obstacles_;
  std::array<double, kFanMaxSlots> speed_{};  // |vo| of each obstacle seen
  bool touching_ = false;  // a part seen as a plane has its nearest point at the drone's centre
  double y_min_ = 0, y_max_ = 0, z_min_ = 0, z_max_ = 0;  // bounds minus the drone, margins in
  std::vector<Path> paths_;
  std::vector<double> clear1_;
};

}  // namespace dodge
