// make_environments: builds the four built-in environments (warehouse, street, forest,
// wasteland) procedurally from fixed seeds and writes them as GLB files (one node per object)
// plus a top-down picture of each (PNG). The committed files in assets/environments/ are its
// output:   build/bin/make_environments assets/environments
//
// Every environment holds DodgeDrone's course (x from -5 to 65 m, y from -10 to 10 m, z from 0
// to 10 m) with a clear start area around (0, 0, 1) and a clear goal area around x = 60. The
// parts of one node never overlap each other, so that "inside" is well defined by ray parity.
#include <LinearMath/btConvexHullComputer.h>
#include <btBulletCollisionCommon.h>
#include <zlib.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "dodge/evaluation/random.h"
#include "dodge/physics/mesh_loading.h"

namespace {

using dodge::MeshNode;
using dodge::Rng;
using dodge::TriangleMesh;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// Start and goal areas kept clear of everything but the ground.
bool InClearArea(double x, double y, double margin) {
  return (std::abs(x) < 3.0 + margin && std::abs(y) < 3.0 + margin) ||
         (x > 57.0 - margin && x < 63.0 + margin && std::abs(y) < 3.0 + margin);
}

struct Category {
  const char* name;
  unsigned char rgb[3];
};

class Builder {
 public:
  // Starts a new node of a category (used for the picture's colours).
  TriangleMesh* Node(const std::string& name, int category) {
    nodes_.push_back({name, std::make_shared<TriangleMesh>()});
    categories_.push_back(category);
    return const_cast<TriangleMesh*>(nodes_.back().mesh.get());
  }
  void Line(const Vector3d& a, const Vector3d& b, int category) {
    lines_.push_back({a, b, category});
  }
  const std::vector<MeshNode>& nodes() const { return nodes_; }
  const std::vector<int>& categories() const { return categories_; }
  struct ThinLine {
    Vector3d a, b;
    int category;
  };
  const std::vector<ThinLine>& lines() const { return lines_; }

 private:
  std::vector<MeshNode> nodes_;
  std::vector<int> categories_;
  std::vector<ThinLine> lines_;
};

int AddVertex(TriangleMesh* m, const Vector3d& v) {
  m->vertices.push_back(v);
  return static_cast<int>(m->vertices.size()) - 1;
}

// A box with full extents `size`, rotated by `R` about its centre.
void Box(TriangleMesh* m, const Vector3d& centre, const Vector3d& size,
         const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
  const int base = static_cast<int>(m->vertices.size());
  for (int k = 0; k < 8; ++k) {
    const Vector3d corner((k & 1 ? 0.5 : -0.5) * size.x(), (k & 2 ? 0.5 : -0.5) * size.y(),
                          (k & 4 ? 0.5 : -0.5) * size.z());
    AddVertex(m, centre + R * corner);
  }
  const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                           {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& f : faces) {
    m->triangles.push_back({base + f[0], base + f[1], base + f[2]});
    m->triangles.push_back({base + f[0], base + f[2], base + f[3]});
  }
}

Eigen::Matrix3d Yaw(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix(); }

// A closed frustum from `a` (radius ra) to `b` (radius rb); rb = 0 makes a cone.
void Frustum(TriangleMesh* m, const Vector3d& a, const Vector3d& b, double ra, double rb,
             int segments) {
  const Vector3d axis = (b - a).normalized();
  Vector3d u = axis.unitOrthogonal();
  Vector3d v = axis.cross(u);
  const int base = static_cast<int>(m->vertices.size());
  for (int i = 0; i < segments; ++i) {
    const double t = 2.0 * kPi * i / segments;
    const Vector3d dir = std::cos(t) * u + std::sin(t) * v;
    AddVertex(m, a + ra * dir);
    AddVertex(m, b + rb * dir);
  }
  const int ca = AddVertex(m, a), cb = AddVertex(m, b);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int a0 = base + 2 * i, b0 = a0 + 1, a1 = base + 2 * j, b1 = a1 + 1;
    m->triangles.push_back({a0, a1, b1});
    m->triangles.push_back({a0, b1, b0});
    m->triangles.push_back({ca, a1, a0});
    m->triangles.push_back({cb, b0, b1});
  }
}

void Cylinder(TriangleMesh* m, const Vector3d& a, const Vector3d& b, double r, int segments) {
  Frustum(m, a, b, r, r, segments);
}

