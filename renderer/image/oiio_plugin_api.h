// The interface between the renderer and libversor_oiio, the module that holds every use of
// OpenImageIO. OpenImageIO links some 260 shared libraries whose loading and relocation cost
// about a second at every process start; the renderer needs it only to read texture and HDR
// images and to encode JPEG and TIFF pictures, so it loads the module with dlopen the first time
// it needs one (see oiio_plugin_loader.h) and a render without them never pays for it.
//
// Both sides are built from this header by the same build, with one compiler and one C++
// standard library, so the interface passes C++ types; kOiioPluginAbiVersion guards against a
// module left over from another build. Nothing crosses the boundary as an exception.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/image/image_reader.h"

namespace versor {

/// Bumped whenever OiioPluginApi, OiioDecodedImage, OiioEncodeRequest or OiioEncodedImage changes.
inline constexpr int kOiioPluginAbiVersion = 2;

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

/// Display-encoded codes to encode as a picture file.
struct OiioEncodeRequest {
    /// OpenImageIO's format name: "jpeg" (8-bit RGB) or "tiff" (16-bit RGB or RGBA).
    std::string format;
    int width = 0;
    int height = 0;
    /// 3 (RGB) or 4 (RGBA, straight alpha).
    int channels = 3;
    /// width * height * channels codes, interleaved, row 0 at the top: codes8 for JPEG,
    /// codes16 for TIFF (the other one empty).
    std::vector<std::uint8_t> codes8;
    std::vector<std::uint16_t> codes16;
};

/// The module's answer for one picture.
struct OiioEncodedImage {
    /// False if it could not be encoded; `error` says why.
    bool ok = false;
    std::string error;
    /// The file's bytes, for the caller to write (atomically).
    std::vector<unsigned char> bytes;
};

/// What the module offers.
struct OiioPluginApi {
    int abiVersion = 0;
    /// Reads the first subimage of `path` as readImage() documents (the file's existence and
    /// type are checked by the caller). Never throws: every failure sets ok = false.
    void (*readImage)(const std::string& path, ColorEncoding encoding, OiioDecodedImage& out) = nullptr;
    /// Encodes `request` in memory (a JPEG tagged as sRGB). Never throws: every failure sets ok = false.
    void (*encodeImage)(const OiioEncodeRequest& request, OiioEncodedImage& out) = nullptr;
};

/// The signature of kOiioPluginEntryPoint.
using OiioPluginEntry = const OiioPluginApi* (*)();

}  // namespace versor
