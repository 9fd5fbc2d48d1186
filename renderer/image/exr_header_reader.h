// Reading back what a Versor EXR's header holds, so that a tool that rewrites a frame
// (`versor denoise`) keeps the frame's metadata and pixel types: the attributes writeExr can
// write again, and each channel's pixel type and the compression.
#pragma once

#include <map>
#include <string>

#include "renderer/image/exr_writer.h"

namespace versor {

struct ExrHeader {
    /// Every attribute of a type ExrAttributeValue holds (string, int, float, double, m44f,
    /// string vector), except those writeExr sets itself (isWriterAttribute); other types are
    /// left out.
    std::map<std::string, ExrAttributeValue> attributes;
    /// Each channel's pixel type (half or float; a uint channel is read as float).
    std::map<std::string, ExrPixelType> channelPixelTypes;
    /// The file's compression, when writeExr has one like it (zip for the other zip-like ones).
    ExrCompression compression = ExrCompression::Zip;
};

/// The first part's header of the OpenEXR file at `path`. Throws IoError(path, reason) for a
/// file that is not a readable OpenEXR file (after exrHeaderSizeProblem's check).
ExrHeader readExrHeader(const std::string& path);

}  // namespace versor