// A closed ellipsoid (latitude-longitude mesh).
void Ellipsoid(TriangleMesh* m, const Vector3d& c, const Vector3d& radii, int rings, int segments) {
  const int top = AddVertex(m, c + Vector3d(0, 0, radii.z()));
  const int base = static_cast<int>(m->vertices.size());
  for (int i = 1; i < rings; ++i) {
    const double phi = kPi * i / rings;
    for (int j = 0; j < segments; ++j) {
      const double th = 2.0 * kPi * j / segments;
      AddVertex(m,
                c + Vector3d(radii.x() * std::sin(phi) * std::cos(th),
                             radii.y() * std::sin(phi) * std::sin(th), radii.z() * std::cos(phi)));
    }
  }
  const int bottom = AddVertex(m, c - Vector3d(0, 0, radii.z()));
  auto at = [&](int ring, int seg) { return base + (ring - 1) * segments + (seg % segments); };
  for (int j = 0; j < segments; ++j) {
    m->triangles.push_back({top, at(1, j), at(1, j + 1)});
    m->triangles.push_back({bottom, at(rings - 1, j + 1), at(rings - 1, j)});
    for (int i = 1; i + 1 < rings; ++i) {
      m->triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m->triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
}

// The convex hull of `points` (Bullet's hull computer).
void Hull(TriangleMesh* m, const std::vector<Vector3d>& points) {
  std::vector<double> coords;
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * static_cast<int>(sizeof(double)), static_cast<int>(points.size()),
               0, 0);
  const int base = static_cast<int>(m->vertices.size());
  for (int i = 0; i < hull.vertices.size(); ++i) {
    const btVector3& v = hull.vertices[i];
    AddVertex(m, Vector3d(v.x(), v.y(), v.z()));
  }
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* start = &hull.edges[hull.faces[f]];
    std::vector<int> loop;
    const btConvexHullComputer::Edge* e = start;
    do {
      loop.push_back(base + e->getSourceVertex());
      e = e->getNextEdgeOfFace();
    } while (e != start);
    for (size_t k = 1; k + 1 < loop.size(); ++k)
      m->triangles.push_back({loop[0], loop[k], loop[k + 1]});
  }
}

// A closed slab: the surface z = height(x, y) on a grid, vertical sides, a flat bottom.
void HeightSlab(TriangleMesh* m, double x0, double x1, double y0, double y1, double step,
                double bottom, const std::function<double(double, double)>& height) {
  const int nx = static_cast<int>(std::round((x1 - x0) / step)),
            ny = static_cast<int>(std::round((y1 - y0) / step));
  const int base = static_cast<int>(m->vertices.size());
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + i * step, y = y0 + j * step;
      AddVertex(m, Vector3d(x, y, height(x, y)));
    }
  const int under = static_cast<int>(m->vertices.size());
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) AddVertex(m, Vector3d(x0 + i * step, y0 + j * step, bottom));
  auto top = [&](int i, int j) { return base + j * (nx + 1) + i; };
  auto low = [&](int i, int j) { return under + j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      m->triangles.push_back({top(i, j), top(i + 1, j), top(i + 1, j + 1)});
      m->triangles.push_back({top(i, j), top(i + 1, j + 1), top(i, j + 1)});
    }
  // Bottom as two big triangles (the grid's corner vertices), sides as strips.
  m->triangles.push_back({low(0, 0), low(nx, ny), low(nx, 0)});
  m->triangles.push_back({low(0, 0), low(0, ny), low(nx, ny)});
  for (int i = 0; i < nx; ++i) {
    m->triangles.push_back({top(i, 0), low(i, 0), low(i + 1, 0)});
    m->triangles.push_back({top(i, 0), low(i + 1, 0), top(i + 1, 0)});
    m->triangles.push_back({top(i, ny), top(i + 1, ny), low(i + 1, ny)});
    m->triangles.push_back({top(i, ny), low(i + 1, ny), low(i, ny)});
  }
  for (int j = 0; j < ny; ++j) {
    m->triangles.push_back({top(0, j), top(0, j + 1), low(0, j + 1)});
    m->triangles.push_back({top(0, j), low(0, j + 1), low(0, j)});
    m->triangles.push_back({top(nx, j), low(nx, j), low(nx, j + 1)});
    m->triangles.push_back({top(nx, j), low(nx, j + 1), top(nx, j + 1)});
  }
}

std::string Name(const char* prefix, int k) {
  return std::string(prefix) + "_" + std::to_string(k);
}

// ---------------------------------------------------------------------------------------------

enum WarehouseCat { kFloor, kWall, kColumn, kShelf, kPallet, kLamp };
const std::vector<Category> kWarehouseCats = {{"floor", {200, 200, 196}}, {"wall", {120, 120, 130}},
                                              {"column", {90, 90, 100}},  {"shelf", {214, 120, 40}},
                                              {"pallet", {170, 130, 80}}, {"lamp", {250, 220, 60}}};

