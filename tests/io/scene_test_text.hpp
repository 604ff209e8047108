#pragma once

// The scene texts the scene reader's tests share (scene_io_test.cpp, scene_geometry_test.cpp).

#include <string>

namespace duet::io::test {

inline const std::string kTestScenes = std::string(DUET_DATA_DIR) + "/scenes/test/";

// Lines: 1 name, 2 robot, 3 objects:, 4 O1, 5 O2, 6 O3, 7 targets.
inline const std::string kHeader = "name: t\nrobot: dual_ur5\n";
inline const std::string kO1 =
    "  - {id: O1, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, 0.10, 0.075]}\n";
inline const std::string kO2 =
    "  - {id: O2, shape: cylinder, radius: 0.03, height: 0.15, xyz: [0.55, -0.10, 0.075]}\n";
inline const std::string kO3 =
    "  - {id: O3, shape: box, size: [0.05, 0.05, 0.10], xyz: [0.70, 0.0, 0.05], rpy: [0, 0, "
    "0.3]}\n";
inline const std::string kValid = kHeader + "objects:\n" + kO1 + kO2 + kO3 + "targets: [O1, O2]\n";

/// kValid with object line `n` (0-based among O1..O3) replaced by `object`.
inline std::string withObject(int n, const std::string& object) {
  const std::string lines[3] = {kO1, kO2, kO3};
  std::string text = kHeader + "objects:\n";
  for (int i = 0; i < 3; ++i) text += i == n ? object + "\n" : lines[i];
  return text + "targets: [O1, O2]\n";
}

inline std::string cylinder(const std::string& keys) {
  return "  - {id: O1, shape: cylinder, " + keys + "}";
}

}  // namespace duet::io::test
