// Writing OpenEXR files with the OpenEXR C++ API: per-channel half or float pixels, the usual
// compressions, renderer metadata in header attributes, layered channel names, and an atomic
// write (see atomic_file.h) so a frame on disk is always complete.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "renderer/image/atomic_file.h"
#include "renderer/image/image.h"
#include "renderer/math/mat4.h"

namespace versor {

/// How a channel's pixels are stored in the file.
enum class ExrPixelType {
    /// 16-bit float. Finite values beyond the half range (|v| > 65504) are saturated to
    /// +-65504 rather than becoming infinite; values are rounded to the nearest half (ties to
    /// even). NaN and infinities are kept.
    Half,
    /// 32-bit float, bit-exact.
    Float,
};

/// The compression applied to the pixel data.
enum class ExrCompression {
    /// Raw pixels: largest files, fastest to write.
    None,
    /// zlib over blocks of 16 scan lines; lossless.
    Zip,
    /// Wavelet; lossless, good for grainy renders.
    Piz,
    /// DCT, lossy for channels named R, G, B, Y (also in layers, e.g. "albedo.R"), lossless
    /// for the rest; see ExrWriteOptions::dwaCompressionLevel.
    Dwaa,
};

/// The value of an extra header attribute. A Mat4 is stored as an OpenEXR m44f (the type of
/// the standard "worldToCamera" and "worldToNDC" attributes, so tools recognise it), hence
/// rounded to float. It is written in Imath's row-vector convention, i.e. TRANSPOSED: Versor's
/// Mat4 maps column vectors (p' = M p), Imath's maps row vectors (p' = p M), so the file holds
/// M^T and an Imath reader applying it as p * M^T gets the same point.
using ExrAttributeValue = std::variant<std::string, int, float, double, Mat4, std::vector<std::string>>;

/// Options for writeExr().
struct ExrWriteOptions {
    /// Pixel type of every channel not listed in channelPixelTypes. Float by default, so that
    /// reference images and regression frames round-trip bit for bit.
    ExrPixelType pixelType = ExrPixelType::Float;
    /// Per-channel exceptions. In a half image, keep "Z" (depth steps of 0.5 at 1000) and
    /// "variance.*" (variances below 6.1e-5 lose precision as half subnormals) in Float.
    std::map<std::string, ExrPixelType> channelPixelTypes;
    /// Compression of the pixel data (lossless zip by default).
    ExrCompression compression = ExrCompression::Zip;
    /// DWAA quality: lower is closer to lossless; OpenEXR's default is 45.
    float dwaCompressionLevel = 45.0f;
    /// Extra header attributes by name, e.g. "renderTimeSeconds" (float), "samplesPerPixel"
    /// (int), "frame" (int), "time" (double), "worldToCamera" (Mat4). The names the writer
    /// sets itself ("channels", "compression", "dataWindow", "displayWindow", "lineOrder",
    /// "pixelAspectRatio", "screenWindowCenter", "screenWindowWidth", and the multi-part and
    /// tiling names) are refused.
    std::map<std::string, ExrAttributeValue> attributes;
    /// Threads that compress the pixel data: OpenEXR compresses blocks of scan lines
    /// independently, so the file is the same byte for byte whatever the count. A renderer
    /// passes its own thread count: serially, a frame's zip encoding leaves every other core
    /// idle for as long as it takes (benchmarks/README.md).
    int threads = 1;
};

/// Whether OpenEXR derives the header attribute `name` from the image and the options
/// ("channels", "compression", "dataWindow", ...): a value given for it in
/// ExrWriteOptions::attributes is refused, and a reader copying a header leaves it out.
bool isWriterAttribute(std::string_view name);

/// Rounds the values of every channel of `image` that `options` stores as half to what the file
/// will hold (saturated to +-65504, then the nearest half), so that what is computed from the
/// image before it is written is what a reader of the file computes.
void roundHalfChannels(Image& image, const ExrWriteOptions& options);

/// Writes `image` as a scan-line OpenEXR file at `path`, atomically: the file appears under
/// its name complete, or not at all (an existing file there is replaced only on success).
/// Missing parent directories are created. Channel names go to the file as they are; OpenEXR
/// sorts them, and "layer.channel" names form layers for exrheader, oiiotool and Nuke.
/// Throws IoError(path, reason) for an empty image, a refused attribute, an OpenEXR error or
/// an OS error (no space, no permission); no file, temporary or final, is left behind.
void writeExr(const std::string& path, const Image& image, const ExrWriteOptions& options = {});

/// writeExr up to the commit: the whole file is encoded and written under its temporary name,
/// and nothing is under `path` yet. The caller commits it (AtomicFile::commit: the fsync, the
/// rename, the folder's fsync; it may do so on another thread, e.g. while the next frame
/// renders), or drops it to remove the temporary. Throws as writeExr does.
std::unique_ptr<AtomicFile> writeExrUncommitted(const std::string& path, const Image& image,
                                                const ExrWriteOptions& options = {});

}  // namespace versor
