// The interface between the renderer and libversor_oiio, the module that holds every use of
// OpenImageIO. OpenImageIO links some 260 shared libraries whose loading and relocation cost
// about a second at every process start; the renderer needs it only to read texture and HDR
// images, so it loads the module with dlopen the first time it reads one (see
// oiio_plugin_loader.h) and a render without images never pays for it.
//
// Both sides are built from this header by the same build, with one compiler and one C++
// standard library, so the interface passes C++ types; kOiioPluginAbiVersion guards against a
// module left over from another build. Nothing crosses the boundary as an exception.
#pragma once

#include <string>
#include <vector>

#include "renderer/image/image_reader.h"

namespace versor {

/// Bumped whenever OiioPluginApi or OiioDecodedImage changes.
inline constexpr int kOiioPluginAbiVersion = 1;

/// The module's one exported symbol: an extern "C" function returning the API table.
inline constexpr const char* kOiioPluginEntryPoint = "versorOiioPluginApi";

/// The module's answer for one image file.
struct OiioDecodedImage {
    /// False if the file could not be read; `error` says why, without the path.
    bool ok = false;
    std::string error;
    int width = 0;
    int height = 0;
    /// Unique, non-empty names, in storage order.
    std::vector<std::string> channelNames;
    /// width * height * channels values, interleaved, row 0 at the top, decoded to linear as
    /// readImage() documents.
    std::vector<float> pixels;
};

/// What the module offers.
struct OiioPluginApi {
    int abiVersion = 0;
    /// Reads the first subimage of `path` as readImage() documents (the file's existence and
    /// type are checked by the caller). Never throws: every failure sets ok = false.
    void (*readImage)(const std::string& path, ColorEncoding encoding, OiioDecodedImage& out) = nullptr;
};

/// The signature of kOiioPluginEntryPoint.
using OiioPluginEntry = const OiioPluginApi* (*)();

}  // namespace versor
