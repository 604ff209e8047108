#include "duet/io/mesh_io.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

#include "../../src/io/resource_path.hpp"
#include "duet/core/error.hpp"
#include "duet/io/paths.hpp"

namespace duet::io {
namespace {

namespace fs = std::filesystem;

/// Largest signed distance of `p` from the hull's face planes (<= 0: inside).
double outside(const ConvexHull& h, const Eigen::Vector3d& p) {
  double worst = -1e300;
  for (const auto& t : h.triangles) {
    const Eigen::Vector3d& a = h.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (h.vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(h.vertices[static_cast<std::size_t>(t[2])] - a)
                                  .normalized();
    worst = std::max(worst, n.dot(p - a));
  }
  return worst;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "duet_mesh_io_test";
  fs::create_directories(dir);
  return dir / name;
}

void writeText(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

void writeBinaryStl(const fs::path& p, const std::vector<std::array<Eigen::Vector3f, 3>>& tris) {
  std::ofstream out(p, std::ios::binary);
  char header[80] = "binary stl written by mesh_io_test";
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(tris.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    const float normal[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(normal), 12);
    for (const auto& v : t) out.write(reinterpret_cast<const char*>(v.data()), 12);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

// A cube's corners plus points inside it: the hull is the 8 corners and 12 triangles, every
// triangle faces outwards, and every input point is inside.
TEST(ConvexHull, CubeWithInteriorPoints) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back(i & 1 ? 0.3 : -0.1, i & 2 ? 0.2 : 0.0, i & 4 ? 1 : 0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 200; ++i) pts.emplace_back(-0.1 + 0.4 * u(rng), 0.2 * u(rng), u(rng));
  const auto hull = convexHull(pts, "cube");
  EXPECT_EQ(hull->vertices.size(), 8u);
  EXPECT_EQ(hull->triangles.size(), 12u);
  EXPECT_EQ(hull->mesh_vertices, 208);
  for (const auto& t : hull->triangles) {
    const Eigen::Vector3d& a = hull->vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (hull->vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(hull->vertices[static_cast<std::size_t>(t[2])] - a);
    EXPECT_GT(n.dot(a - hull->interior), 0.0);
  }
  for (const auto& p : pts) EXPECT_LE(outside(*hull, p), 1e-12);
  EXPECT_TRUE(hull->box_center.isApprox(Eigen::Vector3d(0.1, 0.1, 0.5)));
  EXPECT_TRUE(hull->box_half.isApprox(Eigen::Vector3d(0.2, 0.1, 0.5)));
}

TEST(ConvexHull, RefusesFlatAndTooFewPoints) {
  const std::vector<Eigen::Vector3d> flat = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 3, 0}};
  EXPECT_THROW(convexHull(flat, "flat"), Error);
  EXPECT_THROW(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, "three"), Error);
  EXPECT_THROW(convexHull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, NAN}}, "nan"), Error);
}

// offsetHull(h, d) contains every point within d of the hull (vertices pushed d along random
// directions), and a negative offset moves no face in by more than |d|.
TEST(ConvexHull, OffsetContainsTheMinkowskiSum) {
  std::vector<Eigen::Vector3d> pts;
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 300; ++i)
    pts.push_back(Eigen::Vector3d(0.05 * g(rng), 0.2 * g(rng), 0.1 * g(rng)));
  const auto hull = convexHull(pts, "blob");
  const double d = 0.01;
  const auto grown = offsetHull(*hull, d), shrunk = offsetHull(*hull, -d);
  for (const auto& v : hull->vertices)
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      EXPECT_LE(outside(*grown, v + d * dir), 1e-12);
    }
  for (const auto& v : hull->vertices) EXPECT_LE(outside(*shrunk, v), d + 1e-12);
  for (const auto& v : shrunk->vertices) EXPECT_LE(outside(*hull, v), 1e-12);
}

// Binary and ASCII STL, OBJ and COLLADA (its <unit meter> applied, its up axis not) give the
// tetrahedron they were written with, scaled as asked.
TEST(MeshIo, ReadsStlObjAndCollada) {
  const std::vector<std::array<Eigen::Vector3f, 3>> tet = {{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}},
                                                           {{{0, 0, 0}, {0, 0, 2}, {1, 0, 0}}},
                                                           {{{0, 0, 0}, {0, 1, 0}, {0, 0, 2}}},
                                                           {{{1, 0, 0}, {0, 0, 2}, {0, 1, 0}}}};
  writeBinaryStl(scratch("tet.stl"), tet);
  std::string ascii = "solid tet\n";
  for (const auto& t : tet) {
    ascii += "facet normal 0 0 0\nouter loop\n";
    for (const auto& v : t)
      ascii += "vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
               std::to_string(v.z()) + "\n";
    ascii += "endloop\nendfacet\n";
  }
  writeText(scratch("tet_ascii.stl"), ascii + "endsolid tet\n");
  writeText(scratch("tet.obj"),
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 2\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n");
  writeText(scratch("tet.dae"), R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Y_UP</up_axis></asset>
  <library_geometries><geometry id="tet" name="tet"><mesh>
    <source id="tet-pos"><float_array id="tet-pos-array" count="12">0 0 0 1 0 0 0 1 0 0 0 2</float_array>
      <technique_common><accessor source="#tet-pos-array" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="tet-vtx"><input semantic="POSITION" source="#tet-pos"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#tet-vtx" offset="0"/>
      <p>0 1 2 0 3 1 0 2 3 1 3 2</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="n" name="n">
    <instance_geometry url="#tet"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)");
  const Eigen::Vector3d scale(2.0, 1.0, 0.5);
  for (const auto& [file, unit] : {std::pair<const char*, double>{"tet.stl", 1.0},
                                   {"tet_ascii.stl", 1.0},
                                   {"tet.obj", 1.0},
                                   {"tet.dae", 0.01}}) {
    SCOPED_TRACE(file);
    const auto hull = loadConvexHull(scratch(file).string(), scale);
    ASSERT_EQ(hull->vertices.size(), 4u);
    Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e300);
    for (const auto& v : hull->vertices) hi = hi.cwiseMax(v);
    EXPECT_TRUE(hi.isApprox(unit * Eigen::Vector3d(2.0, 1.0, 1.0), 1e-6)) << hi.transpose();
    EXPECT_EQ(hull->triangles.size(), 4u);
  }
}

