#include "dodge/physics/collision_world.h"

#include <BulletCollision/BroadphaseCollision/btDbvt.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <mutex>
#include <queue>

#include "dodge/physics/check.h"
#include "dodge/physics/errors.h"

namespace dodge {

namespace {

using Isometry = Eigen::Isometry3d;

// FCL mesh-distance settings, set explicitly (FCL's defaults change answers) and reported by
// CollisionBackendDescription().
constexpr double kFclDistanceTolerance = 1e-9;  // GJK convergence; FCL's 1e-6 shows in results
constexpr double kFclRelativeError = 0.0;       // no BVH pruning slack: exact nearest triangle
constexpr double kFclAbsoluteError = 0.0;

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d FromBt(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btTransform ToBt(const Isometry& X) {
  const Eigen::Quaterniond q(X.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), ToBt(X.translation()));
}
fcl::Transform3d ToFcl(const Isometry& X) {
  fcl::Transform3d out = fcl::Transform3d::Identity();
  out.linear() = X.linear();
  out.translation() = X.translation();
  return out;
}

Isometry Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Isometry X = Isometry::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = p;
  return X;
}

// A convex piece for Bullet's GJK/EPA: the core shape (a point for spheres, a segment for
// capsules, the shape itself otherwise) with zero margin, plus the radius to subtract.
struct ConvexGeometry {
  std::unique_ptr<btConvexShape> shape;
  double core_radius = 0.0;
};

// A primitive at full size as a Bullet convex: boxes and cylinders with zero margin (Bullet
// would round them), spheres and capsules with their radius as the margin.
std::unique_ptr<btConvexShape> MakeBulletConvex(const Shape& s) {
  std::unique_ptr<btConvexShape> shape;
  switch (s.type()) {
    case Shape::Type::kSphere:
      return std::make_unique<btSphereShape>(s.radius());
    case Shape::Type::kCapsule:
      return std::make_unique<btCapsuleShapeZ>(s.radius(), s.length());
    case Shape::Type::kBox:
      shape = std::make_unique<btBoxShape>(ToBt(0.5 * s.size()));
      break;
    case Shape::Type::kCylinder:
      shape =
          std::make_unique<btCylinderShapeZ>(btVector3(s.radius(), s.radius(), 0.5 * s.length()));
      break;
    case Shape::Type::kMesh:
      DODGE_CHECK(false, "a mesh is not a convex primitive");
  }
  shape->setMargin(0.0);
  return shape;
}

ConvexGeometry MakeConvex(const Shape& s) {
  ConvexGeometry g;
  if (s.type() == Shape::Type::kSphere) {
    g.shape = std::make_unique<btSphereShape>(0.0);  // the core: a point
    g.core_radius = s.radius();
    return g;
  }
  // btCapsuleShapeZ's core is its segment; its margin is its radius, which GJK ignores.
  g.shape = MakeBulletConvex(s);
  g.core_radius = s.type() == Shape::Type::kCapsule ? s.radius() : 0.0;
  return g;
}

std::shared_ptr<fcl::CollisionGeometryd> BuildFclMesh(const TriangleMesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    triangles.emplace_back(static_cast<size_t>(t[0]), static_cast<size_t>(t[1]),
                           static_cast<size_t>(t[2]));
  }
  model->beginModel();
  model->addSubModel(mesh.vertices, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

// What a world builds from a mesh (FCL's tree, Bullet's ray shape), built once per mesh alive and
// shared by every world that holds the mesh: an environment's parts are the same meshes in every
// scenario. An entry is valid while its mesh is alive: the address cannot be reused before.
// Both are only read by queries. The cache holds what it built for as long as the mesh lives (not
// only while some world holds it): a run builds one world per scenario, one after the other, and
// the environment's meshes (held by LoadMeshNodes' cache) outlive them all, so its trees are
// built once per process instead of once per scenario. A dead mesh's entry is dropped at the next
// build.
template <typename T, typename Build>
std::shared_ptr<T> SharedPerMesh(const std::shared_ptr<const TriangleMesh>& mesh, Build build) {
  struct Entry {
    std::weak_ptr<const TriangleMesh> mesh;
    std::shared_ptr<T> built;
  };
  static std::mutex mutex;
  static std::map<const TriangleMesh*, Entry> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  Entry& e = cache[mesh.get()];
  if (!e.mesh.expired() && e.built) return e.built;
  std::shared_ptr<T> built = build(*mesh);
  e = {mesh, built};
  for (auto it = cache.begin(); it != cache.end();)  // drop the dead
    it = it->second.mesh.expired() ? cache.erase(it) : std::next(it);
  return built;
}

// One part of the drone body, in both backends.
struct BodyPart {
  Isometry X_BP;
  ConvexGeometry convex;
  std::shared_ptr<fcl::CollisionGeometryd> fcl_shape;
  double bounding_radius = 0.0;  // about the part's origin
};

struct PairResult {
  double distance = 0.0;
  Eigen::Vector3d on_drone, on_object, normal;  // normal: from the object toward the drone
};

class Leaves : public btDbvt::ICollide {
 public:
  explicit Leaves(std::vector<size_t>* out) : out_(out) {}
  void Process(const btDbvtNode* leaf) override {
    out_->push_back(*static_cast<const size_t*>(leaf->data));
  }

 private:
  std::vector<size_t>* out_;
};

}  // namespace

std::string CollisionBackendDescription() {
  char fcl[160];
  std::snprintf(fcl, sizeof(fcl),
                "fcl BVH OBBRSS distance, GST_LIBCCD, distance_tolerance %g, rel_err %g, "
                "abs_err %g, unsigned",
                kFclDistanceTolerance, kFclRelativeError, kFclAbsoluteError);
  return std::string(
             "broad phase: bullet btDbvt over static AABBs; convex distance: bullet "
             "btGjkEpaSolver2::SignedDistance, margins 0, spheres/capsules as core + "
             "radius; mesh distance: ") +
         fcl + "; swept: conservative advancement; rays: bullet rayTestSingle, spheres analytic";
}

const char* ToString(CollisionMode mode) {
  switch (mode) {
    case CollisionMode::kPoint:
      return "point";
    case CollisionMode::kBody:
      return "body";
    case CollisionMode::kSwept:
      return "swept";
  }
  return "?";
}

CollisionMode ParseCollisionMode(const std::string& text) {
  if (text == "point") return CollisionMode::kPoint;
  if (text == "body") return CollisionMode::kBody;
  if (text == "swept") return CollisionMode::kSwept;
  throw InputError("collision mode: expected 'point', 'body' or 'swept', found '" + text + "'");
}

// Full-size Bullet shapes for ray casts (the distance queries use cores and zero margins).
struct MeshRayShape {
  std::unique_ptr<btTriangleIndexVertexArray> triangles;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
};

std::shared_ptr<MeshRayShape> BuildMeshRayShape(const TriangleMesh& m) {
  // Bullet reads the mesh in place: Eigen::Vector3d is three packed btScalar (double).
  btIndexedMesh part;
  part.m_numTriangles = static_cast<int>(m.triangles.size());
  part.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(m.triangles.data());
  part.m_triangleIndexStride = static_cast<int>(sizeof(m.triangles[0]));
  part.m_numVertices = static_cast<int>(m.vertices.size());
  part.m_vertexBase = reinterpret_cast<const unsigned char*>(m.vertices.data());
  part.m_vertexStride = static_cast<int>(sizeof(m.vertices[0]));
  part.m_indexType = PHY_INTEGER;
  part.m_vertexType = PHY_DOUBLE;
  auto out = std::make_shared<MeshRayShape>();
  out->triangles = std::make_unique<btTriangleIndexVertexArray>();
  out->triangles->addIndexedMesh(part, PHY_INTEGER);
  out->shape = std::make_unique<btBvhTriangleMeshShape>(out->triangles.get(), true);
  return out;
}

struct RayGeometry {
  std::shared_ptr<MeshRayShape> mesh;         // meshes (shared between worlds)
  std::unique_ptr<btCollisionShape> convex;   // the rest
  std::unique_ptr<btCollisionObject> object;  // only carries the shape into Bullet's callback
  btCollisionShape* shape() const {
    return mesh ? static_cast<btCollisionShape*>(mesh->shape.get()) : convex.get();
  }
};

RayGeometry MakeRayGeometry(const Shape& s) {
  RayGeometry g;
  switch (s.type()) {
    case Shape::Type::kSphere:
    case Shape::Type::kCapsule:
    case Shape::Type::kBox:
    case Shape::Type::kCylinder:
      g.convex = MakeBulletConvex(s);
      break;
    case Shape::Type::kMesh:
      g.mesh = SharedPerMesh<MeshRayShape>(s.shared_mesh(), BuildMeshRayShape);
      break;
  }
  g.object = std::make_unique<btCollisionObject>();
  g.object->setCollisionShape(g.shape());
  return g;
}

static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(btScalar), "mesh vertices are read in place");

