#include "duet/core/module_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

namespace duet {

void* loadModuleSymbol(const std::string& library, const char* symbol, std::string& tried) {
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  std::vector<std::string> candidates;
  const auto add = [&](const std::string& path) {
    if (std::find(candidates.begin(), candidates.end(), path) == candidates.end())
      candidates.push_back(path);
  };
  if (const char* dir = std::getenv("DUET_PLUGIN_DIR")) add(std::string(dir) + "/" + library);
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) add((exe.parent_path().parent_path() / DUET_LIB_DIR_NAME / library).lexically_normal());
  add(std::filesystem::path(std::string(DUET_BUILD_LIB_DIR) + "/" + library).lexically_normal());
  add(std::string(DUET_INSTALL_LIB_DIR) + "/" + library);
  add(library);
  tried.clear();
  for (const auto& path : candidates) {
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // kept open for the process
    if (!handle) {
      tried += (tried.empty() ? "" : ", ") + path;
      continue;
    }
    if (void* found = dlsym(handle, symbol)) return found;
    tried += (tried.empty() ? "" : ", ") + path + " (no " + symbol + ")";
  }
  return nullptr;
}

}  // namespace duet