TEST(MeshIo, RefusesMissingUnreadableAndFlatFiles) {
  const auto message = [](const std::string& file) {
    try {
      loadConvexHull(file);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(scratch("absent.stl").string()).find("no such file"), std::string::npos);
  writeText(scratch("notes.stl"), "these are not the triangles you are looking for\n");
  EXPECT_NE(message(scratch("notes.stl").string()).find("assimp cannot read"), std::string::npos);
  writeBinaryStl(scratch("flat.stl"),
                 {{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}, {{{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}}});
  EXPECT_NE(message(scratch("flat.stl").string()).find("with volume"), std::string::npos);
  for (const std::string& m :
       {message(scratch("absent.stl").string()), message(scratch("notes.stl").string())})
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

// The official UR5 and UR10 collision meshes: each hull holds every vertex of its mesh.
TEST(MeshIo, OfficialUrMeshesHullsContainTheirMeshes) {
  for (const char* robot : {"ur5", "ur10"}) {
    for (const char* part :
         {"base", "shoulder", "upperarm", "forearm", "wrist1", "wrist2", "wrist3"}) {
      const std::string file = resolveDataPath(std::string("robots/ur_description/meshes/") +
                                               robot + "/collision/" + part + ".stl");
      SCOPED_TRACE(file);
      const auto mesh = readMeshVertices(file);
      const auto hull = convexHull(mesh, file);
      double worst = -1e300;
      for (const auto& v : mesh) worst = std::max(worst, outside(*hull, v));
      EXPECT_LE(worst, 1e-9);
      EXPECT_GE(hull->vertices.size(), 8u);
      std::printf("%s %-9s mesh %5zu vertices, hull %4zu vertices %4zu triangles\n", robot, part,
                  mesh.size(), hull->vertices.size(), hull->triangles.size());
    }
  }
}

TEST(ResourcePath, ResolvesPackageFileAndRelativeReferences) {
  namespace d = detail;
  const auto search = d::packageSearchPath({}, fs::current_path());
  const auto base = d::resolveResource("package://ur_description/meshes/ur5/collision/base.stl",
                                       "/nowhere", search);
  EXPECT_TRUE(base.error.empty()) << base.error;
  EXPECT_TRUE(fs::equivalent(
      base.path, resolveDataPath("robots/ur_description/meshes/ur5/collision/base.stl")));
  const auto unknown = d::resolveResource("package://no_such_pkg/a.stl", "/nowhere", search);
  EXPECT_NE(unknown.error.find("package 'no_such_pkg' is on no package path"), std::string::npos);
  const auto malformed = d::resolveResource("package://just_a_name", "/nowhere", search);
  EXPECT_FALSE(malformed.error.empty());
  writeText(scratch("here.stl"), "x");
  EXPECT_TRUE(
      d::resolveResource("file://" + scratch("here.stl").string(), "/", search).error.empty());
  EXPECT_TRUE(d::resolveResource("here.stl", scratch("").parent_path(), search).error.empty());
  EXPECT_FALSE(d::resolveResource("file://relative/x.stl", "/", search).error.empty());
  // A package found through ROS_PACKAGE_PATH (a directory holding it, or the package itself).
  fs::create_directories(scratch("ws/my_pkg/meshes"));
  writeText(scratch("ws/my_pkg/meshes/m.stl"), "x");
  setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + scratch("ws").string()).c_str(), 1);
  const auto viaEnv =
      d::resolveResource("package://my_pkg/meshes/m.stl", "/", d::packageSearchPath({}, "/"));
  EXPECT_TRUE(viaEnv.error.empty()) << viaEnv.error;
  setenv("ROS_PACKAGE_PATH", scratch("ws/my_pkg").string().c_str(), 1);
  EXPECT_TRUE(
      d::resolveResource("package://my_pkg/meshes/m.stl", "/", d::packageSearchPath({}, "/"))
          .error.empty());
  unsetenv("ROS_PACKAGE_PATH");
  // The robot file's package_path comes first, relative to the file's directory.
  const auto own = d::packageSearchPath({"ws"}, scratch(""));
  EXPECT_EQ(own.front(), scratch("") / "ws");
}

}  // namespace
}  // namespace duet::io
