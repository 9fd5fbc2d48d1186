#include "renderer/denoise/patch_distance.h"

#include <algorithm>
#include <cassert>
#include <cstdint>

#include "renderer/denoise/pixel_distance.h"
#include "renderer/denoise/vector_clones.h"

namespace versor {

namespace {

// The pixel distances d(p, p + (dx, dy)) of `count` pixels of a row from (x, y) rightwards.
VERSOR_VECTOR_CLONES void rowDistances(const PaddedPlanes& guide, int x, int y, int dx, int dy, int count,
                                       float* __restrict out) {
    const float* __restrict pr = guide.at(0, x, y);
    const float* __restrict pg = guide.at(1, x, y);
    const float* __restrict pb = guide.at(2, x, y);
    const float* __restrict vr = guide.at(3, x, y);
    const float* __restrict vg = guide.at(4, x, y);
    const float* __restrict vb = guide.at(5, x, y);
    const float* __restrict qr = guide.at(0, x + dx, y + dy);
    const float* __restrict qg = guide.at(1, x + dx, y + dy);
    const float* __restrict qb = guide.at(2, x + dx, y + dy);
    const float* __restrict wr = guide.at(3, x + dx, y + dy);
    const float* __restrict wg = guide.at(4, x + dx, y + dy);
    const float* __restrict wb = guide.at(5, x + dx, y + dy);
    for (int i = 0; i < count; ++i) {
        const float sum = channelDistance(pr[i], qr[i], vr[i], wr[i]) + channelDistance(pg[i], qg[i], vg[i], wg[i]) +
                          channelDistance(pb[i], qb[i], vb[i], wb[i]);
        out[i] = sum * (1.0f / 3.0f);
    }
}

// The sum of the patch's row of distances centred on row[i]: in the same order for the block
// and the single centre, so that both give the same bits.
inline float patchRowSum(const float* row, int patchRadius) {
    float sum = 0.0f;
    for (int o = -patchRadius; o <= patchRadius; ++o) sum += row[o];
    return sum;
}

}  // namespace

void blockPatchDistances(const PaddedPlanes& guide, const CentreBlock& block, int windowRadius, int patchRadius,
                         std::vector<float>& distances) {
    assert(guide.border() >= windowRadius + patchRadius && !block.xs.empty() && !block.ys.empty());
    const int side = 2 * windowRadius + 1;
    const int offsets = side * side;
    const int columns = int(block.xs.size());
    const int firstX = block.xs.front() - patchRadius;
    const int rowLength = block.xs.back() + patchRadius + 1 - firstX;
    const int firstY = block.ys.front() - patchRadius;
    const int rows = block.ys.back() + patchRadius + 1 - firstY;
    const float patchArea = float((2 * patchRadius + 1) * (2 * patchRadius + 1));
    distances.resize(block.size() * std::size_t(offsets));
    std::vector<float> row(static_cast<std::size_t>(rowLength));
    // rowSums[r * columns + i]: the patch row sum of column xs[i] in row firstY + r.
    std::vector<float> rowSums(std::size_t(rows) * std::size_t(columns));
    for (int dy = -windowRadius; dy <= windowRadius; ++dy) {
        for (int dx = -windowRadius; dx <= windowRadius; ++dx) {
            for (int r = 0; r < rows; ++r) {
                rowDistances(guide, firstX, firstY + r, dx, dy, rowLength, row.data());
                for (int i = 0; i < columns; ++i)
                    rowSums[std::size_t(r) * columns + i] = patchRowSum(&row[block.xs[i] - firstX], patchRadius);
            }
            const int offset = (dy + windowRadius) * side + (dx + windowRadius);
            for (std::size_t j = 0; j < block.ys.size(); ++j) {
                const int centreRow = block.ys[j] - firstY;
                for (int i = 0; i < columns; ++i) {
                    float sum = 0.0f;
                    for (int o = -patchRadius; o <= patchRadius; ++o)
                        sum += rowSums[std::size_t(centreRow + o) * columns + i];
                    distances[(j * columns + i) * offsets + offset] = sum / patchArea;
                }
            }
        }
    }
}

void scatteredPatchDistances(const PaddedPlanes& guide, const std::vector<std::array<int, 2>>& centres,
                             int windowRadius, int patchRadius, std::vector<float>& distances) {
    assert(guide.border() >= windowRadius + patchRadius && !centres.empty());
    const int side = 2 * windowRadius + 1;
    const std::size_t offsets = std::size_t(side) * std::size_t(side);
    const float patchArea = float((2 * patchRadius + 1) * (2 * patchRadius + 1));
    int firstX = centres[0][0], lastX = firstX, firstY = centres[0][1], lastY = firstY;
    for (const auto& [x, y] : centres) {
        firstX = std::min(firstX, x), lastX = std::max(lastX, x);
        firstY = std::min(firstY, y), lastY = std::max(lastY, y);
    }
    firstX -= patchRadius;
    firstY -= patchRadius;
    const int rowLength = lastX + patchRadius + 1 - firstX;
    const int rows = lastY + patchRadius + 1 - firstY;
    // Only the pixels some patch covers are computed: per row, the runs of them.
    std::vector<std::uint8_t> needed(std::size_t(rows) * std::size_t(rowLength), 0);
    for (const auto& [x, y] : centres)
        for (int oy = -patchRadius; oy <= patchRadius; ++oy)
            std::fill_n(&needed[std::size_t(y + oy - firstY) * rowLength + std::size_t(x - patchRadius - firstX)],
                        2 * patchRadius + 1, std::uint8_t(1));
    struct Run {
        int row, start, length;
    };
    std::vector<Run> runs;
    for (int r = 0; r < rows; ++r) {
        const std::uint8_t* row = &needed[std::size_t(r) * rowLength];
        for (int x = 0; x < rowLength;) {
            if (!row[x]) {
                ++x;
                continue;
            }
            const int start = x;
            while (x < rowLength && row[x]) ++x;
            runs.push_back({r, start, x - start});
        }
    }
    std::vector<float> region(std::size_t(rows) * std::size_t(rowLength));
    distances.resize(centres.size() * offsets);
    for (int dy = -windowRadius; dy <= windowRadius; ++dy) {
        for (int dx = -windowRadius; dx <= windowRadius; ++dx) {
            for (const Run& run : runs)
                rowDistances(guide, firstX + run.start, firstY + run.row, dx, dy, run.length,
                             &region[std::size_t(run.row) * rowLength + std::size_t(run.start)]);
            const std::size_t offset = std::size_t((dy + windowRadius) * side + (dx + windowRadius));
            for (std::size_t i = 0; i < centres.size(); ++i) {
                const int column = centres[i][0] - firstX;
                float sum = 0.0f;
                for (int o = -patchRadius; o <= patchRadius; ++o)
                    sum +=
                        patchRowSum(&region[std::size_t(centres[i][1] + o - firstY) * rowLength + column], patchRadius);
                distances[i * offsets + offset] = sum / patchArea;
            }
        }
    }
}

}  // namespace versor
