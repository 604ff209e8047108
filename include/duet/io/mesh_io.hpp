#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "duet/core/shape.hpp"

namespace duet::io {

/// Mesh files larger than this are refused before they are read.
inline constexpr std::size_t kMaxMeshBytes = std::size_t{64} << 20;

/// The convex hull of `points` (qhull), named `source` in messages. @throws duet::Error when
/// the points span no volume (fewer than 4, all on a plane) or are not finite.
std::shared_ptr<const ConvexHull> convexHull(const std::vector<Eigen::Vector3d>& points,
                                             const std::string& source);

/// Every vertex of the mesh file `file` (STL, COLLADA, OBJ and the other formats assimp reads),
/// in the file's frame, in metres: scaled by `scale` per axis (the URDF's <mesh scale>). A
/// COLLADA file's <unit meter> applies; its up axis does not (ROS's convention, as MoveIt's
/// geometric_shapes: the file's z is up). @throws duet::Error on a missing or unreadable file,
/// one that holds no mesh, or a non-finite vertex.
std::vector<Eigen::Vector3d> readMeshVertices(
    const std::string& file, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// convexHull(readMeshVertices(file, scale), file).
std::shared_ptr<const ConvexHull> loadConvexHull(
    const std::string& file, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

}  // namespace duet::io
