// Distances from points to an environment's triangle meshes, for placing obstacles and for the
// difficulty summary (not for the collision verdict, which the collision world decides). A
// uniform grid of 2 m cells holds the triangles; a point is inside a node when a ray straight
// up crosses that node's surface an odd number of times (closed meshes, and height fields that
// a ray from below crosses once).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "dodge/physics/mesh_loading.h"

namespace dodge {

class EnvironmentClearance {
 public:
  explicit EnvironmentClearance(const std::vector<MeshNode>& nodes);
  bool empty() const { return triangles_.empty(); }
  // The distance from p to the nearest triangle if it is below `cap`, else `cap`; -1 when p is
  // inside a node.
  double Distance(const Eigen::Vector3d& p, double cap) const;
  // The distance to the nearest triangle, capped (no inside test).
  double SurfaceDistance(const Eigen::Vector3d& p, double cap) const;
  bool Inside(const Eigen::Vector3d& p) const;

 private:
  struct Triangle {
    Eigen::Vector3d a, b, c;
    int node;
  };
  Eigen::Vector3i CellOf(const Eigen::Vector3d& p) const;
  template <typename F>
  void ForCells(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, F&& f) const;

  std::vector<Triangle> triangles_;
  size_t num_nodes_ = 0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  double cell_ = 2.0;
  std::vector<std::vector<uint32_t>> cells_;
  mutable std::vector<uint32_t> stamp_;  // per triangle; single-threaded use
  mutable uint32_t query_ = 0;
};

// Closest distance from p to triangle (a, b, c).
double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace dodge
