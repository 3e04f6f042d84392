// Distances from points to an environment's triangle meshes, for placing obstacles and for the
// difficulty summary (not for the collision verdict, which the collision world decides). A
// uniform grid of 2 m cells holds the triangles; a point is inside a node when a ray straight
// up crosses that node's surface an odd number of times (closed meshes, and height fields that
// a ray from below crosses once). Queries change nothing: one instance serves every thread.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "dodge/physics/mesh_loading.h"

namespace dodge {

class EnvironmentClearance {
 public:
  explicit EnvironmentClearance(const std::vector<MeshNode>& nodes);
  // The one built from these nodes' meshes (the same mesh objects, in order), shared while they
  // live: LoadMeshNodes hands out the same meshes for the same file content, so every scenario
  // in an environment shares one grid instead of building its own.
  static std::shared_ptr<const EnvironmentClearance> Shared(const std::vector<MeshNode>& nodes);
  bool empty() const { return triangles_.empty(); }
  // The distance from p to the nearest triangle if it is below `cap`, else `cap`; -1 when p is
  // inside a node.
  double Distance(const Eigen::Vector3d& p, double cap) const;
  // The distance to the nearest triangle, capped (no inside test).
  double SurfaceDistance(const Eigen::Vector3d& p, double cap) const;
  bool Inside(const Eigen::Vector3d& p) const;
  // Distance(p, cap) <= distance, for 0 <= distance < cap: the same answer, found faster
  // (the surface first, stopping at the first triangle within `distance` and skipping those
  // whose box is farther; the inside test only when no triangle is near).
  bool Within(const Eigen::Vector3d& p, double distance, double cap) const;

 private:
  struct Triangle {
    Eigen::Vector3d a, b, c;
    int node;
    Eigen::Vector3d lo, hi;  // its box
    Eigen::Vector3i first;   // the cell of lo: a query visits it in the first of its cells
  };
  Eigen::Vector3i CellOf(const Eigen::Vector3d& p) const;
  // The cells [lo, hi] of the box within `reach` of p; false when it misses the grid (or the
  // grid is empty).
  bool CellsNear(const Eigen::Vector3d& p, double reach, Eigen::Vector3i* lo,
                 Eigen::Vector3i* hi) const;
  template <typename F>
  void ForCells(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, F&& f) const;
  // Each triangle in the cells [lo, hi] once: in the first cell of those it spans.
  template <typename F>
  bool ForTriangles(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi, F&& f) const;

  std::vector<Triangle> triangles_;
  size_t num_nodes_ = 0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  double cell_ = 2.0;
  std::vector<std::vector<uint32_t>> cells_;
};

// Closest distance from p to triangle (a, b, c).
double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace dodge
