// Checking an OpenEXR file from end to end with OpenEXR itself, without OpenImageIO (which
// costs about a second of library loading per process, see oiio_plugin_api.h): whether it is
// OpenEXR, what one header attribute holds, and whether every pixel reads. This is what a
// resumed render needs to decide that a frame on disk is complete (renderer/sequence).
#pragma once

#include <string>

namespace versor {

/// What checkExrFile found. It looks in this order and stops at the first problem.
struct ExrFileCheck {
    /// The file starts with OpenEXR's magic number; false for any other file (problem is then
    /// "not an OpenEXR file").
    bool isExr = false;
    /// Every header was read; false when the file is damaged or cut short inside them.
    bool headersRead = false;
    /// The first part's header has the attribute asked for; its OpenEXR type name ("string",
    /// "int", ...) and, for a string attribute, its value.
    bool hasAttribute = false;
    std::string attributeType;
    std::string attributeValue;
    /// A part holds deep data, which is not read (pixelsRead stays false, problem is empty).
    bool deep = false;
    /// Every channel of every pixel of every part and level decoded without error.
    bool pixelsRead = false;
    /// OpenEXR's reason for the first failure, on one line; empty when nothing failed.
    std::string problem;
};

/// Checks the file at `path` as the fields of ExrFileCheck say, reading pixels a strip of scan
/// lines or one tile at a time, so memory stays small for any image. The attribute is looked
/// up even if the pixels later fail to read. Never throws: a file that cannot be opened is
/// isExr = false with the system's reason in `problem` (e.g. "No such file or directory").
ExrFileCheck checkExrFile(const std::string& path, const std::string& attribute);

}  // namespace versor