void Warehouse(Builder* b) {
  Rng rng(101);
  Box(b->Node("floor", kFloor), Vector3d(30, 0, -0.1), Vector3d(76, 24, 0.2));
  Box(b->Node("wall_west", kWall), Vector3d(-8.15, 0, 6), Vector3d(0.3, 24, 12));
  Box(b->Node("wall_east", kWall), Vector3d(68.15, 0, 6), Vector3d(0.3, 24, 12));
  Box(b->Node("wall_north", kWall), Vector3d(30, 12.15, 6), Vector3d(76.6, 0.3, 12));
  Box(b->Node("wall_south", kWall), Vector3d(30, -12.15, 6), Vector3d(76.6, 0.3, 12));
  Box(b->Node("ceiling", kWall), Vector3d(30, 0, 12.15), Vector3d(76.6, 24.6, 0.3));
  int k = 0;
  for (double x = 8; x <= 56; x += 12)
    for (double y : {-5.0, 5.0})
      Box(b->Node(Name("column", ++k), kColumn), Vector3d(x, y, 6), Vector3d(0.5, 0.5, 12));
  // Shelf racks across the course with aisles between them, and long racks along the walls.
  struct Rack {
    double x, y0, y1, height;
  };
  const std::vector<Rack> racks = {{14, -10, -2.5, 5.5}, {14, 2.5, 10, 5.5}, {24, -6, 6, 3.2},
                                   {34, -10, -1.0, 6.5}, {34, 3.0, 10, 6.5}, {46, -10, 4.0, 4.0},
                                   {52, -3, 10, 7.5}};
  k = 0;
  auto rack = [&](double x0, double x1, double y0, double y1, double height) {
    TriangleMesh* m = b->Node(Name("shelf", ++k), kShelf);
    const bool across = (y1 - y0) > (x1 - x0);
    const double length = across ? y1 - y0 : x1 - x0;
    const double depth = across ? x1 - x0 : y1 - y0;
    const int bays = std::max(1, static_cast<int>(std::round(length / 2.7)));
    const double boards = std::floor(height / 1.4);
    const Vector3d c((x0 + x1) / 2, (y0 + y1) / 2, 0);
    for (int u = 0; u <= bays; ++u) {  // uprights, between the boards
      const double s = -length / 2 + length * u / bays;
      const Vector3d pos = across ? Vector3d(c.x(), c.y() + s, 0) : Vector3d(c.x() + s, c.y(), 0);
      const Vector3d size = across ? Vector3d(depth, 0.1, height) : Vector3d(0.1, depth, height);
      Box(m, pos + Vector3d(0, 0, height / 2), size);
    }
    for (int level = 1; level <= boards; ++level) {
      for (int u = 0; u < bays; ++u) {
        const double s = -length / 2 + length * (u + 0.5) / bays, span = length / bays - 0.1;
        const Vector3d pos = across ? Vector3d(c.x(), c.y() + s, level * 1.4 - 0.05)
                                    : Vector3d(c.x() + s, c.y(), level * 1.4 - 0.05);
        Box(m, pos, across ? Vector3d(depth, span, 0.06) : Vector3d(span, depth, 0.06));
      }
    }
  };
  for (const Rack& r : racks) rack(r.x - 0.6, r.x + 0.6, r.y0, r.y1, r.height);
  rack(4, 56, 10.2, 11.4, 8.0);
  rack(4, 56, -11.4, -10.2, 8.0);
  // Pallets with stacked boxes in the aisles.
  k = 0;
  for (int n = 0; n < 26; ++n) {
    const double x = rng.Uniform(3, 58), y = rng.Uniform(-9, 9);
    bool near_rack = false;
    for (const Rack& r : racks)
      near_rack = near_rack || (std::abs(x - r.x) < 1.6 && y > r.y0 - 1.0 && y < r.y1 + 1.0);
    for (double cx = 8; cx <= 56; cx += 12)
      for (double cy : {-5.0, 5.0})
        near_rack = near_rack || (std::abs(x - cx) < 1.2 && std::abs(y - cy) < 1.2);
    if (near_rack || InClearArea(x, y, 1.0)) continue;
    TriangleMesh* m = b->Node(Name("pallet", ++k), kPallet);
    const double yaw = rng.Uniform(0, kPi);
    Box(m, Vector3d(x, y, 0.075), Vector3d(1.2, 1.0, 0.15), Yaw(yaw));
    double z = 0.15;
    const int stack = static_cast<int>(rng.Below(4));
    for (int s = 0; s < stack; ++s) {
      const double side = rng.Uniform(0.4, 0.8);
      Box(m, Vector3d(x, y, z + side / 2),
          Vector3d(std::min(1.1, side * 1.4), std::min(0.9, side), side), Yaw(yaw));
      z += side;
    }
  }
  // Hanging lamps: a cord from the ceiling and a conical shade, over the course.
  k = 0;
  for (double x = 6; x <= 58; x += 8)
    for (double y : {-3.0, 3.0}) {
      if (InClearArea(x, y, 0.0)) continue;
      const double low = rng.Uniform(7.0, 8.5);
      TriangleMesh* m = b->Node(Name("lamp", ++k), kLamp);
      Cylinder(m, Vector3d(x, y, low + 0.35), Vector3d(x, y, 12.0), 0.015, 6);
      Frustum(m, Vector3d(x, y, low), Vector3d(x, y, low + 0.35), 0.35, 0.08, 16);
      b->Line(Vector3d(x, y, low + 0.35), Vector3d(x, y, 12.0), kLamp);
    }
}

