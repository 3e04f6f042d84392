// An independent oracle for collision tests: exact closest-point projections onto the solid
// primitives (box, cylinder, capsule, sphere), exact signed point distances, and the distance
// between two convex solids by alternating projections (von Neumann), which converges to the
// true distance for separated solids and to 0 for overlapping ones. Nothing here uses Bullet or
// FCL.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "dodge/physics/shapes.h"
#include "dodge/physics/vehicle.h"

namespace dodge::oracle {

// A solid primitive posed in the world.
struct Solid {
  Shape::Type type = Shape::Type::kSphere;
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // box half extents
  double radius = 0.0;
  double half_length = 0.0;  // cylinder / capsule
  Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();

  static Solid FromShape(const Shape& s, const Eigen::Isometry3d& X) {
    Solid o;
    o.type = s.type();
    o.half = 0.5 * s.size();
    o.radius = s.radius();
    o.half_length = 0.5 * s.length();
    o.X_WS = X;
    return o;
  }
  // The same solid shrunk by `e` on every side (its points deeper than e).
  Solid Eroded(double e) const {
    Solid o = *this;
    o.half = (half.array() - e).max(0.0);
    o.radius = std::max(0.0, radius - e);
    if (type == Shape::Type::kCylinder) o.half_length = std::max(0.0, half_length - e);
    return o;
  }

  // Closest point of the solid to x (x itself when inside), in world coordinates.
  Eigen::Vector3d Project(const Eigen::Vector3d& x_W) const {
    const Eigen::Vector3d x = X_WS.inverse() * x_W;
    Eigen::Vector3d y = x;
    switch (type) {
      case Shape::Type::kBox:
        y = x.cwiseMax(-half).cwiseMin(half);
        break;
      case Shape::Type::kSphere:
        if (x.norm() > radius) y = x * (radius / x.norm());
        break;
      case Shape::Type::kCylinder: {
        y.z() = std::clamp(x.z(), -half_length, half_length);
        const double rho = std::hypot(x.x(), x.y());
        if (rho > radius) {
          y.x() = x.x() * radius / rho;
          y.y() = x.y() * radius / rho;
        }
        break;
      }
      case Shape::Type::kCapsule: {
        const Eigen::Vector3d axis_point(0, 0, std::clamp(x.z(), -half_length, half_length));
        const Eigen::Vector3d d = x - axis_point;
        y = d.norm() > radius ? Eigen::Vector3d(axis_point + d * (radius / d.norm())) : x;
        break;
      }
      case Shape::Type::kMesh:
        break;
    }
    return X_WS * y;
  }

  // Exact signed distance from a point (negative inside).
  double SignedDistance(const Eigen::Vector3d& x_W) const {
    const Eigen::Vector3d x = X_WS.inverse() * x_W;
    switch (type) {
      case Shape::Type::kBox: {
        const Eigen::Vector3d q = x.cwiseAbs() - half;
        const double outside = q.cwiseMax(0.0).norm();
        return outside > 0.0 ? outside : q.maxCoeff();
      }
      case Shape::Type::kSphere:
        return x.norm() - radius;
      case Shape::Type::kCylinder: {
        const double dr = std::hypot(x.x(), x.y()) - radius;
        const double dz = std::abs(x.z()) - half_length;
        const double outside = std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
        return outside > 0.0 ? outside : std::max(dr, dz);
      }
      case Shape::Type::kCapsule:
        return (x - Eigen::Vector3d(0, 0, std::clamp(x.z(), -half_length, half_length))).norm() -
               radius;
      case Shape::Type::kMesh:
        break;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }
};

// Distance between two convex solids: 0 when they overlap.
inline double ConvexDistance(const Solid& a, const Solid& b) {
  Eigen::Vector3d x = a.X_WS.translation();
  double previous = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d y = b.Project(x);
    x = a.Project(y);
    const double d = (x - y).norm();
    if (d < 1e-13 || previous - d < 1e-14 * std::max(1.0, d)) return d;
    previous = d;
  }
  return previous;
}

// The drone body as oracle solids at pose X_WB.
inline std::vector<Solid> DroneSolids(const VehicleParams& vehicle, const Eigen::Isometry3d& X_WB) {
  const CollisionBodyParams& b = vehicle.collision_body();
  std::vector<Solid> parts;
  parts.push_back(Solid::FromShape(Shape::Box(b.body_size), X_WB));
  for (int i = 0; i < 4; ++i) {
    Eigen::Isometry3d X_BP = Eigen::Isometry3d::Identity();
    X_BP.translation() = Eigen::Vector3d(vehicle.dynamics().rotor_xy_B(0, i),
                                         vehicle.dynamics().rotor_xy_B(1, i), b.propeller_z);
    parts.push_back(
        Solid::FromShape(Shape::Cylinder(b.propeller_radius, b.propeller_thickness), X_WB * X_BP));
  }
  return parts;
}

// Exact signed distance from the drone body to a sphere.
inline double DroneSphereDistance(const std::vector<Solid>& drone, const Eigen::Vector3d& centre,
                                  double radius) {
  double best = std::numeric_limits<double>::infinity();
  for (const Solid& part : drone) best = std::min(best, part.SignedDistance(centre) - radius);
  return best;
}

// Distance (0 when touching or overlapping) from the drone body to any convex solid.
inline double DroneSolidDistance(const std::vector<Solid>& drone, const Solid& obstacle) {
  double best = std::numeric_limits<double>::infinity();
  for (const Solid& part : drone) best = std::min(best, ConvexDistance(part, obstacle));
  return best;
}

}  // namespace dodge::oracle
