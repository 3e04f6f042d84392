#include "environment_clearance.h"

#include <algorithm>
#include <cmath>

namespace dodge {

double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // Region tests on the triangle's Voronoi regions (vertices, edges, face).
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (p - (b + w * (c - b))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return (p - (a + ab * v + ac * w)).norm();
}

EnvironmentClearance::EnvironmentClearance(const std::vector<MeshNode>& nodes) {
  num_nodes_ = nodes.size();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (size_t n = 0; n < nodes.size(); ++n) {
    const TriangleMesh& m = *nodes[n].mesh;
    for (const auto& t : m.triangles) {
      triangles_.push_back({m.vertices[static_cast<size_t>(t[0])],
                            m.vertices[static_cast<size_t>(t[1])],
                            m.vertices[static_cast<size_t>(t[2])], static_cast<int>(n)});
      for (const auto* v : {&triangles_.back().a, &triangles_.back().b, &triangles_.back().c}) {
        lo = lo.cwiseMin(*v);
        hi = hi.cwiseMax(*v);
      }
    }
  }
  if (triangles_.empty()) return;
  origin_ = lo - Eigen::Vector3d::Constant(1e-6);
  for (int i = 0; i < 3; ++i)
    dims_(i) = std::max(1, static_cast<int>(std::ceil((hi(i) - origin_(i) + 1e-6) / cell_)));
  cells_.resize(static_cast<size_t>(dims_.prod()));
  for (size_t k = 0; k < triangles_.size(); ++k) {
    const Triangle& t = triangles_[k];
    const Eigen::Vector3i a = CellOf(t.a.cwiseMin(t.b).cwiseMin(t.c));
    const Eigen::Vector3i b = CellOf(t.a.cwiseMax(t.b).cwiseMax(t.c));
    ForCells(a, b, [&](size_t cell) { cells_[cell].push_back(static_cast<uint32_t>(k)); });
  }
  stamp_.assign(triangles_.size(), 0);
}

Eigen::Vector3i EnvironmentClearance::CellOf(const Eigen::Vector3d& p) const {
  Eigen::Vector3i c;
  for (int i = 0; i < 3; ++i) {
    c(i) = std::clamp(static_cast<int>(std::floor((p(i) - origin_(i)) / cell_)), 0, dims_(i) - 1);
  }
  return c;
}

template <typename F>
void EnvironmentClearance::ForCells(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
                                    F&& f) const {
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x)
        f(static_cast<size_t>((z * dims_.y() + y) * dims_.x() + x));
}

double EnvironmentClearance::SurfaceDistance(const Eigen::Vector3d& p, double cap) const {
  if (triangles_.empty()) return cap;
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(cap);
  const Eigen::Vector3d plo = p - r, phi = p + r;
  const Eigen::Vector3d glo = origin_, ghi = origin_ + cell_ * dims_.cast<double>();
  if ((phi.array() < glo.array()).any() || (plo.array() > ghi.array()).any()) return cap;
  ++query_;
  double best = cap;
  ForCells(CellOf(plo), CellOf(phi), [&](size_t cell) {
    for (uint32_t k : cells_[cell]) {
      if (stamp_[k] == query_) continue;
      stamp_[k] = query_;
      const Triangle& t = triangles_[k];
      best = std::min(best, PointTriangleDistance(p, t.a, t.b, t.c));
    }
  });
  return best;
}

bool EnvironmentClearance::Inside(const Eigen::Vector3d& p_in) const {
  if (triangles_.empty()) return false;
  // Nudged off the grid of round coordinates that generated meshes use, so the ray almost
  // surely meets no edge or vertex exactly.
  const Eigen::Vector3d p = p_in + Eigen::Vector3d(1.3e-7, 0.7e-7, 0.0);
  const Eigen::Vector3d glo = origin_, ghi = origin_ + cell_ * dims_.cast<double>();
  if (p.x() < glo.x() || p.y() < glo.y() || p.x() > ghi.x() || p.y() > ghi.y() || p.z() > ghi.z())
    return false;
  const Eigen::Vector3i c = CellOf(p);
  ++query_;
  std::vector<int> crossings(num_nodes_, 0);
  ForCells(c, Eigen::Vector3i(c.x(), c.y(), dims_.z() - 1), [&](size_t cell) {
    for (uint32_t k : cells_[cell]) {
      if (stamp_[k] == query_) continue;
      stamp_[k] = query_;
      const Triangle& t = triangles_[k];
      // Vertical ray x = p.x, y = p.y, z > p.z against the triangle (2D point-in-triangle on
      // x-y, then the height of the plane at that point).
      const Eigen::Vector2d a = t.a.head<2>(), b = t.b.head<2>(), cc = t.c.head<2>();
      const Eigen::Vector2d q = p.head<2>();
      auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
        return u.x() * v.y() - u.y() * v.x();
      };
      const double w0 = cross(b - a, q - a), w1 = cross(cc - b, q - b), w2 = cross(a - cc, q - cc);
      const bool inside = (w0 > 0 && w1 > 0 && w2 > 0) || (w0 < 0 && w1 < 0 && w2 < 0);
      if (!inside) continue;
      const double area = w0 + w1 + w2;
      const double z = (w1 * t.a.z() + w2 * t.b.z() + w0 * t.c.z()) / area;
      if (z > p.z()) ++crossings[static_cast<size_t>(t.node)];
    }
  });
  for (int n : crossings)
    if (n % 2 == 1) return true;
  return false;
}

double EnvironmentClearance::Distance(const Eigen::Vector3d& p, double cap) const {
  if (Inside(p)) return -1.0;
  return SurfaceDistance(p, cap);
}

}  // namespace dodge