// ---------------------------------------------------------------------------------------------

enum StreetCat { kRoad, kBuilding, kPost, kSign, kCar, kTree, kCable };
const std::vector<Category> kStreetCats = {{"road", {90, 90, 95}}, {"building", {185, 160, 140}},
                                           {"post", {60, 60, 70}}, {"sign", {30, 110, 200}},
                                           {"car", {200, 40, 40}}, {"tree", {50, 140, 60}},
                                           {"cable", {20, 20, 20}}};

void Street(Builder* b) {
  Rng rng(202);
  TriangleMesh* road = b->Node("road", kRoad);
  Box(road, Vector3d(30, 0, -0.1), Vector3d(76, 14, 0.2));
  Box(b->Node("sidewalk_north", kRoad), Vector3d(30, 9.5, -0.025), Vector3d(76, 5, 0.35));
  Box(b->Node("sidewalk_south", kRoad), Vector3d(30, -9.5, -0.025), Vector3d(76, 5, 0.35));
  // Facades on both sides, with side streets, and balconies over the pavement.
  int k = 0, balcony = 0;
  for (int side : {-1, 1}) {
    double x = -8;
    while (x < 68) {
      const double width = rng.Uniform(6, 14);
      const double height = rng.Uniform(9, 22);
      if (rng.Uniform01() < 0.15 && x > 5 && x < 55) {  // a side street
        x += rng.Uniform(5, 8);
        continue;
      }
      const double w = std::min(width, 68 - x);
      Box(b->Node(Name("building", ++k), kBuilding), Vector3d(x + w / 2, side * 16, height / 2),
          Vector3d(w - 0.3, 11, height));
      for (double z = 3.5; z < std::min(height - 1, 10.0); z += 3.2) {
        if (rng.Uniform01() < 0.45) {
          const double bw = rng.Uniform(1.5, 3.0),
                       bx = x + rng.Uniform(bw / 2 + 0.3, std::max(bw / 2 + 0.4, w - bw / 2 - 0.3));
          Box(b->Node(Name("balcony", ++balcony), kBuilding), Vector3d(bx, side * 9.95, z),
              Vector3d(bw, 1.1, 0.25));
        }
      }
      x += width;
    }
  }
  // Lamp posts leaning over the road, and signs.
  k = 0;
  for (double x = 4; x <= 64; x += 10)
    for (int side : {-1, 1}) {
      const double px = x + (side > 0 ? 5 : 0);
      if (InClearArea(px, side * 7.6, 0.0)) continue;
      TriangleMesh* m = b->Node(Name("lamp_post", ++k), kPost);
      Cylinder(m, Vector3d(px, side * 7.6, 0), Vector3d(px, side * 7.6, 6.5), 0.09, 10);
      Box(m, Vector3d(px, side * (7.6 - 0.95), 6.4), Vector3d(0.1, 1.7, 0.08));
      Box(m, Vector3d(px, side * 5.6, 6.3), Vector3d(0.5, 0.3, 0.15));
      b->Line(Vector3d(px, side * 7.6, 6.4), Vector3d(px, side * 5.6, 6.4), kPost);
    }
  k = 0;
  for (int n = 0; n < 8; ++n) {
    const int side = rng.Uniform01() < 0.5 ? -1 : 1;
    const double x = rng.Uniform(6, 56), y = side * 7.2;
    TriangleMesh* m = b->Node(Name("sign", ++k), kSign);
    const double h = rng.Uniform(2.2, 3.2);
    Cylinder(m, Vector3d(x, y, 0), Vector3d(x, y, h - 0.35), 0.04, 8);
    Box(m, Vector3d(x, y, h), Vector3d(0.05, 0.7, 0.7));
  }
  // Parked cars along both kerbs.
  k = 0;
  for (int side : {-1, 1}) {
    double x = 5 + rng.Uniform(0, 3);
    while (x < 56) {
      if (rng.Uniform01() < 0.7) {
        TriangleMesh* m = b->Node(Name("car", ++k), kCar);
        const double y = side * 5.9;
        Box(m, Vector3d(x, y, 0.7), Vector3d(4.3, 1.8, 0.8));
        Box(m, Vector3d(x - 0.2, y, 1.4), Vector3d(2.3, 1.6, 0.6));
      }
      x += rng.Uniform(5.0, 7.5);
    }
  }
  // Street trees on the pavements.
  k = 0;
  for (double x = 9; x <= 57; x += 12)
    for (int side : {-1, 1}) {
      const double px = x + side * 2 + rng.Uniform(-1, 1);
      TriangleMesh* m = b->Node(Name("tree", ++k), kTree);
      const double trunk = rng.Uniform(2.8, 3.6), r = rng.Uniform(1.4, 2.2);
      Cylinder(m, Vector3d(px, side * 8.6, 0), Vector3d(px, side * 8.6, trunk),
               rng.Uniform(0.12, 0.2), 10);
      Ellipsoid(m, Vector3d(px, side * 8.6, trunk + r * 0.9), Vector3d(r, r, r * 0.9), 8, 14);
    }
  // Overhead cables across the street, sagging, in short straight pieces.
  k = 0;
  for (double x = 7; x <= 56; x += rng.Uniform(6, 11)) {
    TriangleMesh* m = b->Node(Name("cable", ++k), kCable);
    const double z_end = rng.Uniform(7.0, 8.5), sag = rng.Uniform(0.6, 1.4),
                 skew = rng.Uniform(-2, 2);
    const int pieces = 10;
    Vector3d prev = Vector3d::Zero();
    for (int p = 0; p <= pieces; ++p) {
      const double u = static_cast<double>(p) / pieces;
      const double y = -10.5 + 21.0 * u;
      const Vector3d q(x + skew * (u - 0.5), y, z_end - sag * 4 * u * (1 - u));
      if (p > 0) {
        // Consecutive pieces share only their end discs' centres: shortened so they do not overlap.
        const Vector3d d = (q - prev).normalized() * 0.012;
        Cylinder(m, prev + d, q - d, 0.012, 6);
        b->Line(prev, q, kCable);
      }
      prev = q;
    }
  }
}

