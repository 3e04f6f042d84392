#include "dodge/physics/shapes.h"

#include <cmath>

#include "dodge/physics/check.h"

namespace dodge {

void Shape::SetBounds(const Eigen::Vector3d& centre, double radius) {
  bounding_centre_ = centre;
  bounding_radius_ = radius;
}

Shape Shape::Sphere(double radius) {
  DODGE_CHECK(radius > 0.0, "sphere radius must be positive");
  Shape s;
  s.type_ = Type::kSphere;
  s.radius_ = radius;
  s.SetBounds(Eigen::Vector3d::Zero(), radius);
  return s;
}

Shape Shape::Box(const Eigen::Vector3d& size) {
  DODGE_CHECK((size.array() > 0.0).all(), "box extents must be positive");
  Shape s;
  s.type_ = Type::kBox;
  s.size_ = size;
  s.SetBounds(Eigen::Vector3d::Zero(), 0.5 * size.norm());
  return s;
}

Shape Shape::Capsule(double radius, double length) {
  DODGE_CHECK(radius > 0.0 && length >= 0.0, "capsule radius must be positive, length >= 0");
  Shape s;
  s.type_ = Type::kCapsule;
  s.radius_ = radius;
  s.length_ = length;
  s.SetBounds(Eigen::Vector3d::Zero(), 0.5 * length + radius);
  return s;
}

Shape Shape::Cylinder(double radius, double length) {
  DODGE_CHECK(radius > 0.0 && length > 0.0, "cylinder radius and length must be positive");
  Shape s;
  s.type_ = Type::kCylinder;
  s.radius_ = radius;
  s.length_ = length;
  s.SetBounds(Eigen::Vector3d::Zero(), std::hypot(radius, 0.5 * length));
  return s;
}

Shape Shape::Mesh(std::shared_ptr<const TriangleMesh> mesh) {
  DODGE_CHECK(mesh != nullptr && !mesh->vertices.empty() && !mesh->triangles.empty(),
              "mesh must have vertices and triangles");
  Shape s;
  s.type_ = Type::kMesh;
  // Centre of the bounding box; radius to the farthest vertex (not minimal, but tight enough).
  Eigen::Vector3d lo = mesh->vertices.front(), hi = lo;
  for (const auto& v : mesh->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  double radius = 0.0;
  for (const auto& v : mesh->vertices) radius = std::max(radius, (v - centre).norm());
  s.mesh_ = std::move(mesh);
  s.SetBounds(centre, radius);
  return s;
}

const char* Shape::TypeName(Type type) {
  switch (type) {
    case Type::kSphere:
      return "sphere";
    case Type::kBox:
      return "box";
    case Type::kCapsule:
      return "capsule";
    case Type::kCylinder:
      return "cylinder";
    case Type::kMesh:
      return "mesh";
  }
  return "?";
}

}  // namespace dodge
