#include "environment_clearance.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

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
      const Eigen::Vector3d& a = m.vertices[static_cast<size_t>(t[0])];
      const Eigen::Vector3d& b = m.vertices[static_cast<size_t>(t[1])];
      const Eigen::Vector3d& c = m.vertices[static_cast<size_t>(t[2])];
      triangles_.push_back({a, b, c, static_cast<int>(n), a.cwiseMin(b).cwiseMin(c),
                            a.cwiseMax(b).cwiseMax(c), Eigen::Vector3i::Zero()});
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
    Triangle& t = triangles_[k];
    t.first = CellOf(t.lo);
    ForCells(t.first, CellOf(t.hi),
             [&](size_t cell) { cells_[cell].push_back(static_cast<uint32_t>(k)); });
  }
}

std::shared_ptr<const EnvironmentClearance> EnvironmentClearance::Shared(
    const std::vector<MeshNode>& nodes) {
  // Keyed by the meshes' addresses, valid while every one of them lives (an address cannot be
  // reused before); meshes are immutable, so a live entry is never stale.
  struct Entry {
    std::vector<std::weak_ptr<const TriangleMesh>> meshes;
    std::shared_ptr<const EnvironmentClearance> built;
  };
  std::vector<const TriangleMesh*> key;
  for (const MeshNode& n : nodes) key.push_back(n.mesh.get());
  static std::mutex mutex;
  static std::map<std::vector<const TriangleMesh*>, Entry> cache;
  auto alive = [](const Entry& e) {
    for (const auto& m : e.meshes)
      if (m.expired()) return false;
    return true;
  };
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto hit = cache.find(key);
    if (hit != cache.end() && alive(hit->second)) return hit->second.built;
  }
  auto built = std::make_shared<const EnvironmentClearance>(nodes);
  Entry e{{}, built};
  for (const MeshNode& n : nodes) e.meshes.push_back(n.mesh);
  const std::lock_guard<std::mutex> lock(mutex);
  for (auto it = cache.begin(); it != cache.end();)  // drop the dead
    it = alive(it->second) ? std::next(it) : cache.erase(it);
  cache[key] = std::move(e);
  return built;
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

template <typename F>
bool EnvironmentClearance::ForTriangles(const Eigen::Vector3i& lo, const Eigen::Vector3i& hi,
                                        F&& f) const {
  // A triangle listed in several of the cells is taken in the first of them that the query
  // visits, the corner max(lo, its first cell) of the overlap: no per-query marks, so queries
  // write nothing and threads can share one instance. `f` returns false to stop.
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x)
        for (uint32_t k : cells_[static_cast<size_t>((z * dims_.y() + y) * dims_.x() + x)]) {
          const Triangle& t = triangles_[k];
          if (x != std::max(lo.x(), t.first.x()) || y != std::max(lo.y(), t.first.y()) ||
              z != std::max(lo.z(), t.first.z()))
            continue;
          if (!f(t)) return false;
        }
  return true;
}

bool EnvironmentClearance::CellsNear(const Eigen::Vector3d& p, double reach, Eigen::Vector3i* lo,
                                     Eigen::Vector3i* hi) const {
  if (triangles_.empty()) return false;
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(reach);
  const Eigen::Vector3d plo = p - r, phi = p + r;
  const Eigen::Vector3d glo = origin_, ghi = origin_ + cell_ * dims_.cast<double>();
  if ((phi.array() < glo.array()).any() || (plo.array() > ghi.array()).any()) return false;
  *lo = CellOf(plo);
  *hi = CellOf(phi);
  return true;
}

double EnvironmentClearance::SurfaceDistance(const Eigen::Vector3d& p, double cap) const {
  Eigen::Vector3i lo, hi;
  if (!CellsNear(p, cap, &lo, &hi)) return cap;
  double best = cap;
  ForTriangles(lo, hi, [&](const Triangle& t) {
    best = std::min(best, PointTriangleDistance(p, t.a, t.b, t.c));
    return true;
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
  std::vector<int> crossed;  // the node of each crossing (rarely any: no allocation then)
  ForTriangles(c, Eigen::Vector3i(c.x(), c.y(), dims_.z() - 1), [&](const Triangle& t) {
    // Vertical ray x = p.x, y = p.y, z > p.z against the triangle (2D point-in-triangle on
    // x-y, then the height of the plane at that point).
    const Eigen::Vector2d a = t.a.head<2>(), b = t.b.head<2>(), cc = t.c.head<2>();
    const Eigen::Vector2d q = p.head<2>();
    auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
      return u.x() * v.y() - u.y() * v.x();
    };
    const double w0 = cross(b - a, q - a), w1 = cross(cc - b, q - b), w2 = cross(a - cc, q - cc);
    const bool inside = (w0 > 0 && w1 > 0 && w2 > 0) || (w0 < 0 && w1 < 0 && w2 < 0);
    if (!inside) return true;
    const double area = w0 + w1 + w2;
    const double z = (w1 * t.a.z() + w2 * t.b.z() + w0 * t.c.z()) / area;
    if (z > p.z()) crossed.push_back(t.node);
    return true;
  });
  // Inside when some node is crossed an odd number of times.
  std::sort(crossed.begin(), crossed.end());
  for (size_t i = 0; i < crossed.size();) {
    size_t j = i;
    while (j < crossed.size() && crossed[j] == crossed[i]) ++j;
    if ((j - i) % 2 == 1) return true;
    i = j;
  }
  return false;
}

double EnvironmentClearance::Distance(const Eigen::Vector3d& p, double cap) const {
  if (Inside(p)) return -1.0;
  return SurfaceDistance(p, cap);
}

bool EnvironmentClearance::Within(const Eigen::Vector3d& p, double distance, double cap) const {
  if (triangles_.empty()) return false;
  // SurfaceDistance(p, cap) <= distance exactly when one of the triangles it visits (the same
  // cells) has PointTriangleDistance <= distance: the first such one answers. A triangle whose
  // box is farther than `distance` is not within it; the margin (far above the rounding of either
  // distance, for coordinates below 1e5 m) keeps the skip on the safe side of that comparison.
  bool near = false;
  Eigen::Vector3i lo, hi;
  if (CellsNear(p, cap, &lo, &hi)) {
    const double skip2 = (distance + 1e-6) * (distance + 1e-6);
    ForTriangles(lo, hi, [&](const Triangle& t) {
      if ((t.lo - p).cwiseMax(p - t.hi).cwiseMax(0.0).squaredNorm() > skip2) return true;
      near = PointTriangleDistance(p, t.a, t.b, t.c) <= distance;
      return !near;
    });
  }
  // Distance is -1 inside a node, at most `distance` (>= 0 here) either way.
  return near || Inside(p);
}

}  // namespace dodge
