#include "renderer/render/tile_scheduler.h"

#include <algorithm>
#include <mutex>
#include <thread>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace versor {

std::vector<Tile> makeTiles(int width, int height, int tileSize) {
    std::vector<Tile> tiles;
    for (int y = 0; y < height; y += tileSize)
        for (int x = 0; x < width; x += tileSize)
            tiles.push_back({x, y, std::min(x + tileSize, width), std::min(y + tileSize, height)});
    return tiles;
}

int resolveThreadCount(int requested) {
    if (requested > 0) return requested;
    return std::max(1, tbb::this_task_arena::max_concurrency());
}

bool runTiles(const std::vector<Tile>& tiles, const TileRunOptions& options,
              const std::function<void(const Tile&)>& renderTile) {
    const int total = static_cast<int>(tiles.size());
    std::atomic<int> done{0};
    std::atomic<bool> cancelled{false};
    std::mutex progressMutex;

    tbb::task_arena arena(resolveThreadCount(options.threads));
    arena.execute([&] {
        // Grain 1 with the simple partitioner: one task per tile, so load balances by stealing.
        tbb::parallel_for(
            tbb::blocked_range<int>(0, total, 1),
            [&](const tbb::blocked_range<int>& range) {
                for (int i = range.begin(); i != range.end(); ++i) {
                    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) {
                        cancelled = true;
                        return;
                    }
                    renderTile(tiles[i]);
                    const int finished = ++done;
                    if (options.progress) {
                        std::lock_guard lock(progressMutex);
                        options.progress(finished, total);
                    }
                }
            },
            tbb::simple_partitioner());
    });
    return !cancelled && done == total;
}

}  // namespace versor
