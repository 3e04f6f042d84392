// Builds a policy's observation vector from the drone state and the world at the same instant,
// exactly as its layout says (policy.h): what is sensed. Feature components are the policy's
// to compute; a layout holding one is refused. One builder per episode: it keeps its candidate
// lists and scratch space, so the centre-distance sort does not allocate (a surface-distance layout
// still gets a fresh list from CollisionWorld::Nearest each step).
#pragma once

#include <optional>
#include <vector>

#include "dodge/evaluation/policy.h"
#include "dodge/evaluation/scenario.h"
#include "dodge/physics/collision_world.h"

namespace dodge {

// The last CollisionWorld::Nearest query an observation made and its answer, shared by the
// builders that observe one episode at the same instants (training: the student's observation
// and the teacher's labels): a builder asking exactly the same question (world, pose, time,
// count) takes the stored list instead of searching again, so the values are the same bits.
struct NearestMemo {
  const CollisionWorld* world = nullptr;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Vector4d q_WB = Eigen::Vector4d::Zero();  // the quaternion's coefficients
  double t = 0.0;
  size_t k = 0;
  std::vector<ObjectDistance> nearest;
};

class ObservationBuilder {
 public:
  ObservationBuilder(const ObservationLayout& layout, const Scenario& scenario,
                     const CollisionWorld& world);
  size_t size() const { return size_; }
  // Writes size() values for the drone state `s` at time t; `pending` is the command the episode
  // applies over the next step (nullptr without an action delay).
  void Build(const QuadState<double>& s, double t, double* out,
             const Command<double>* pending = nullptr);
  // Reads and writes `memo` (which must outlive the builder, or be reset with nullptr) for its
  // nearest-obstacle queries.
  void ShareNearest(NearestMemo* memo) { memo_ = memo; }

 private:
  void PutObstacles(const component::Obstacles& c, const QuadState<double>& s,
                    const Eigen::Matrix3d& R_WB, double t, double* out);

  const ObservationLayout& layout_;
  const Scenario& scenario_;
  const CollisionWorld& world_;
  size_t size_ = 0;
  std::vector<size_t> dynamic_first_;  // object indices: moving ones, then static ones
  std::vector<size_t> scene_order_;    // object indices in world order
  struct Candidate {
    double key;
    size_t order;
    size_t object;
  };
  std::vector<Candidate> scratch_;
  NearestMemo* memo_ = nullptr;
};

}  // namespace dodge
