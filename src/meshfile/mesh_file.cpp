// The mesh-file module (libduet_meshfile.so): assimp, loaded by io::readMeshVertices on the
// first mesh a robot names, so that processes planning for primitive robots never load assimp
// and the libraries it pulls in (4 ms of start-up, docs/benchmarks.md).

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Core>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <string>
#include <vector>

namespace {

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             std::vector<Eigen::Vector3d>& out) {
  const aiMatrix4x4 t = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[i]];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = t * mesh.mVertices[v];
      out.emplace_back(p.x, p.y, p.z);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], t, out);
}

}  // namespace

/// Every vertex of the mesh file `file` in its own frame: the nodes' transforms applied, the
/// root's not (it holds only assimp's up-axis and unit conversions; ROS meshes are z-up as
/// written). False with `error` (assimp's reason, one line) when assimp reads no mesh.
extern "C" bool duet_read_mesh_vertices(const std::string& file, std::vector<Eigen::Vector3d>& out,
                                        std::string& error) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr || scene->mNumMeshes == 0) {
    error = importer.GetErrorString();
    std::replace(error.begin(), error.end(), '\n', ' ');
    return false;
  }
  const aiNode& root = *scene->mRootNode;
  for (unsigned i = 0; i < root.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene->mMeshes[root.mMeshes[i]];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v)
      out.emplace_back(mesh.mVertices[v].x, mesh.mVertices[v].y, mesh.mVertices[v].z);
  }
  const aiMatrix4x4 identity;
  for (unsigned c = 0; c < root.mNumChildren; ++c)
    collect(*scene, *root.mChildren[c], identity, out);
  return true;
}
