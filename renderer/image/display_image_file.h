// Writing a scene-linear image as a picture file for people to look at, through a display view
// (display_transform.h): PNG (8-bit RGBA or RGB, libpng), JPEG (8-bit RGB, no alpha) or TIFF
// (16-bit RGBA or RGB), chosen by the file's extension. JPEG and TIFF are encoded by OpenImageIO
// in the module libversor_oiio (oiio_plugin_api.h). Every file is written atomically
// (atomic_file.h): complete or not at all, and never over anything but a regular file.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "renderer/image/atomic_file.h"
#include "renderer/image/display_transform.h"
#include "renderer/image/image.h"

namespace versor {

/// The picture formats, by what they hold.
enum class DisplayFileFormat {
    Png,   // 8 bits per channel, alpha kept
    Jpeg,  // 8 bits per channel, alpha dropped
    Tiff,  // 16 bits per channel, alpha kept
};

/// The format a file name's extension asks for (.png, .jpg/.jpeg, .tif/.tiff, in any case), or
/// nullopt for any other name.
std::optional<DisplayFileFormat> displayFileFormatOf(std::string_view path);

/// Writes `image` through `options`' view as a `format` file at `path`; the image's "A" channel,
/// if any, is kept where the format can hold it. Throws IoError(path, ...) on any failure.
void writeDisplayImage(const std::string& path, DisplayFileFormat format, const Image& image,
                       const DisplayOptions& options);

/// writeDisplayImage up to the commit: the picture is under its temporary name, and nothing is
/// under `path` until the caller commits the file returned. Throws IoError(path, ...).
std::unique_ptr<AtomicFile> writeDisplayImageUncommitted(const std::string& path, DisplayFileFormat format,
                                                         const Image& image, const DisplayOptions& options);

}  // namespace versor
