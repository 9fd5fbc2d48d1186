// Splits an image into tiles and renders them on a fixed number of TBB workers. A tile is
// rendered whole by one task, so each pixel has exactly one writer and its samples are
// accumulated in sample order: the image does not depend on the thread count or on which
// worker took which tile.
#pragma once

#include <atomic>
#include <functional>
#include <vector>

namespace versor {

/// A rectangle of pixels [x0, x1) x [y0, y1); row 0 is the top of the image.
struct Tile {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

    int pixelCount() const { return (x1 - x0) * (y1 - y0); }
};

/// Tiles of at most tileSize x tileSize covering a width x height image, in scanline order.
std::vector<Tile> makeTiles(int width, int height, int tileSize);

struct TileRunOptions {
    /// Worker threads; 0 means every hardware thread.
    int threads = 0;
    /// When set to true from any thread (e.g. a Ctrl-C handler), no further tile starts.
    const std::atomic<bool>* cancel = nullptr;
    /// Called after each finished tile with (tiles done, tiles in all); calls are serialized.
    std::function<void(int, int)> progress;
};

/// Renders every tile with renderTile; returns false when cancelled before all tiles ran.
/// An exception thrown by renderTile stops the run and is rethrown here.
bool runTiles(const std::vector<Tile>& tiles, const TileRunOptions& options,
              const std::function<void(const Tile&)>& renderTile);

/// The number of workers runTiles uses for a requested count (0 = all hardware threads).
int resolveThreadCount(int requested);

}  // namespace versor