// ---------------------------------------------------------------------------------------------

enum ForestCat { kGround, kTrunk, kCrown, kLog };
const std::vector<Category> kForestCats = {{"ground", {120, 100, 60}},
                                           {"trunk", {90, 60, 30}},
                                           {"crown", {40, 120, 50}},
                                           {"log", {140, 90, 50}}};

double ForestHeight(double x, double y) {
  const double h = 0.35 * (1 + std::sin(0.21 * x + 0.4) * std::cos(0.33 * y)) +
                   0.25 * (1 + std::sin(0.57 * x + 1.3 * std::cos(0.2 * y))) +
                   0.1 * std::sin(1.7 * x + 2.1 * y);
  const double flat =
      std::clamp((std::min(std::hypot(x, y), std::hypot(x - 60, y)) - 3.0) / 5.0, 0.0, 1.0);
  return std::max(0.0, h * flat);
}

void Forest(Builder* b) {
  Rng rng(303);
  HeightSlab(b->Node("ground", kGround), -8, 68, -12, 12, 1.0, -1.0, ForestHeight);
  // Trees by dart throwing with a minimum spacing (trunk radius dependent).
  struct Tree {
    double x, y, r;
  };
  std::vector<Tree> trees;
  for (int attempt = 0; attempt < 4000 && trees.size() < 110; ++attempt) {
    const double x = rng.Uniform(-7, 67), y = rng.Uniform(-11.5, 11.5);
    const double r = rng.Uniform(0.1, 0.4);
    if (InClearArea(x, y, 3.2)) continue;  // crowns reach up to 3 m from the trunk
    bool ok = true;
    for (const Tree& t : trees) ok = ok && std::hypot(t.x - x, t.y - y) > 2.6 + 3 * (t.r + r);
    if (ok) trees.push_back({x, y, r});
  }
  int k = 0;
  for (const Tree& t : trees) {
    TriangleMesh* m = b->Node(Name("tree", ++k), kCrown);
    const double ground = ForestHeight(t.x, t.y) - 0.2;
    const bool conifer = rng.Uniform01() < 0.55;
    const double height = rng.Uniform(7, 15) * (0.7 + t.r);
    const double crown_base = conifer ? rng.Uniform(1.5, 4.0) : rng.Uniform(3.0, 6.0);
    const double crown_r = conifer ? rng.Uniform(1.0, 2.2) : rng.Uniform(1.6, 3.0);
    Frustum(m, Vector3d(t.x, t.y, ground), Vector3d(t.x, t.y, crown_base), t.r, t.r * 0.8, 12);
    if (conifer) {
      Frustum(m, Vector3d(t.x, t.y, crown_base), Vector3d(t.x, t.y, height), crown_r, 0.0, 14);
    } else {
      const double rz = std::max(1.5, (height - crown_base) / 2);
      Ellipsoid(m, Vector3d(t.x, t.y, crown_base + rz),
                Vector3d(crown_r, crown_r * rng.Uniform(0.8, 1.1), rz), 8, 14);
    }
  }
  // Fallen logs lying on the ground.
  k = 0;
  for (int attempt = 0; attempt < 200 && k < 14; ++attempt) {
    const double x = rng.Uniform(3, 57), y = rng.Uniform(-9, 9), yaw = rng.Uniform(0, kPi);
    const double len = rng.Uniform(3, 7), r = rng.Uniform(0.2, 0.45);
    const Vector3d d(std::cos(yaw) * len / 2, std::sin(yaw) * len / 2, 0);
    const Vector3d a = Vector3d(x, y, 0) - d, c = Vector3d(x, y, 0) + d;
    if (InClearArea(a.x(), a.y(), 1.0) || InClearArea(c.x(), c.y(), 1.0) || InClearArea(x, y, 1.0))
      continue;
    bool clear = true;
    for (const Tree& t : trees) {
      const Vector3d p(t.x, t.y, 0);
      const double u = std::clamp((p - a).dot(c - a) / (c - a).squaredNorm(), 0.0, 1.0);
      clear = clear && (a + u * (c - a) - p).norm() > r + t.r + 0.3;
    }
    if (!clear) continue;
    const double za = ForestHeight(a.x(), a.y()) + r * 0.7,
                 zc = ForestHeight(c.x(), c.y()) + r * 0.7;
    Cylinder(b->Node(Name("log", ++k), kLog), Vector3d(a.x(), a.y(), za),
             Vector3d(c.x(), c.y(), zc), r, 12);
  }
}

