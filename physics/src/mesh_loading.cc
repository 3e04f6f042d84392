#include "dodge/physics/mesh_loading.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>

#include "dodge/physics/errors.h"

namespace dodge {

namespace {

Eigen::Matrix4d ToEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

// y-up to z-up: x -> x, y -> z, z -> -y.
Eigen::Matrix4d YUpToZUp() {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 1;
  m(2, 1) = 1;
  m(1, 2) = -1;
  m(3, 3) = 1;
  return m;
}

void Collect(const aiScene* scene, const aiNode* node, const Eigen::Matrix4d& parent,
             std::vector<MeshNode>* out, int* unnamed) {
  const Eigen::Matrix4d world = parent * ToEigen(node->mTransformation);
  if (node->mNumMeshes > 0) {
    auto mesh = std::make_shared<TriangleMesh>();
    for (unsigned i = 0; i < node->mNumMeshes; ++i) {
      const aiMesh* m = scene->mMeshes[node->mMeshes[i]];
      const int base = static_cast<int>(mesh->vertices.size());
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const Eigen::Vector4d p(m->mVertices[v].x, m->mVertices[v].y, m->mVertices[v].z, 1.0);
        mesh->vertices.push_back((world * p).head<3>());
      }
      for (unsigned f = 0; f < m->mNumFaces; ++f) {
        const aiFace& face = m->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no surface
        mesh->triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                   base + static_cast<int>(face.mIndices[1]),
                                   base + static_cast<int>(face.mIndices[2])});
      }
    }
    if (!mesh->triangles.empty()) {
      std::string name = node->mName.C_Str();
      if (name.empty()) name = "node" + std::to_string(*unnamed);
      ++*unnamed;
      out->push_back({name, std::move(mesh)});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) {
    Collect(scene, node->mChildren[c], world, out, unnamed);
  }
}

}  // namespace

std::vector<MeshNode> LoadMeshNodes(const std::string& file, const MeshLoadOptions& options) {
  if (!std::filesystem::exists(file)) throw InputError(file + ": mesh file not found");
  // Loaded once per content and options: every scenario in an environment then shares the
  // same meshes (and the collision world their bounding-volume trees).
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) throw InputError(file + ": cannot read mesh file");
  }
  // The key is the options and the whole content (no hash that two files could share); the
  // cache lives as long as the process, which loads few distinct files.
  char scale[32];
  std::snprintf(scale, sizeof scale, "%a", options.scale);
  const std::string key =
      std::string(scale) + " " +
      std::to_string(options.up_axis ? static_cast<int>(*options.up_axis) : -1) + " " +
      std::filesystem::path(file).extension().string() + "\n" + bytes;
  static std::mutex mutex;
  static std::map<std::string, std::vector<MeshNode>> cache;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto hit = cache.find(key);
    if (hit != cache.end()) return hit->second;
  }
  if (!(options.scale > 0.0)) throw InputError(file + ": mesh scale must be positive");
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const UpAxis up =
      options.up_axis.value_or((ext == ".glb" || ext == ".gltf") ? UpAxis::kY : UpAxis::kZ);
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(file + ": cannot read mesh: " + importer.GetErrorString());
  }
  Eigen::Matrix4d root = Eigen::Matrix4d::Identity();
  root.topLeftCorner<3, 3>() *= options.scale;
  if (up == UpAxis::kY) root = root * YUpToZUp();
  std::vector<MeshNode> nodes;
  int unnamed = 0;
  Collect(scene, scene->mRootNode, root, &nodes, &unnamed);
  if (nodes.empty()) throw InputError(file + ": the file holds no triangles");
  const std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, std::move(nodes)).first->second;
}

void WriteGlb(const std::string& file, const std::vector<MeshNode>& nodes) {
  // Build a minimal aiScene: one mesh per node, vertices converted back to glTF's +Y up.
  aiScene scene;
  scene.mRootNode = new aiNode("root");
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
  scene.mNumMeshes = static_cast<unsigned>(nodes.size());
  scene.mMeshes = new aiMesh*[nodes.size()];
  scene.mRootNode->mNumChildren = static_cast<unsigned>(nodes.size());
  scene.mRootNode->mChildren = new aiNode*[nodes.size()];
  for (size_t i = 0; i < nodes.size(); ++i) {
    const TriangleMesh& m = *nodes[i].mesh;
    auto* mesh = new aiMesh();
    mesh->mMaterialIndex = 0;
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mNumVertices = static_cast<unsigned>(m.vertices.size());
    mesh->mVertices = new aiVector3D[m.vertices.size()];
    for (size_t v = 0; v < m.vertices.size(); ++v) {
      const Eigen::Vector3d& p = m.vertices[v];  // z-up -> y-up: (x, y, z) -> (x, z, -y)
      mesh->mVertices[v] = aiVector3D(static_cast<ai_real>(p.x()), static_cast<ai_real>(p.z()),
                                      static_cast<ai_real>(-p.y()));
    }
    mesh->mNumFaces = static_cast<unsigned>(m.triangles.size());
    mesh->mFaces = new aiFace[m.triangles.size()];
    for (size_t f = 0; f < m.triangles.size(); ++f) {
      aiFace& face = mesh->mFaces[f];
      face.mNumIndices = 3;
      face.mIndices = new unsigned[3];
      for (int k = 0; k < 3; ++k)
        face.mIndices[k] = static_cast<unsigned>(m.triangles[f][static_cast<size_t>(k)]);
    }
    scene.mMeshes[i] = mesh;
    auto* node = new aiNode(nodes[i].name);
    node->mParent = scene.mRootNode;
    node->mNumMeshes = 1;
    node->mMeshes = new unsigned[1]{static_cast<unsigned>(i)};
    scene.mRootNode->mChildren[i] = node;
  }
  Assimp::Exporter exporter;
  if (exporter.Export(&scene, "glb2", file) != AI_SUCCESS) {
    throw InputError(file + ": cannot write GLB: " + exporter.GetErrorString());
  }
}

}  // namespace dodge
