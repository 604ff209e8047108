// The scene loader: YAML text in, a scene or one duet::Error line out. A parsed scene must
// also survive the geometric check (Error or not) against dual_ur5 and write back to text that
// parses again.
#include <cstddef>
#include <cstdint>
#include <string>

#include "duet/io/robot_io.hpp"
#include "duet/io/scene_io.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const duet::robot::RobotModel robot = duet::io::loadRobot("dual_ur5");
  const std::string text(reinterpret_cast<const char*>(data), size);
  duet::scene::Scene scene;
  try {
    scene = duet::io::parseScene(text, "fuzz.yaml");
  } catch (const duet::Error& e) {
    duet::fuzz::requireOneLine("parseScene", e.what());
    return 0;
  }
  try {
    duet::io::checkSceneGeometry(scene, robot);
  } catch (const duet::Error& e) {
    duet::fuzz::requireOneLine("checkSceneGeometry", e.what());
  }
  const std::string written = duet::io::writeScene(scene);
  try {
    const duet::scene::Scene again = duet::io::parseScene(written, "written.yaml");
    if (again.objects.size() != scene.objects.size() || again.targets != scene.targets)
      duet::fuzz::finding("writeScene", "the written scene parses to another scene");
  } catch (const duet::Error& e) {
    duet::fuzz::finding("writeScene", std::string("its text does not parse: ") + e.what());
  }
  return 0;
}
