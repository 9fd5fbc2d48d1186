// The contact sheet of a turntable: a grid of thumbnails, through a display view, of of some or all of its
// frames, evenly spaced over the turn, written as one PNG so the whole turn can be judged at a
// glance (and shown in a README).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "renderer/image/display_transform.h"
#include "renderer/image/image.h"

namespace versor {

/// How the sheet is laid out.
struct ContactSheetOptions {
    /// At most this many thumbnails, evenly spaced over the frames; 0 means every frame.
    std::size_t maxThumbnails = 12;
    /// The sheet's width at most, in pixels; thumbnails are scaled down (never up) to fit.
    int maxWidth = 1024;
    /// Pixels between thumbnails and around the edge.
    int gutter = 4;
    /// The view and exposure of the thumbnails.
    DisplayOptions display;
};

/// Where the thumbnails go: `columns` x `rows` cells of thumbWidth x thumbHeight.
struct ContactSheetLayout {
    int columns = 1;
    int rows = 1;
    int thumbWidth = 1;
    int thumbHeight = 1;
    int width = 1;
    int height = 1;
};

/// `wanted` indices of 0..count-1, evenly spaced from 0: floor(k count / wanted) for k < wanted
/// (all of them when wanted is 0 or at least count).
std::vector<std::size_t> evenlySpaced(std::size_t count, std::size_t wanted);

/// The grid for `count` thumbnails of frames frameWidth x frameHeight: the number of columns
/// whose sheet is nearest a 3:2 landscape with the fewest empty cells, the thumbnails as large as
/// maxWidth allows (at most the frame's own size), keeping the frame's aspect ratio.
ContactSheetLayout layoutContactSheet(std::size_t count, int frameWidth, int frameHeight,
                                      const ContactSheetOptions& options);

/// `image` resampled to width x height (each at most the image's) with a box filter: each output
/// pixel is the area-weighted mean of the input pixels it covers, in linear values, every channel.
Image downscale(const Image& image, int width, int height);

/// A frame with transparent parts (alpha below 1: a shadow catcher's ground over a transparent
/// background) laid over a grey checkerboard of kCheckerSize-pixel squares, linear 0.1 and 0.2,
/// so that its shadow shows on the sheet instead of vanishing into black. The colour is taken
/// as premultiplied (as Versor writes it): RGB + (1 - A) checker. Pixels whose alpha is 1, and
/// images without an "A" channel, are left as they are.
inline constexpr int kCheckerSize = 8;
void layOverCheckerboard(Image& image);

/// What writeContactSheet did.
struct ContactSheetResult {
    /// Indices (into the frame paths given) of the frames shown, in order, left to right and top
    /// to bottom.
    std::vector<std::size_t> shown;
    ContactSheetLayout layout;
};

/// Reads the frames at `framePaths` (chosen as evenlySpaced says), scales each down in linear
/// light, puts it through options.display to sRGB and writes the grid to `sheetPath` as an 8-bit PNG, atomically.
/// Every frame must have the first one's size. Throws IoError for a frame that cannot be read or
/// the sheet that cannot be written, versor::Error for a frame of another size or no frames.
ContactSheetResult writeContactSheet(const std::vector<std::string>& framePaths, const std::string& sheetPath,
                                     const ContactSheetOptions& options = {});

}  // namespace versor
