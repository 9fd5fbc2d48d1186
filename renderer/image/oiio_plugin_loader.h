// Finding and loading libversor_oiio (see oiio_plugin_api.h) on first use.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "renderer/image/oiio_plugin_api.h"

namespace versor {

/// The module's file name.
inline constexpr const char* kOiioPluginFileName = "libversor_oiio.so";

/// Where the module is looked for, in order: the file named by the environment variable
/// VERSOR_OIIO_PLUGIN if it is set; libversor_oiio.so beside the running executable; the
/// module in the build tree this library was compiled in.
std::vector<std::filesystem::path> oiioPluginCandidates();

/// The first candidate that loads and has the expected entry point and ABI version. Throws
/// versor::Error naming every place tried and why each failed.
const OiioPluginApi& loadOiioPlugin(const std::vector<std::filesystem::path>& candidates);

/// The module, loaded once per process from oiioPluginCandidates() on the first call (thread
/// safe) and never unloaded. Throws versor::Error (every call, the same message) if no
/// candidate loads.
const OiioPluginApi& oiioPlugin();

}  // namespace versor
