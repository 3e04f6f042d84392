// Obstacle shapes in their own frame O: sphere, box, capsule and cylinder (axis along z_O), and
// triangle meshes. Plain immutable values; the collision backends build their own geometry from
// them (collision_world.h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

namespace dodge {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  // m, in the shape frame
  std::vector<std::array<int, 3>> triangles;
};

class Shape {
 public:
  enum class Type { kSphere, kBox, kCapsule, kCylinder, kMesh };
  static const char* TypeName(Type type);  // "sphere", "box", ...

  static Shape Sphere(double radius);
  static Shape Box(const Eigen::Vector3d& size);  // full extents along x, y, z
  // `length`: distance between the centres of the two hemispheres (total height length + 2 r).
  static Shape Capsule(double radius, double length);
  static Shape Cylinder(double radius, double length);  // `length`: full height
  static Shape Mesh(std::shared_ptr<const TriangleMesh> mesh);

  Type type() const { return type_; }
  const char* type_name() const { return TypeName(type_); }
  double radius() const { return radius_; }
  const Eigen::Vector3d& size() const { return size_; }
  double length() const { return length_; }
  const TriangleMesh* mesh() const { return mesh_.get(); }
  const std::shared_ptr<const TriangleMesh>& shared_mesh() const { return mesh_; }

  // A sphere containing the shape (centre in the shape frame), and the largest distance of any
  // point of the shape from the frame's origin (what a rotation about O can sweep).
  const Eigen::Vector3d& bounding_centre() const { return bounding_centre_; }
  double bounding_radius() const { return bounding_radius_; }
  double max_extent_from_origin() const { return bounding_centre_.norm() + bounding_radius_; }

 private:
  Shape() = default;
  void SetBounds(const Eigen::Vector3d& centre, double radius);

  Type type_ = Type::kSphere;
  double radius_ = 0.0;
  Eigen::Vector3d size_ = Eigen::Vector3d::Zero();
  double length_ = 0.0;
  std::shared_ptr<const TriangleMesh> mesh_;
  Eigen::Vector3d bounding_centre_ = Eigen::Vector3d::Zero();
  double bounding_radius_ = 0.0;
};

}  // namespace dodge
