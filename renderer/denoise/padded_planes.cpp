#include "renderer/denoise/padded_planes.h"

#include <algorithm>

#include <tbb/parallel_for.h>

namespace versor {

PaddedPlanes::PaddedPlanes(const std::vector<const Plane*>& planes, int width, int height, int border)
    : m_width(width), m_height(height), m_border(border), m_stride(std::ptrdiff_t(width) + 2 * border) {
    // A plane a task: each is paged in by the thread that allocates it.
    m_planes.resize(planes.size());
    tbb::parallel_for(std::size_t(0), planes.size(), [&](std::size_t i) {
        m_planes[i].resize(std::size_t(m_stride) * std::size_t(height + 2 * border));
        copy(i, *planes[i]);
    });
}

void PaddedPlanes::copy(std::size_t index, const Plane& plane, float scale) {
    Plane& padded = m_planes[index];
    tbb::parallel_for(0, m_height + 2 * m_border, [&](int y) {
        const int sourceY = std::clamp(y - m_border, 0, m_height - 1);
        const float* source = plane.data() + std::size_t(sourceY) * std::size_t(m_width);
        float* row = padded.data() + std::size_t(y) * std::size_t(m_stride);
        for (int x = 0; x < m_border; ++x) row[x] = source[0] * scale;
        for (int x = 0; x < m_width; ++x) row[m_border + x] = source[x] * scale;
        for (int x = m_border + m_width; x < m_stride; ++x) row[x] = source[m_width - 1] * scale;
    });
}

}  // namespace versor
