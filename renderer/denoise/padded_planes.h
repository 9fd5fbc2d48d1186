// Planes with a border of replicated edge pixels, so that a loop over a window or a patch that
// reaches past the image's edge reads its nearest edge pixel without a branch.
#pragma once

#include <cstddef>
#include <vector>

#include "renderer/denoise/denoise_input.h"

namespace versor {

class PaddedPlanes {
public:
    /// Copies `planes` (each width * height) with `border` pixels of padding on every side.
    PaddedPlanes(const std::vector<const Plane*>& planes, int width, int height, int border);

    int border() const { return m_border; }
    /// Floats from one row to the next.
    std::ptrdiff_t rowStride() const { return m_stride; }
    /// Plane `index`'s value at (x, y), with -border <= x < width + border (likewise y).
    const float* at(std::size_t index, int x, int y) const {
        return m_planes[index].data() + (std::ptrdiff_t(y) + m_border) * m_stride + (x + m_border);
    }

private:
    int m_border;
    std::ptrdiff_t m_stride;
    std::vector<Plane> m_planes;
};

}  // namespace versor
