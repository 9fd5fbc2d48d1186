#include "renderer/denoise/padded_planes.h"

#include <algorithm>

namespace versor {

PaddedPlanes::PaddedPlanes(const std::vector<const Plane*>& planes, int width, int height, int border)
    : m_border(border), m_stride(std::ptrdiff_t(width) + 2 * border) {
    const int paddedHeight = height + 2 * border;
    for (const Plane* plane : planes) {
        Plane& padded = m_planes.emplace_back(std::size_t(m_stride) * std::size_t(paddedHeight));
        for (int y = 0; y < paddedHeight; ++y) {
            const int sourceY = std::clamp(y - border, 0, height - 1);
            const float* source = plane->data() + std::size_t(sourceY) * std::size_t(width);
            float* row = padded.data() + std::size_t(y) * std::size_t(m_stride);
            for (int x = 0; x < m_stride; ++x) row[x] = source[std::clamp(x - border, 0, width - 1)];
        }
    }
}

}  // namespace versor