// ---------------------------------------------------------------------------------------------

enum WasteCat { kTerrain, kRock, kRuin, kDebris };
const std::vector<Category> kWasteCats = {{"terrain", {176, 150, 110}},
                                          {"rock", {110, 105, 100}},
                                          {"ruin", {160, 80, 60}},
                                          {"debris", {70, 70, 60}}};

double WasteHeight(double x, double y) {
  const double h = 0.9 * (1 + std::sin(0.13 * x + 0.7) * std::cos(0.27 * y + 0.3)) +
                   0.45 * (1 + std::sin(0.41 * x - 0.9 * y)) +
                   0.2 * std::sin(1.3 * x) * std::cos(1.1 * y);
  const double flat =
      std::clamp((std::min(std::hypot(x, y), std::hypot(x - 60, y)) - 3.0) / 6.0, 0.0, 1.0);
  return std::max(0.0, h * flat);
}

void Wasteland(Builder* b) {
  Rng rng(404);
  HeightSlab(b->Node("terrain", kTerrain), -8, 68, -12, 12, 1.0, -1.0, WasteHeight);
  int k = 0;
  std::vector<Eigen::Vector3d> placed;  // (x, y, radius) of rocks and ruins
  auto free_at = [&](double x, double y, double r) {
    if (InClearArea(x, y, r)) return false;
    for (const auto& p : placed)
      if (std::hypot(p.x() - x, p.y() - y) < p.z() + r + 0.8) return false;
    return true;
  };
  // Ruins: broken walls with jagged tops and window gaps, some L-shaped.
  for (int attempt = 0; attempt < 200 && k < 8; ++attempt) {
    const double x = rng.Uniform(6, 54), y = rng.Uniform(-8, 8), len = rng.Uniform(4, 9);
    if (!free_at(x, y, len / 2 + 0.5)) continue;
    placed.emplace_back(x, y, len / 2 + 0.5);
    TriangleMesh* m = b->Node(Name("ruin", ++k), kRuin);
    const double yaw = rng.Uniform(0, kPi);
    const Eigen::Matrix3d R = Yaw(yaw);
    const Vector3d along = R * Vector3d::UnitX();
    const int pieces = static_cast<int>(std::round(len / 0.8));
    const double base = WasteHeight(x, y) - 0.4;
    const double window_lo = rng.Uniform(1.0, 1.8);
    for (int p = 0; p < pieces; ++p) {
      const double s = -len / 2 + (p + 0.5) * len / pieces;
      const double top = base + rng.Uniform(1.5, 5.5);
      const Vector3d c = Vector3d(x, y, 0) + s * along;
      const bool window = (p % 3 == 1) && top - base > window_lo + 1.6;
      if (window) {
        Box(m, Vector3d(c.x(), c.y(), (base + window_lo + base) / 2),
            Vector3d(len / pieces - 0.02, 0.45, window_lo), R);
        Box(m, Vector3d(c.x(), c.y(), (window_lo + 1.2 + base + top) / 2),
            Vector3d(len / pieces - 0.02, 0.45, top - base - window_lo - 1.2), R);
      } else {
        Box(m, Vector3d(c.x(), c.y(), (base + top) / 2),
            Vector3d(len / pieces - 0.02, 0.45, top - base), R);
      }
    }
  }
  // Rocks: convex hulls of random points in a squashed ellipsoid, half buried.
  int r_k = 0;
  for (int attempt = 0; attempt < 600 && r_k < 45; ++attempt) {
    const double x = rng.Uniform(-6, 66), y = rng.Uniform(-11, 11), size = rng.Uniform(0.4, 2.6);
    if (!free_at(x, y, size)) continue;
    placed.emplace_back(x, y, size);
    std::vector<Vector3d> pts;
    const Vector3d radii(size, size * rng.Uniform(0.6, 1.0), size * rng.Uniform(0.5, 0.9));
    for (int n = 0; n < 24; ++n) {
      Vector3d d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
      if (d.norm() > 1 || d.norm() < 1e-3) {
        --n;
        continue;
      }
      d = d.normalized() * rng.Uniform(0.7, 1.0);
      pts.push_back(Vector3d(x, y, WasteHeight(x, y) - 0.2 * radii.z()) +
                    Yaw(rng.Uniform(0, kPi)) * d.cwiseProduct(radii));
    }
    Hull(b->Node(Name("rock", ++r_k), kRock), pts);
  }
  // Debris: tilted slabs, crates and leaning beams.
  int d_k = 0;
  for (int attempt = 0; attempt < 600 && d_k < 60; ++attempt) {
    const double x = rng.Uniform(2, 58), y = rng.Uniform(-9.5, 9.5);
    const bool beam = rng.Uniform01() < 0.25;
    const double size = beam ? rng.Uniform(3, 6) : rng.Uniform(0.3, 1.2);
    if (!free_at(x, y, beam ? 0.6 : size / 2)) continue;
    placed.emplace_back(x, y, beam ? 0.6 : size / 2);
    const Eigen::Matrix3d R =
        Yaw(rng.Uniform(0, 2 * kPi)) *
        Eigen::AngleAxisd(beam ? rng.Uniform(0.35, 0.9) : rng.Uniform(-0.3, 0.3), Vector3d::UnitY())
            .toRotationMatrix();
    const Vector3d extent =
        beam ? Vector3d(size, 0.25, 0.25)
             : Vector3d(size, size * rng.Uniform(0.5, 1), size * rng.Uniform(0.2, 0.8));
    const Vector3d half_axis = R * Vector3d(extent.x() / 2, 0, 0);
    // A beam leans with its lower end in the ground.
    const double z = WasteHeight(x, y) + (beam ? std::abs(half_axis.z()) - 0.1 : extent.z() * 0.2);
    Box(b->Node(Name(beam ? "beam" : "debris", ++d_k), kDebris), Vector3d(x, y, z), extent, R);
  }
}

