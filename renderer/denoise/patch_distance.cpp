#include "renderer/denoise/patch_distance.h"

#include <algorithm>
#include <cassert>

namespace versor {

namespace {

// One channel's d (see the header) for guide values gp, gq and variances vp, vq. Branch-free
// selects, so that the row loop vectorises; the division a lane with vp + vq = 0 computes is
// discarded.
inline float channelDistance(float gp, float gq, float vp, float vq) {
    const float difference = gp - gq;
    const float excess = difference * difference - (vp + std::min(vp, vq));
    const float noise = vp + vq;
    const float noiseFree = excess > 0.0f ? kMaxPixelDistance : 0.0f;
    const float distance = noise > 0.0f ? excess / noise : noiseFree;
    return std::min(distance, kMaxPixelDistance);
}

// The pixel distances d(p, p + (dx, dy)) of `count` pixels of a row from (x, y) rightwards.
void rowDistances(const PaddedPlanes& guide, int x, int y, int dx, int dy, int count, float* out) {
    const float* p[kGuidePlanes];
    const float* q[kGuidePlanes];
    for (int plane = 0; plane < kGuidePlanes; ++plane) {
        p[plane] = guide.at(plane, x, y);
        q[plane] = guide.at(plane, x + dx, y + dy);
    }
    for (int i = 0; i < count; ++i) {
        const float sum = channelDistance(p[0][i], q[0][i], p[3][i], q[3][i]) +
                          channelDistance(p[1][i], q[1][i], p[4][i], q[4][i]) +
                          channelDistance(p[2][i], q[2][i], p[5][i], q[5][i]);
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

void centrePatchDistances(const PaddedPlanes& guide, int x, int y, int windowRadius, int patchRadius,
                          std::vector<float>& distances) {
    assert(guide.border() >= windowRadius + patchRadius);
    const int side = 2 * windowRadius + 1;
    const int patchSide = 2 * patchRadius + 1;
    const float patchArea = float(patchSide * patchSide);
    distances.resize(std::size_t(side) * std::size_t(side));
    std::vector<float> row(static_cast<std::size_t>(patchSide));
    for (int dy = -windowRadius; dy <= windowRadius; ++dy) {
        for (int dx = -windowRadius; dx <= windowRadius; ++dx) {
            float sum = 0.0f;
            for (int o = -patchRadius; o <= patchRadius; ++o) {
                rowDistances(guide, x - patchRadius, y + o, dx, dy, patchSide, row.data());
                sum += patchRowSum(&row[patchRadius], patchRadius);
            }
            distances[std::size_t((dy + windowRadius) * side + (dx + windowRadius))] = sum / patchArea;
        }
    }
}

}  // namespace versor
