// The robot description + URDF loader. The input is the description's YAML, then optionally a
// line "%%URDF%%" and the URDF's XML; without it the description is read with the shipped
// dual_ur5.urdf.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>

#include "duet/io/paths.hpp"
#include "duet/io/robot_io.hpp"
#include "fuzz_check.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string shipped_urdf = [] {
    std::ifstream in(duet::io::resolveDataPath("robots/dual_ur5.urdf"), std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }();
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::string marker = "\n%%URDF%%\n";
  const std::size_t at = input.find(marker);
  const std::string yaml = input.substr(0, at);
  const std::string urdf =
      at == std::string::npos ? shipped_urdf : input.substr(at + marker.size());
  try {
    const duet::robot::RobotModel model =
        duet::io::parseRobot(yaml, duet::io::resolveDataPath("robots/fuzz.yaml"), urdf);
    for (const auto& arm : model.arms)
      if (arm.home.size() != arm.dof() || arm.drop.size() != arm.dof())
        duet::fuzz::finding("parseRobot", "home or drop of the wrong size");
  } catch (const duet::Error& e) {
    duet::fuzz::requireOneLine("parseRobot", e.what());
  }
  return 0;
}