namespace {
// Distance from x to the axis-aligned box [lo, hi]; 0 when x is inside.
double BoxGap(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& x) {
  return (lo - x).cwiseMax(x - hi).cwiseMax(0.0).norm();
}
}  // namespace

struct CollisionWorld::Impl {
  std::vector<WorldObject> objects;
  std::vector<ConvexGeometry> convex;                              // per object (non-mesh)
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> fcl_mesh;  // per object (mesh)
  std::vector<RayGeometry> rays;                                   // per object
  std::vector<BodyPart> parts;
  ConvexGeometry drone_centre;  // a point, for `point` mode
  std::shared_ptr<fcl::CollisionGeometryd> fcl_point;
  double drone_radius = 0.0;
  DynamicsParams<double> dynamics;
  CollisionOptions options;

  std::vector<Eigen::Vector3d> static_sphere_centre;  // world bounding spheres of static objects
  std::vector<double> static_sphere_radius;           // -1 for moving objects
  std::vector<Eigen::Vector3d> static_box_lo, static_box_hi;  // world AABBs of static objects

  // Lower bound on the body-object surface distance for a static object: the larger of the
  // bounding-sphere and bounding-box gaps. With the drone's centre inside the box, the box gives
  // no bound on a convex object's penetration (it can be deeper than the drone's radius): the
  // sphere's alone then. A mesh's distance is never below 0.
  double StaticGap(const Eigen::Vector3d& p_WB, size_t j) const {
    const double sphere = (static_sphere_centre[j] - p_WB).norm() - static_sphere_radius[j];
    const double box = BoxGap(static_box_lo[j], static_box_hi[j], p_WB);
    if (box == 0.0 && fcl_mesh[j] == nullptr) return sphere - drone_radius;
    return std::max(sphere, box) - drone_radius;
  }
  btDbvt static_tree;
  std::vector<size_t> static_index_storage;  // stable addresses for the tree's leaf data
  std::vector<size_t> dynamic_objects;

