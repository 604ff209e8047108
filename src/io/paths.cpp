#include "duet/io/paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace duet::io {

std::string dataDirectory() {
  if (const char* env = std::getenv("DUET_DATA_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
#ifdef DUET_DATA_DIR
  if (std::filesystem::is_directory(DUET_DATA_DIR, ec)) return DUET_DATA_DIR;
#endif
#ifdef DUET_INSTALL_DATA_DIR
  return DUET_INSTALL_DATA_DIR;
#else
  return "data";
#endif
}

std::string resolveDataPath(const std::string& relative) {
  const std::filesystem::path path(relative);
  if (path.is_absolute()) return relative;
  return (std::filesystem::path(dataDirectory()) / path).string();
}

}  // namespace duet::io
