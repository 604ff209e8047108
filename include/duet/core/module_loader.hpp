#pragma once

#include <string>

namespace duet {

/// The symbol `symbol` of one of Duet's run-time modules (`library`, e.g.
/// "libduet_rrtconnect.so"), the module loaded on first use and kept for the process: from
/// $DUET_PLUGIN_DIR, beside the running binary's prefix (<prefix>/bin/x -> <prefix>/<libdir>/),
/// the build tree, the configured install tree, or the loader's search path. Modules keep heavy
/// libraries (OMPL, assimp) out of processes that never need them. nullptr when none loads;
/// `tried` then says where it looked. Thread-safe.
void* loadModuleSymbol(const std::string& library, const char* symbol, std::string& tried);

}  // namespace duet
