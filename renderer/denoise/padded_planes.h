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

    /// Copies `plane` (width * height), each value times `scale`, over plane `index`: the
    /// memory is reused, which a new frame's worth of planes would have to be paged in again.
    void copy(std::size_t index, const Plane& plane, float scale = 1.0f);

    int border() const { return m_border; }
    /// Floats from one row to the next.
    std::ptrdiff_t rowStride() const { return m_stride; }
    /// Plane `index`'s value at (x, y), with -border <= x < width + border (likewise y).
    const float* at(std::size_t index, int x, int y) const {
        return m_planes[index].data() + (std::ptrdiff_t(y) + m_border) * m_stride + (x + m_border);
    }

private:
    int m_width;
    int m_height;
    int m_border;
    std::ptrdiff_t m_stride;
    std::vector<Plane> m_planes;
};

}  // namespace versor
