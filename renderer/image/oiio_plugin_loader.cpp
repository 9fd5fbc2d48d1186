// Loading libversor_oiio: see the header.
#include "renderer/image/oiio_plugin_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <system_error>

#include <fmt/format.h>

#include "renderer/core/error.h"

namespace versor {

namespace {

// Set by the build (sources.cmake) to the module's path in the build tree.
#ifndef VERSOR_OIIO_PLUGIN_BUILD_PATH
#define VERSOR_OIIO_PLUGIN_BUILD_PATH ""
#endif

// The API table at `path`, or empty with `why` set.
const OiioPluginApi* tryLoad(const std::filesystem::path& path, std::string& why) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        why = "no such file";
        return nullptr;
    }
    // RTLD_LOCAL: the module's symbols (and OpenImageIO's) stay out of the global namespace.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
        const char* error = dlerror();
        why = error ? error : "dlopen failed";
        return nullptr;
    }
    const auto entry = reinterpret_cast<OiioPluginEntry>(dlsym(handle, kOiioPluginEntryPoint));
    const OiioPluginApi* api = entry ? entry() : nullptr;
    if (!api) {
        why = fmt::format("no {} function", kOiioPluginEntryPoint);
    } else if (api->abiVersion != kOiioPluginAbiVersion || !api->readImage || !api->encodeImage) {
        why = fmt::format("interface version {}, this program needs {} (a module from another build)", api->abiVersion,
                          kOiioPluginAbiVersion);
        api = nullptr;
    }
    if (!api) {
        dlclose(handle);
        return nullptr;
    }
    return api;  // never unloaded: OpenImageIO keeps threads and static state
}

struct LoadedPlugin {
    const OiioPluginApi* api = nullptr;
    std::string error;
};

}  // namespace

std::vector<std::filesystem::path> oiioPluginCandidates() {
    std::vector<std::filesystem::path> candidates;
    if (const char* explicitPath = std::getenv("VERSOR_OIIO_PLUGIN"); explicitPath && *explicitPath)
        candidates.emplace_back(explicitPath);
    std::error_code ec;
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back(executable.parent_path() / kOiioPluginFileName);
    if (*VERSOR_OIIO_PLUGIN_BUILD_PATH) candidates.emplace_back(VERSOR_OIIO_PLUGIN_BUILD_PATH);
    return candidates;
}

const OiioPluginApi& loadOiioPlugin(const std::vector<std::filesystem::path>& candidates) {
    std::string tried;
    for (const std::filesystem::path& path : candidates) {
        std::string why;
        if (const OiioPluginApi* api = tryLoad(path, why)) return *api;
        tried += fmt::format("{}{} ({})", tried.empty() ? "" : "; ", path.string(), why);
    }
    throw Error(fmt::format("reading images needs Versor's OpenImageIO module {}, which did not load: {}",
                            kOiioPluginFileName, tried.empty() ? "no place to look for it" : tried));
}

const OiioPluginApi& oiioPlugin() {
    static const LoadedPlugin loaded = [] {
        LoadedPlugin result;
        try {
            result.api = &loadOiioPlugin(oiioPluginCandidates());
        } catch (const Error& e) {
            result.error = e.what();
        }
        return result;
    }();
    if (!loaded.api) throw Error(loaded.error);
    return *loaded.api;
}

}  // namespace versor
