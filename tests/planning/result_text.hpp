#pragma once

// Helpers shared by the planner tests: an exact text form of a result (for byte-for-byte
// determinism checks) and a set from ids.

#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <sstream>
#include <string>

#include "duet/planning/motion_planner.hpp"

namespace duet::planning::testing {

/// Status, blocking set, grasp/release indices and every waypoint's bits.
inline std::string serialize(const MotionResult& r) {
  std::ostringstream out;
  out << static_cast<int>(r.status) << ' ' << r.blocking_set.to_string() << '\n';
  if (!r.path) return out.str();
  out << r.path->grasp_index << ' ' << r.path->release_index << '\n';
  for (const auto& q : r.path->waypoints) {
    for (Eigen::Index j = 0; j < q.size(); ++j) {
      std::uint64_t bits;
      const double v = q[j];
      std::memcpy(&bits, &v, sizeof bits);
      out << std::hex << bits << ' ';
    }
    out << '\n';
  }
  return out.str();
}

inline ObjectSet setOf(std::initializer_list<int> ids) {
  ObjectSet s;
  for (int i : ids) s.set(static_cast<std::size_t>(i));
  return s;
}

}  // namespace duet::planning::testing