  ~Impl() { static_tree.clear(); }

  // Signed distance between one convex or FCL geometry at X_WA (the drone side) and object j.
  // With an `upper` bound, a mesh's BVH search starts from it (FCL keeps the smaller of it and
  // each triangle's distance, and prunes against that): the result is the same as without the
  // bound when the distance is below it, and +infinity otherwise. Convex pairs ignore it.
  PairResult PairDistance(const ConvexGeometry& a_convex,
                          const std::shared_ptr<fcl::CollisionGeometryd>& a_fcl,
                          const Isometry& X_WA, size_t j, const Isometry& X_WO,
                          double upper = std::numeric_limits<double>::infinity()) const {
    PairResult r;
    if (fcl_mesh[j] != nullptr) {
      fcl::DistanceRequestd request;
      request.enable_nearest_points = true;
      request.enable_signed_distance = false;  // FCL's mesh distance is unsigned
      request.gjk_solver_type = fcl::GST_LIBCCD;
      request.distance_tolerance = kFclDistanceTolerance;
      request.rel_err = kFclRelativeError;
      request.abs_err = kFclAbsoluteError;
      fcl::DistanceResultd result;
      // Bounds at or below 0 are not given to FCL: it would return at once (its "satisfied"
      // test is min_distance <= 0), and a mesh distance is never below 0 here anyway.
      if (upper <= 0.0) {
        r.distance = std::numeric_limits<double>::infinity();
        return r;
      }
      const bool bounded = upper < std::numeric_limits<double>::infinity();
      if (bounded) result.min_distance = upper;
      // The geometry overload: a CollisionObject would recompute the mesh's AABB every call.
      fcl::distance(a_fcl.get(), ToFcl(X_WA), fcl_mesh[j].get(), ToFcl(X_WO), request, result);
      if (bounded && !(result.min_distance < upper)) {  // no triangle nearer than the bound
        r.distance = std::numeric_limits<double>::infinity();
        return r;
      }
      r.distance = std::max(0.0, result.min_distance);
      // FCL 0.7's shape-vs-mesh distance (libccd's shapeTriangleDistance) hands back the
      // nearest points in the other order: [0] on the mesh, [1] on the shape, both in world
      // axes (the drone's parts are always shapes). The test
      // WitnessPointsAreOnTheObjectInWorldAxes checks them against the plane of a posed floor.
      r.on_drone = result.nearest_points[1];
      r.on_object = result.nearest_points[0];
      const Eigen::Vector3d gap = r.on_drone - r.on_object;
      r.normal = gap.norm() > 0.0 ? Eigen::Vector3d(gap.normalized()) : Eigen::Vector3d::UnitZ();
      return r;
    }
    const ConvexGeometry& b = convex[j];
    btGjkEpaSolver2::sResults result;
    const btVector3 guess = ToBt(X_WO.translation() - X_WA.translation());
    const bool ok = btGjkEpaSolver2::SignedDistance(a_convex.shape.get(), ToBt(X_WA), b.shape.get(),
                                                    ToBt(X_WO), guess, result);
    if (!ok) {
      // EPA failed on a degenerate overlap: the shapes do overlap, depth unknown.
      r.distance = 0.0;
      r.on_drone = r.on_object = 0.5 * (X_WA.translation() + X_WO.translation());
      r.normal = Eigen::Vector3d::UnitZ();
      return r;
    }
    // Bullet gives the normal in A's frame: the direction that moves A (the drone) out of B.
    r.normal = X_WA.linear() * FromBt(result.normal);
    r.distance = result.distance - a_convex.core_radius - b.core_radius;
    r.on_drone = FromBt(result.witnesses[0]) - a_convex.core_radius * r.normal;
    r.on_object = FromBt(result.witnesses[1]) + b.core_radius * r.normal;
    return r;
  }

