// Reading images from disk through OpenImageIO: EXR, HDR, PNG, JPEG, TIFF and whatever else
// the installed OpenImageIO reads, always returned as linear float values. OpenImageIO lives in
// a module loaded on the first read (oiio_plugin_api.h), so programs that never read an image
// start without it.
#pragma once

#include <string>

#include "renderer/image/image.h"

namespace versor {

/// How readImage() interprets integer-coded colour channels.
enum class ColorEncoding {
    /// Decide from the file (the default, for colour textures). Only files stored as integers
    /// (8/16/32-bit, e.g. PNG, JPEG, most TIFF) are ever decoded; float and half files (EXR,
    /// HDR, float TIFF) are linear by definition and returned as stored. For integer files,
    /// OpenImageIO's "oiio:ColorSpace" decides: a linear space ("linear", "Linear",
    /// "scene_linear", or any name starting "lin_") is kept as is; "GammaX" (a PNG gAMA chunk)
    /// is decoded with value^X using "oiio:Gamma"; anything else, "sRGB" and untagged files
    /// included, is decoded with the exact sRGB EOTF.
    Auto,
    /// Never decode (data textures: normal maps, roughness, masks).
    Linear,
    /// Always decode integer channels with the sRGB EOTF, whatever the file says.
    Srgb,
};

/// Options for readImage().
struct ImageReadOptions {
    /// How integer-coded colour channels are turned into linear values.
    ColorEncoding encoding = ColorEncoding::Auto;
};

/// Reads the first subimage (top mip level, data window) of the image at `path` as float.
/// Integer codes map to [0, 1] exactly (code / (2^bits - 1), rounded once), then colour
/// channels are decoded as `options.encoding` says. The alpha channel is never decoded, and
/// colour is never premultiplied by it: alpha comes back as the file stores it (straight for
/// PNG, premultiplied for EXR by that format's convention). Channel names are the file's
/// (OpenImageIO's names: "R","G","B","A", "Y" for grey, EXR layer names kept whole).
/// Throws IoError(path, reason) for a missing, non-regular (refused before it is opened: a FIFO,
/// a device, a folder), unreadable, truncated, corrupt or unsupported
/// file (deep or volume images), with OpenImageIO's own reason in the message, or when the
/// OpenImageIO module cannot be loaded (the message says where it was looked for).
Image readImage(const std::string& path, const ImageReadOptions& options = {});

}  // namespace versor
