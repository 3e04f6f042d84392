// Environment and obstacle meshes read through assimp (glTF 2.0 / GLB, OBJ, STL, PLY). Every
// node of the file that carries geometry becomes its own object, so that "the nearest
// obstacle" is a tree or a shelf, not the whole forest.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dodge/physics/shapes.h"

namespace dodge {

enum class UpAxis { kY, kZ };

struct MeshLoadOptions {
  double scale = 1.0;
  // glTF is +Y up by specification; dodgebench's world is +Z up. kY rotates +90 deg about x
  // (y -> z). Default: kY for .gltf/.glb, kZ for everything else.
  std::optional<UpAxis> up_axis;
};

struct MeshNode {
  std::string name;  // the node's name, or "node<N>" when it has none (N in file order)
  std::shared_ptr<const TriangleMesh> mesh;  // vertices in the file's world frame, in metres
};

// Throws InputError naming the file when it cannot be read or holds no triangles.
std::vector<MeshNode> LoadMeshNodes(const std::string& file, const MeshLoadOptions& options = {});

// Writes meshes as one GLB file (one node per mesh, +Y up as glTF requires: the inverse of
// the load conversion). Throws InputError on failure.
void WriteGlb(const std::string& file, const std::vector<MeshNode>& nodes);

}  // namespace dodge
