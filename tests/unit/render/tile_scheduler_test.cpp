#include "renderer/render/tile_scheduler.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace versor {
namespace {

TEST(TileScheduler, TilesCoverEveryPixelExactlyOnce) {
    const int width = 37, height = 19;
    std::vector<int> hits(width * height, 0);
    for (const Tile& t : makeTiles(width, height, 8))
        for (int y = t.y0; y < t.y1; ++y)
            for (int x = t.x0; x < t.x1; ++x) ++hits[y * width + x];
    for (int h : hits) EXPECT_EQ(h, 1);
}

TEST(TileScheduler, RunsEveryTileAndReportsProgressInOrder) {
    const auto tiles = makeTiles(64, 64, 16);
    std::vector<std::atomic<int>> runs(tiles.size());
    std::vector<int> progress;
    TileRunOptions options;
    options.threads = 2;
    options.progress = [&](int done, int total) {
        EXPECT_EQ(total, static_cast<int>(tiles.size()));
        progress.push_back(done);
    };
    const bool complete = runTiles(tiles, options, [&](const Tile& t) { ++runs[&t - tiles.data()]; });
    EXPECT_TRUE(complete);
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
    ASSERT_EQ(progress.size(), tiles.size());
    for (size_t i = 0; i < progress.size(); ++i) EXPECT_EQ(progress[i], static_cast<int>(i + 1));
}

TEST(TileScheduler, CancelStopsBeforeAllTilesRun) {
    const auto tiles = makeTiles(256, 256, 8);
    std::atomic<bool> cancel{false};
    std::atomic<int> ran{0};
    TileRunOptions options;
    options.threads = 1;
    options.cancel = &cancel;
    const bool complete = runTiles(tiles, options, [&](const Tile&) {
        if (++ran == 3) cancel = true;
    });
    EXPECT_FALSE(complete);
    EXPECT_EQ(ran.load(), 3);
}

TEST(TileScheduler, ExceptionFromATileReachesTheCaller) {
    const auto tiles = makeTiles(16, 16, 4);
    EXPECT_THROW(runTiles(tiles, {},
                          [](const Tile& t) {
                              if (t.x0 == 4 && t.y0 == 8) throw std::runtime_error("tile failed");
                          }),
                 std::runtime_error);
}

TEST(TileScheduler, ResolvesZeroToAllHardwareThreads) {
    EXPECT_EQ(resolveThreadCount(3), 3);
    EXPECT_GE(resolveThreadCount(0), 1);
}

}  // namespace
}  // namespace versor
