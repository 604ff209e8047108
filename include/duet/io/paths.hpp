#pragma once

#include <string>

namespace duet::io {

/// The directory holding Duet's shipped data (robots/, scenes/): the environment variable
/// DUET_DATA_DIR when set and non-empty, else the source tree's data/ directory (compile
/// definition DUET_DATA_DIR) when it exists, else the installed one (DUET_INSTALL_DATA_DIR).
std::string dataDirectory();

/// `relative` resolved against dataDirectory(); an absolute path is returned unchanged.
std::string resolveDataPath(const std::string& relative);

}  // namespace duet::io
