#pragma once

namespace duet::view::fixtures {

/// A small dual_ur5 scene: a box yawed by 0.3 rad (removable) and an upright cylinder (target).
inline constexpr const char* kSmallScene = R"(name: small
robot: dual_ur5
objects:
  - {id: B1, shape: box, size: [0.1, 0.2, 0.1], xyz: [0.6, 0.1, 0.05], rpy: [0, 0, 0.3]}
  - {id: C1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.5, -0.2, 0.075]}
targets: [C1]
)";

}  // namespace duet::view::fixtures