  // The body's distance is the smallest over its parts; parts are taken nearest first by
  // bounding spheres, and a part whose sphere is farther than the best so far is skipped; a
  // mesh's search for a later part is bounded by the best so far. With an `upper` bound (the
  // caller needs the distance only when below it), the result is exact when the distance is
  // below `upper` and has distance +infinity otherwise.
  PairResult BodyDistance(const Isometry& X_WB, size_t j, const Isometry& X_WO,
                          double upper = std::numeric_limits<double>::infinity()) const {
    const Shape& shape = objects[j].shape;
    const Eigen::Vector3d c_W = X_WO * shape.bounding_centre();
    std::array<std::pair<double, size_t>, 1 + kNumRotors> order;
    for (size_t i = 0; i < parts.size(); ++i) {
      const Eigen::Vector3d part_W = X_WB * parts[i].X_BP.translation();
      order[i] = {(c_W - part_W).norm() - shape.bounding_radius() - parts[i].bounding_radius, i};
    }
    std::sort(order.begin(), order.begin() + static_cast<long>(parts.size()));
    PairResult best;
    best.distance = upper;
    const bool boxed = static_sphere_radius[j] >= 0.0;  // static: its world box is known
    for (size_t n = 0; n < parts.size(); ++n) {
      if (order[n].first >= best.distance) break;
      const BodyPart& part = parts[order[n].second];
      if (boxed) {
        // A second lower bound, from the object's world box (the order stays the spheres'):
        // the gap between the part's sphere and the box. It bounds a signed distance only
        // while positive (a penetration can be deeper), and a mesh's distance (never < 0).
        const double gap =
            BoxGap(static_box_lo[j], static_box_hi[j], X_WB * part.X_BP.translation()) -
            part.bounding_radius;
        if ((gap > 0.0 || fcl_mesh[j] != nullptr) && gap >= best.distance) continue;
      }
      const PairResult r =
          PairDistance(part.convex, part.fcl_shape, X_WB * part.X_BP, j, X_WO, best.distance);
      if (r.distance < best.distance) best = r;
    }
    // No part below `upper` (only a finite bound can leave it so).
    if (!(best.distance < upper)) best.distance = std::numeric_limits<double>::infinity();
    return best;
  }

  // Lower bound on the body-object surface distance from bounding spheres.
  double BoundingGap(const Eigen::Vector3d& p_WB, size_t j, const ObstacleState& o) const {
    if (static_sphere_radius[j] >= 0.0) return StaticGap(p_WB, j);
    const Shape& s = objects[j].shape;
    const Eigen::Vector3d c_W = o.p_WO + o.q_WO * s.bounding_centre();
    return (c_W - p_WB).norm() - drone_radius - s.bounding_radius();
  }
};

