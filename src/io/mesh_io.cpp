#include "duet/io/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "duet/core/error.hpp"
#include "duet/core/module_loader.hpp"

namespace duet::io {

namespace {

/// A COLLADA file's <unit meter="..."> (1 when absent or not COLLADA).
double colladaUnit(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.find("<COLLADA") == std::string::npos) return 1.0;
  const std::size_t unit = head.find("<unit");
  if (unit == std::string::npos) return 1.0;
  const std::size_t meter = head.find("meter=\"", unit);
  if (meter == std::string::npos || meter > head.find('>', unit)) return 1.0;
  const double m = std::strtod(head.c_str() + meter + 7, nullptr);
  return std::isfinite(m) && m > 0 ? m : 1.0;
}

using ReadMeshVertices = bool (*)(const std::string&, std::vector<Eigen::Vector3d>&, std::string&);

/// The mesh-file module's reader (libduet_meshfile.so, which links assimp), loaded on first use.
ReadMeshVertices meshReader() {
  static std::once_flag once;
  static ReadMeshVertices reader = nullptr;
  static std::string error;
  std::call_once(once, [] {
    const std::string name = "libduet_meshfile.so";
    std::string tried;
    reader = reinterpret_cast<ReadMeshVertices>(
        loadModuleSymbol(name, "duet_read_mesh_vertices", tried));
    if (!reader)
      error = "cannot load " + name + " to read meshes (tried " + tried +
              "; set DUET_PLUGIN_DIR to its directory)";
  });
  DUET_THROW_UNLESS(reader, error);
  return reader;
}

/// qhull's context, freed on every way out.
struct Qhull {
  qhT qh;
  std::FILE* err = std::fopen("/dev/null", "w");
  Qhull() { qh_zero(&qh, err); }
  ~Qhull() {
    qh_freeqhull(&qh, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(&qh, &curlong, &totlong);
    if (err) std::fclose(err);
  }
};

}  // namespace

std::shared_ptr<const ConvexHull> convexHull(const std::vector<Eigen::Vector3d>& points,
                                             const std::string& source) {
  for (const auto& p : points)
    DUET_THROW_UNLESS(p.allFinite(), source + ": expected finite mesh vertices, got " +
                                         std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
                                         std::to_string(p.z()));
  if (points.size() < 4)
    throw Error(source + ": expected a mesh with volume, got " + std::to_string(points.size()) +
                " vertices");
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  Qhull q;
  char options[] = "qhull Qt";
  const int code = qh_new_qhull(&q.qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                options, nullptr, q.err);
  if (code != 0)
    throw Error(source + ": expected a mesh with volume, got one whose convex hull is flat or " +
                "degenerate (qhull error " + std::to_string(code) + ")");
  auto hull = std::make_shared<ConvexHull>();
  hull->source = source;
  hull->mesh_vertices = static_cast<int>(points.size());
  std::map<int, int> index;  // input point -> hull vertex, in input order (deterministic)
  qhT* qh = &q.qh;
  vertexT* vertex = nullptr;
  FORALLvertices index[qh_pointid(qh, vertex->point)] = 0;
  for (auto& [id, at] : index) {
    at = static_cast<int>(hull->vertices.size());
    hull->vertices.push_back(points[static_cast<std::size_t>(id)]);
  }
  Eigen::Vector3d lo = hull->vertices.front(), hi = lo, sum = Eigen::Vector3d::Zero();
  for (const auto& v : hull->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
    sum += v;
  }
  hull->interior = sum / static_cast<double>(hull->vertices.size());
  hull->box_center = 0.5 * (lo + hi);
  hull->box_half = 0.5 * (hi - lo);
  facetT* facet = nullptr;
  FORALLfacets {
    std::array<int, 3> t{};
    int k = 0;
    vertexT** vertexp = nullptr;
    FOREACHvertex_(facet->vertices) if (k < 3) t[static_cast<std::size_t>(k++)] =
        index.at(qh_pointid(qh, vertex->point));
    if (k != 3) continue;
    const Eigen::Vector3d& a = hull->vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (hull->vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(hull->vertices[static_cast<std::size_t>(t[2])] - a);
    if (n.dot(a - hull->interior) < 0) std::swap(t[1], t[2]);
    hull->triangles.push_back(t);
  }
  std::sort(hull->triangles.begin(), hull->triangles.end());
  return hull;
}

std::vector<Eigen::Vector3d> readMeshVertices(const std::string& file,
                                              const Eigen::Vector3d& scale) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw Error(file + ": expected a mesh file, got no such file");
  const auto bytes = std::filesystem::file_size(file, ec);
  if (ec || bytes > kMaxMeshBytes)
    throw Error(file + ": expected a mesh file of at most " + std::to_string(kMaxMeshBytes >> 20) +
                " MB, got a larger one");
  std::vector<Eigen::Vector3d> out;
  std::string why;
  if (!meshReader()(file, out, why))
    throw Error(file + ": expected a mesh (STL, COLLADA, OBJ, ...), got a file assimp cannot read" +
                (why.empty() ? std::string() : " (" + why + ")"));
  const Eigen::Vector3d s = scale * colladaUnit(file);
  for (auto& p : out) {
    p = p.cwiseProduct(s);
    DUET_THROW_UNLESS(p.allFinite(), file + ": expected finite mesh vertices, got others");
  }
  if (out.empty()) throw Error(file + ": expected a mesh with vertices, got none");
  return out;
}

std::shared_ptr<const ConvexHull> loadConvexHull(const std::string& file,
                                                 const Eigen::Vector3d& scale) {
  return convexHull(readMeshVertices(file, scale), file);
}

}  // namespace duet::io