// ---------------------------------------------------------------------------------------------
// The top-down picture: each pixel shows the highest surface above it, coloured by category
// and shaded by height; thin parts (cables, cords) are drawn as lines; the course outline, the
// start and the goal on top.

void WritePng(const std::string& file, int w, int h, const std::vector<unsigned char>& rgb) {
  std::vector<unsigned char> raw;
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);
    raw.insert(raw.end(), rgb.begin() + 3L * w * y, rgb.begin() + 3L * w * (y + 1));
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> z(size);
  compress2(z.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 9);
  z.resize(size);
  std::ofstream out(file, std::ios::binary);
  auto u32 = [&](uint32_t v, std::vector<unsigned char>* to) {
    for (int s = 24; s >= 0; s -= 8) to->push_back(static_cast<unsigned char>(v >> s));
  };
  auto chunk = [&](const char* type, const std::vector<unsigned char>& data) {
    std::vector<unsigned char> c(type, type + 4);
    c.insert(c.end(), data.begin(), data.end());
    std::vector<unsigned char> len;
    u32(static_cast<uint32_t>(data.size()), &len);
    out.write(reinterpret_cast<const char*>(len.data()), 4);
    out.write(reinterpret_cast<const char*>(c.data()), static_cast<long>(c.size()));
    std::vector<unsigned char> crc;
    u32(static_cast<uint32_t>(crc32(0, c.data(), static_cast<uInt>(c.size()))), &crc);
    out.write(reinterpret_cast<const char*>(crc.data()), 4);
  };
  out.write("\x89PNG\r\n\x1a\n", 8);
  std::vector<unsigned char> ihdr;
  u32(static_cast<uint32_t>(w), &ihdr);
  u32(static_cast<uint32_t>(h), &ihdr);
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});
  chunk("IHDR", ihdr);
  chunk("IDAT", z);
  chunk("IEND", {});
}