CollisionWorld::CollisionWorld(std::vector<WorldObject> objects, const VehicleParams& vehicle,
                               const CollisionOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.options = options;
  w.dynamics = vehicle.dynamics();
  w.objects = std::move(objects);
  const size_t n = w.objects.size();
  w.convex.resize(n);
  w.fcl_mesh.resize(n);
  w.static_index_storage.resize(n);
  w.rays.resize(n);
  w.static_sphere_centre.assign(n, Eigen::Vector3d::Zero());
  w.static_box_lo.assign(n, Eigen::Vector3d::Zero());
  w.static_box_hi.assign(n, Eigen::Vector3d::Zero());
  w.static_sphere_radius.assign(n, -1.0);
  for (size_t j = 0; j < n; ++j) {
    const WorldObject& o = w.objects[j];
    DODGE_CHECK(o.motion != nullptr, "every world object needs a motion");
    w.rays[j] = MakeRayGeometry(o.shape);
    if (o.shape.type() == Shape::Type::kMesh) {
      w.fcl_mesh[j] = SharedPerMesh<fcl::CollisionGeometryd>(o.shape.shared_mesh(), BuildFclMesh);
    } else {
      w.convex[j] = MakeConvex(o.shape);
    }
    if (o.motion->IsStatic()) {
      const ObstacleState s = o.motion->At(0.0);
      const Eigen::Vector3d c = s.p_WO + s.q_WO * o.shape.bounding_centre();
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(o.shape.bounding_radius());
      w.static_sphere_centre[j] = c;
      w.static_sphere_radius[j] = o.shape.bounding_radius();
      Eigen::Vector3d lo = c - r, hi = c + r;
      if (o.shape.type() == Shape::Type::kMesh) {  // meshes: the box of the posed vertices
        lo = hi = s.p_WO + s.q_WO * o.shape.mesh()->vertices.front();
        for (const auto& v : o.shape.mesh()->vertices) {
          const Eigen::Vector3d v_W = s.p_WO + s.q_WO * v;
          lo = lo.cwiseMin(v_W);
          hi = hi.cwiseMax(v_W);
        }
      }
      w.static_box_lo[j] = lo;
      w.static_box_hi[j] = hi;
      w.static_index_storage[j] = j;
      w.static_tree.insert(btDbvtVolume::FromMM(ToBt(lo), ToBt(hi)), &w.static_index_storage[j]);
    } else {
      w.dynamic_objects.push_back(j);
    }
  }

  // The drone body: central box + one thin cylinder per rotor.
  const CollisionBodyParams& b = vehicle.collision_body();
  {
    BodyPart box;
    box.X_BP = Isometry::Identity();
    box.convex = MakeConvex(Shape::Box(b.body_size));
    box.fcl_shape = std::make_shared<fcl::Boxd>(b.body_size);
    box.bounding_radius = 0.5 * b.body_size.norm();
    w.drone_radius = box.bounding_radius;
    w.parts.push_back(std::move(box));
  }
  const auto& rotors = vehicle.dynamics().rotor_xy_B;
  for (int i = 0; i < kNumRotors; ++i) {
    BodyPart disc;
    disc.X_BP = Isometry::Identity();
    disc.X_BP.translation() = Eigen::Vector3d(rotors(0, i), rotors(1, i), b.propeller_z);
    disc.convex = MakeConvex(Shape::Cylinder(b.propeller_radius, b.propeller_thickness));
    disc.fcl_shape = std::make_shared<fcl::Cylinderd>(b.propeller_radius, b.propeller_thickness);
    disc.bounding_radius = std::hypot(b.propeller_radius, 0.5 * b.propeller_thickness);
    const double reach = std::hypot(std::hypot(rotors(0, i), rotors(1, i)) + b.propeller_radius,
                                    std::abs(b.propeller_z) + 0.5 * b.propeller_thickness);
    w.drone_radius = std::max(w.drone_radius, reach);
    w.parts.push_back(std::move(disc));
  }
  w.drone_centre.shape = std::make_unique<btSphereShape>(0.0);
  w.fcl_point = std::make_shared<fcl::Sphered>(1e-9);
}

CollisionWorld::~CollisionWorld() = default;

size_t CollisionWorld::num_objects() const { return impl_->objects.size(); }
const WorldObject& CollisionWorld::object(size_t i) const { return impl_->objects.at(i); }
const CollisionOptions& CollisionWorld::options() const { return impl_->options; }
double CollisionWorld::drone_bounding_radius() const { return impl_->drone_radius; }

const DynamicsParams<double>& CollisionWorld::dynamics() const { return impl_->dynamics; }

ObjectDistance CollisionWorld::Distance(size_t j, const Eigen::Vector3d& p_WB,
                                        const Eigen::Quaterniond& q_WB, double t) const {
  const Impl& w = *impl_;
  const ObstacleState o = w.objects.at(j).motion->At(t);
  ObjectDistance out;
  out.object = j;
  out.present = o.present;
  out.v_object_W = o.v_WO;
  if (!o.present) {
    out.distance = std::numeric_limits<double>::infinity();
    return out;
  }
  const PairResult r = w.BodyDistance(Pose(p_WB, q_WB), j, Pose(o.p_WO, o.q_WO));
  out.distance = r.distance;
  out.point_on_drone_W = r.on_drone;
  out.point_on_object_W = r.on_object;
  return out;
}

