#include "renderer/image/mip_pyramid.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace versor {

namespace {

// The weights with which m output texels average n input texels (m <= n) along one axis: output
// texel k covers [k n / m, (k + 1) n / m) of the input, and each input texel weighs the share of
// that interval it covers. In double, so the weights of a row sum to 1 within an ulp.
struct BoxTap {
    int first = 0;               // the first input texel it reads
    std::vector<double> weight;  // of input texels first, first + 1, ...
};

std::vector<BoxTap> boxTaps(int n, int m) {
    std::vector<BoxTap> taps(static_cast<std::size_t>(m));
    const double span = double(n) / double(m);
    for (int k = 0; k < m; ++k) {
        const double begin = k * span, end = (k + 1) * span;
        BoxTap& tap = taps[static_cast<std::size_t>(k)];
        tap.first = static_cast<int>(std::floor(begin));
        const int last = std::min(n - 1, static_cast<int>(std::ceil(end)) - 1);
        for (int i = tap.first; i <= last; ++i) {
            const double covered = std::min(end, double(i + 1)) - std::max(begin, double(i));
            tap.weight.push_back(covered / span);
        }
    }
    return taps;
}

// `level` averaged down to outWidth x outHeight: first along rows, then along columns.
MipLevel downsample(const MipLevel& level, int outWidth, int outHeight) {
    const std::vector<BoxTap> across = boxTaps(level.width, outWidth);
    const std::vector<BoxTap> down = boxTaps(level.height, outHeight);
    MipLevel narrow{outWidth, level.height, {}};
    narrow.texels.reserve(std::size_t(outWidth) * std::size_t(level.height));
    for (int j = 0; j < level.height; ++j)
        for (const BoxTap& tap : across) {
            double sum[4] = {0, 0, 0, 0};
            for (std::size_t t = 0; t < tap.weight.size(); ++t) {
                const Rgba& x = level.texel(tap.first + static_cast<int>(t), j);
                for (int c = 0; c < 4; ++c) sum[c] += tap.weight[t] * double(x[c]);
            }
            narrow.texels.push_back({float(sum[0]), float(sum[1]), float(sum[2]), float(sum[3])});
        }
    MipLevel out{outWidth, outHeight, {}};
    out.texels.reserve(std::size_t(outWidth) * std::size_t(outHeight));
    for (const BoxTap& tap : down)
        for (int i = 0; i < outWidth; ++i) {
            double sum[4] = {0, 0, 0, 0};
            for (std::size_t t = 0; t < tap.weight.size(); ++t) {
                const Rgba& x = narrow.texel(i, tap.first + static_cast<int>(t));
                for (int c = 0; c < 4; ++c) sum[c] += tap.weight[t] * double(x[c]);
            }
            out.texels.push_back({float(sum[0]), float(sum[1]), float(sum[2]), float(sum[3])});
        }
    return out;
}

}  // namespace

std::vector<MipLevel> buildMipPyramid(MipLevel full) {
    assert(full.width >= 1 && full.height >= 1 &&
           full.texels.size() == std::size_t(full.width) * std::size_t(full.height));
    std::vector<MipLevel> levels;
    levels.push_back(std::move(full));
    while (levels.back().width > 1 || levels.back().height > 1) {
        const MipLevel& last = levels.back();
        levels.push_back(downsample(last, std::max(1, last.width / 2), std::max(1, last.height / 2)));
    }
    return levels;
}

}  // namespace versor