void TopView(const Builder& b, const std::vector<Category>& cats, const std::string& file) {
  const double x0 = -8, x1 = 68, y0 = -14, y1 = 14, px = 0.08;
  const int w = static_cast<int>((x1 - x0) / px), h = static_cast<int>((y1 - y0) / px);
  std::vector<double> top(static_cast<size_t>(w * h), -1e9);
  std::vector<int> cat(static_cast<size_t>(w * h), -1);
  const auto& nodes = b.nodes();
  for (size_t n = 0; n < nodes.size(); ++n) {
    if (nodes[n].name == "ceiling") continue;  // the warehouse roof would hide everything
    const TriangleMesh& m = *nodes[n].mesh;
    for (const auto& t : m.triangles) {
      const Vector3d& A = m.vertices[static_cast<size_t>(t[0])];
      const Vector3d& B = m.vertices[static_cast<size_t>(t[1])];
      const Vector3d& C = m.vertices[static_cast<size_t>(t[2])];
      const double area = (B.x() - A.x()) * (C.y() - A.y()) - (B.y() - A.y()) * (C.x() - A.x());
      if (std::abs(area) < 1e-12) continue;
      const int ia = std::max(0, static_cast<int>((std::min({A.x(), B.x(), C.x()}) - x0) / px));
      const int ib =
          std::min(w - 1, static_cast<int>((std::max({A.x(), B.x(), C.x()}) - x0) / px) + 1);
      const int ja = std::max(0, static_cast<int>((y1 - std::max({A.y(), B.y(), C.y()})) / px));
      const int jb =
          std::min(h - 1, static_cast<int>((y1 - std::min({A.y(), B.y(), C.y()})) / px) + 1);
      for (int j = ja; j <= jb; ++j)
        for (int i = ia; i <= ib; ++i) {
          const double x = x0 + (i + 0.5) * px, y = y1 - (j + 0.5) * px;
          const double wa = ((B.x() - x) * (C.y() - y) - (B.y() - y) * (C.x() - x)) / area;
          const double wb = ((C.x() - x) * (A.y() - y) - (C.y() - y) * (A.x() - x)) / area;
          const double wc = 1 - wa - wb;
          if (wa < 0 || wb < 0 || wc < 0) continue;
          const double z = wa * A.z() + wb * B.z() + wc * C.z();
          const size_t k = static_cast<size_t>(j * w + i);
          if (z > top[k]) {
            top[k] = z;
            cat[k] = b.categories()[n];
          }
        }
    }
  }
  std::vector<unsigned char> rgb(static_cast<size_t>(3 * w * h), 255);
  for (size_t k = 0; k < top.size(); ++k) {
    if (cat[k] < 0) continue;
    const double shade = 0.55 + 0.45 * std::clamp(top[k] / 12.0, 0.0, 1.0);
    for (int c = 0; c < 3; ++c)
      rgb[3 * k + static_cast<size_t>(c)] =
          static_cast<unsigned char>(cats[static_cast<size_t>(cat[k])].rgb[c] * shade);
  }
  auto plot = [&](double x, double y, const unsigned char* colour) {
    const int i = static_cast<int>((x - x0) / px), j = static_cast<int>((y1 - y) / px);
    if (i < 0 || j < 0 || i >= w || j >= h) return;
    for (int c = 0; c < 3; ++c) rgb[static_cast<size_t>(3 * (j * w + i) + c)] = colour[c];
  };
  auto line = [&](double xa, double ya, double xb, double yb, const unsigned char* colour) {
    const int steps = static_cast<int>(std::hypot(xb - xa, yb - ya) / (px / 2)) + 1;
    for (int s = 0; s <= steps; ++s)
      plot(xa + (xb - xa) * s / steps, ya + (yb - ya) * s / steps, colour);
  };
  for (const auto& l : b.lines())
    line(l.a.x(), l.a.y(), l.b.x(), l.b.y(), cats[static_cast<size_t>(l.category)].rgb);
  const unsigned char course[3] = {230, 0, 120}, start[3] = {0, 160, 0}, goal[3] = {0, 0, 220};
  line(-5, -10, 65, -10, course);
  line(65, -10, 65, 10, course);
  line(65, 10, -5, 10, course);
  line(-5, 10, -5, -10, course);
  line(60, -10, 60, 10, goal);
  for (double a = 0; a < 2 * kPi; a += 0.01) plot(0.5 * std::cos(a), 0.5 * std::sin(a), start);
  WritePng(file, w, h, rgb);
}

size_t Triangles(const Builder& b) {
  size_t n = 0;
  for (const auto& node : b.nodes()) n += node.mesh->triangles.size();
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_environments OUT_DIR\n");
    return 2;
  }
  const std::string out = argv[1];
  std::filesystem::create_directories(out);
  struct Env {
    const char* name;
    void (*build)(Builder*);
    const std::vector<Category>* cats;
  };
  const Env envs[] = {{"warehouse", Warehouse, &kWarehouseCats},
                      {"street", Street, &kStreetCats},
                      {"forest", Forest, &kForestCats},
                      {"wasteland", Wasteland, &kWasteCats}};
  for (const Env& e : envs) {
    Builder b;
    e.build(&b);
    dodge::WriteGlb(out + "/" + e.name + ".glb", b.nodes());
    TopView(b, *e.cats, out + "/" + e.name + "_top.png");
    std::printf("%s: %zu objects, %zu triangles\n", e.name, b.nodes().size(), Triangles(b));
  }
  return 0;
}