std::vector<ObjectDistance> CollisionWorld::Nearest(const Eigen::Vector3d& p_WB,
                                                    const Eigen::Quaterniond& q_WB, double t,
                                                    size_t k) const {
  const Impl& w = *impl_;
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::vector<ObjectDistance> best;
  if (k == 0) return best;
  // Best-first search: one queue holds Bullet tree nodes (keyed by the distance to their box)
  // and objects (keyed by a lower bound of their surface distance); an object's exact distance
  // is computed only when it reaches the front, and the search ends when the front's bound
  // exceeds the k-th exact distance found.
  struct Entry {
    double lower_bound;
    const btDbvtNode* node;  // nullptr for an object
    size_t object;
    bool operator>(const Entry& other) const {
      return lower_bound > other.lower_bound ||
             (lower_bound == other.lower_bound && object > other.object);
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  // A tree node's bound holds for every object below it; with the drone's centre inside the
  // node's box, one of them may hold the centre, however deep: no bound (searched first).
  const auto box_gap = [&](const btDbvtVolume& v) {
    const double outside = BoxGap(FromBt(v.Mins()), FromBt(v.Maxs()), p_WB);
    return outside > 0.0 ? outside - w.drone_radius : -kInfinity;
  };
  if (w.static_tree.m_root != nullptr) {
    queue.push({box_gap(w.static_tree.m_root->volume), w.static_tree.m_root, 0});
  }
  for (const size_t j : w.dynamic_objects) {
    const ObstacleState o = w.objects[j].motion->At(t);
    if (o.present) queue.push({w.BoundingGap(p_WB, j, o), nullptr, j});
  }
  const Isometry X_WB = Pose(p_WB, q_WB);
  while (!queue.empty()) {
    const Entry e = queue.top();
    if (best.size() >= k && e.lower_bound > best.back().distance) break;
    queue.pop();
    if (e.node != nullptr) {
      if (e.node->isleaf()) {
        const size_t j = *static_cast<const size_t*>(e.node->data);
        queue.push({w.StaticGap(p_WB, j), nullptr, j});
      } else {
        for (const btDbvtNode* child : e.node->childs) {
          queue.push({box_gap(child->volume), child, 0});
        }
      }
      continue;
    }
    const ObstacleState state = w.objects[e.object].motion->At(t);
    // Once k are known, an object matters only if no farther than the k-th (ties go by object
    // order): its distance is needed only when below the next double above the k-th's.
    const double upper =
        best.size() >= k ? std::nextafter(best.back().distance, kInfinity) : kInfinity;
    const PairResult r = w.BodyDistance(X_WB, e.object, Pose(state.p_WO, state.q_WO), upper);
    if (!(r.distance < upper)) continue;
    ObjectDistance d;
    d.object = e.object;
    d.distance = r.distance;
    d.point_on_drone_W = r.on_drone;
    d.point_on_object_W = r.on_object;
    d.v_object_W = state.v_WO;
    const auto pos = std::upper_bound(
        best.begin(), best.end(), d, [](const ObjectDistance& a, const ObjectDistance& b) {
          return a.distance < b.distance || (a.distance == b.distance && a.object < b.object);
        });
    best.insert(pos, d);
    if (best.size() > k) best.pop_back();
  }
  return best;
}

std::optional<RayHit> CollisionWorld::CastRay(const Eigen::Vector3d& from_W,
                                              const Eigen::Vector3d& to_W, double t) const {
  const Impl& w = *impl_;
  std::vector<size_t> candidates;
  Leaves collect(&candidates);
  btDbvt::rayTest(w.static_tree.m_root, ToBt(from_W), ToBt(to_W), collect);
  const Eigen::Vector3d d = to_W - from_W;
  const double length = d.norm();
  if (!(length > 0.0)) return std::nullopt;
  for (const size_t j : w.dynamic_objects) candidates.push_back(j);
  std::sort(candidates.begin(), candidates.end());
  btTransform from, to;
  from.setIdentity();
  to.setIdentity();
  from.setOrigin(ToBt(from_W));
  to.setOrigin(ToBt(to_W));
  std::optional<RayHit> best;
  for (const size_t j : candidates) {
    const ObstacleState o = w.objects[j].motion->At(t);
    if (!o.present) continue;
    // Skip objects whose bounding sphere the segment misses.
    const Shape& s = w.objects[j].shape;
    const Eigen::Vector3d c = o.p_WO + o.q_WO * s.bounding_centre();
    const double along = std::clamp((c - from_W).dot(d) / (length * length), 0.0, 1.0);
    if ((from_W + along * d - c).norm() > s.bounding_radius()) continue;
    RayHit hit;
    hit.object = j;
    if (s.type() == Shape::Type::kSphere) {
      // Exact: Bullet's convex casts stop up to ~1e-5 (sub-simplex) or ~2e-4 m (GJK) short of
      // a sphere's surface.
      const Eigen::Vector3d u = d / length, m = from_W - o.p_WO;
      const double b = m.dot(u), disc = b * b - (m.squaredNorm() - s.radius() * s.radius());
      if (disc < 0.0) continue;
      hit.distance = -b - std::sqrt(disc);
      if (hit.distance < 0.0 || hit.distance > length) continue;
      hit.point_W = from_W + hit.distance * u;
      hit.normal_W = (hit.point_W - o.p_WO).normalized();
    } else {
      btCollisionWorld::ClosestRayResultCallback callback(ToBt(from_W), ToBt(to_W));
      btCollisionWorld::rayTestSingle(from, to, w.rays[j].object.get(), w.rays[j].shape(),
                                      ToBt(Pose(o.p_WO, o.q_WO)), callback);
      if (!callback.hasHit()) continue;
      hit.distance = callback.m_closestHitFraction * length;
      hit.point_W = FromBt(callback.m_hitPointWorld);
      hit.normal_W = FromBt(callback.m_hitNormalWorld).normalized();
    }
    if (best && !(hit.distance < best->distance)) continue;
    best = hit;
  }
  return best;
}

namespace {

// The drone's pose at time t on the keyframed path (t within the path's span).
void DroneAt(const std::vector<DroneKeyframe>& path, double t, Eigen::Vector3d* p,
             Eigen::Quaterniond* q) {
  size_t k = 0;
  while (k + 2 < path.size() && path[k + 1].t <= t) ++k;
  const DroneKeyframe& a = path[k];
  const DroneKeyframe& b = path[k + 1];
  const double h = b.t - a.t;
  const double s = std::clamp(t - a.t, 0.0, h);
  const Eigen::Vector3d acc = (b.v_WB - a.v_WB) / h;
  *p = a.p_WB + a.v_WB * s + 0.5 * s * s * acc;
  *q = a.q_WB.slerp(s / h, b.q_WB);
}

}  // namespace

std::optional<Contact> CollisionWorld::FirstContact(const std::vector<DroneKeyframe>& path,
                                                    CollisionMode mode) const {
  const Impl& w = *impl_;
  DODGE_CHECK(path.size() >= 2, "a control step needs at least two keyframes");
  const double t0 = path.front().t, t1 = path.back().t;

  // Drone motion bounds over the step: speed of any body point <= v_max + w_max R.
  double v_max = 0.0, w_max = 0.0, a_dev = 0.0;
  Eigen::Vector3d lo = path.front().p_WB, hi = lo;
  for (size_t k = 0; k < path.size(); ++k) {
    v_max = std::max(v_max, path[k].v_WB.norm());
    lo = lo.cwiseMin(path[k].p_WB);
    hi = hi.cwiseMax(path[k].p_WB);
    if (k + 1 < path.size()) {
      const double h = path[k + 1].t - path[k].t;
      w_max = std::max(w_max, path[k].q_WB.angularDistance(path[k + 1].q_WB) / h);
      // The quadratic path leaves the chord between keyframes by at most |a| h^2 / 8.
      a_dev = std::max(a_dev, (path[k + 1].v_WB - path[k].v_WB).norm() * h / 8.0);
    }
  }
  const double drone_speed = v_max + w_max * w.drone_radius;

  auto contact_from = [](size_t j, double t, const PairResult& r) {
    Contact c;
    c.t = t;
    c.object = j;
    c.point_W = r.on_object;
    c.normal_W = r.normal;
    c.distance = r.distance;
    return c;
  };

  if (mode != CollisionMode::kSwept) {
    // Discrete checks at the end of the step only.
    const DroneKeyframe& end = path.back();
    std::optional<Contact> first;
    for (size_t j = 0; j < w.objects.size(); ++j) {
      const ObstacleState o = w.objects[j].motion->At(t1);
      if (!o.present) continue;
      const Isometry X_WO = Pose(o.p_WO, o.q_WO);
      PairResult r;
      if (mode == CollisionMode::kPoint) {
        // The centre can only be inside the object if it is inside its bounding sphere.
        const Eigen::Vector3d c_W = o.p_WO + o.q_WO * w.objects[j].shape.bounding_centre();
        if ((c_W - end.p_WB).norm() > w.objects[j].shape.bounding_radius()) continue;
        r = w.PairDistance(w.drone_centre, w.fcl_point, Pose(end.p_WB, end.q_WB), j, X_WO);
      } else {
        if (w.BoundingGap(end.p_WB, j, o) > 0.0) continue;
        r = w.BodyDistance(Pose(end.p_WB, end.q_WB), j, X_WO);
      }
      if (r.distance <= 0.0) {
        first = contact_from(j, t1, r);
        break;  // object order decides among simultaneous contacts
      }
    }
    return first;
  }

  // Broad phase: the drone's swept box against static objects (Bullet's tree) and each moving
  // object's swept box over the step.
  const Eigen::Vector3d margin = Eigen::Vector3d::Constant(w.drone_radius + a_dev);
  const Eigen::Vector3d box_lo = lo - margin, box_hi = hi + margin;
  std::vector<size_t> candidates;
  Leaves collect(&candidates);
  w.static_tree.collideTV(w.static_tree.m_root, btDbvtVolume::FromMM(ToBt(box_lo), ToBt(box_hi)),
                          collect);
  const double span = t1 - t0;
  for (const size_t j : w.dynamic_objects) {
    const Motion& m = *w.objects[j].motion;
    const Shape& s = w.objects[j].shape;
    const ObstacleState a = m.At(t0), b = m.At(t1);
    // Every position in the step lies within v span / 2 of the chord's box (two-ball lens);
    // with a jump inside the step, fall back to the pessimistic v span around both ends.
    const double v = m.MaxSpeed(t0, t1);
    const bool jumps = !m.Jumps(t0, t1).empty();
    const double reach = s.max_extent_from_origin() + v * span * (jumps ? 1.0 : 0.5);
    const Eigen::Vector3d o_lo = a.p_WO.cwiseMin(b.p_WO).array() - reach;
    const Eigen::Vector3d o_hi = a.p_WO.cwiseMax(b.p_WO).array() + reach;
    if (jumps) {
      // A teleport can land anywhere: test it exactly in the narrow phase.
      candidates.push_back(j);
      continue;
    }
    if ((o_lo.array() <= box_hi.array()).all() && (box_lo.array() <= o_hi.array()).all()) {
      candidates.push_back(j);
    }
  }
  std::sort(candidates.begin(), candidates.end());

  std::optional<Contact> first;
  for (const size_t j : candidates) {
    const Motion& m = *w.objects[j].motion;
    const Shape& s = w.objects[j].shape;
    const double obstacle_speed =
        m.MaxSpeed(t0, t1) + m.MaxAngularSpeed(t0, t1) * s.max_extent_from_origin();
    const double closing = drone_speed + obstacle_speed;
    // Split the step at the obstacle's jumps; conservative advancement on each piece.
    std::vector<double> cuts = m.Jumps(t0, t1);
    cuts.insert(cuts.begin(), t0);
    cuts.push_back(t1);
    const double horizon = first ? first->t : t1;
    for (size_t piece = 0; piece + 1 < cuts.size(); ++piece) {
      double t = cuts[piece];
      const double end = std::min(cuts[piece + 1], horizon);
      if (t > end) break;
      if (!m.At(t).present) continue;  // presence is constant between jumps
      // Each pass advances t by at least tolerance / (2 closing), so the loop ends.
      while (true) {
        Eigen::Vector3d p;
        Eigen::Quaterniond q;
        DroneAt(path, t, &p, &q);
        const ObstacleState o = m.At(t);
        double gap = w.BoundingGap(p, j, o);
        PairResult r;
        if (gap < 4.0 * w.options.contact_tolerance + 0.05) {
          r = w.BodyDistance(Pose(p, q), j, Pose(o.p_WO, o.q_WO));
          gap = r.distance;
          if (gap <= w.options.contact_tolerance) {
            if (!first || t < first->t || (t == first->t && j < first->object)) {
              first = contact_from(j, t, r);
            }
            break;
          }
        }
        if (closing <= 0.0) break;
        // Advance by the time it takes the surfaces to close the gap at the bounding speed,
        // less the tolerance so that a contact is caught within it.
        t += std::max(gap - 0.5 * w.options.contact_tolerance, 0.5 * w.options.contact_tolerance) /
             closing;
        if (t > end) break;
      }
    }
  }
  return first;
}

}  // namespace dodge
