// VectorTrack: checking the keys once, finding a frame's segment by binary search, and the
// interpolants (linear, step, cubic Hermite with Catmull-Rom or given tangents).
#include "renderer/animation/vector_track.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "renderer/animation/key_segment.h"
#include "renderer/core/error.h"

namespace versor {
namespace {

Vec3 lerp(const Vec3& a, const Vec3& b, double t) {
    // std::lerp is exact at t = 0 and t = 1 and returns a itself when a == b, so a hold
    // between two equal keys stays bit-identical and the keys are reached exactly.
    return {std::lerp(a.x, b.x, t), std::lerp(a.y, b.y, t), std::lerp(a.z, b.z, t)};
}

void checkKeys(const std::vector<VectorKey>& keys, VectorInterpolation interpolation) {
    if (keys.empty()) throw std::invalid_argument("VectorTrack: expected at least one key, found none");
    switch (interpolation) {
        case VectorInterpolation::Linear:
        case VectorInterpolation::Step:
        case VectorInterpolation::Smooth:
        case VectorInterpolation::CubicSpline: break;
        default:
            throw std::invalid_argument(
                fmt::format("VectorTrack: unknown interpolation {}", static_cast<int>(interpolation)));
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const VectorKey& key = keys[i];
        if (!std::isfinite(key.frame))
            throw std::invalid_argument(
                fmt::format("VectorTrack: key {}: expected a finite frame, found {}", i, key.frame));
        if (!isFinite(key.value))
            throw std::invalid_argument(
                fmt::format("VectorTrack: key {} (frame {}): expected a finite value, found "
                            "({}, {}, {})",
                            i, key.frame, key.value.x, key.value.y, key.value.z));
        if (i > 0 && !(keys[i - 1].frame < key.frame))
            throw std::invalid_argument(fmt::format("VectorTrack: key {}: expected a frame after key {}'s {}, found {}",
                                                    i, i - 1, keys[i - 1].frame, key.frame));
    }
}

}  // namespace

VectorTrack::VectorTrack(const Vec3& constant) : VectorTrack({VectorKey{0.0, constant}}, VectorInterpolation::Linear) {}

VectorTrack::VectorTrack(std::vector<VectorKey> keys, VectorInterpolation interpolation)
    : m_keys(std::move(keys)), m_interpolation(interpolation) {
    checkKeys(m_keys, m_interpolation);
    m_constant = std::all_of(m_keys.begin(), m_keys.end(),
                             [&](const VectorKey& key) { return key.value == m_keys.front().value; });
    if (m_interpolation == VectorInterpolation::Smooth && m_keys.size() > 1) {
        // Catmull-Rom tangents in value per frame: central differences over the two
        // neighbouring keys inside, one-sided differences at the two ends.
        const std::size_t last = m_keys.size() - 1;
        m_tangents.resize(m_keys.size());
        for (std::size_t i = 0; i <= last; ++i) {
            const VectorKey& before = m_keys[i == 0 ? 0 : i - 1];
            const VectorKey& after = m_keys[i == last ? last : i + 1];
            m_tangents[i] = (after.value - before.value) / (after.frame - before.frame);
        }
    }
}

VectorTrack::VectorTrack(std::vector<VectorKey> keys, std::vector<VectorTangents> tangents)
    : m_keys(std::move(keys)), m_interpolation(VectorInterpolation::CubicSpline) {
    checkKeys(m_keys, m_interpolation);
    if (tangents.size() != m_keys.size())
        throw std::invalid_argument(fmt::format("VectorTrack: expected {} tangent pairs, one per key, found {}",
                                                m_keys.size(), tangents.size()));
    const Vec3 zero{0, 0, 0};
    m_constant = true;
    for (std::size_t i = 0; i < tangents.size(); ++i) {
        if (!isFinite(tangents[i].in) || !isFinite(tangents[i].out))
            throw std::invalid_argument(fmt::format("VectorTrack: key {}: expected finite tangents", i));
        m_inTangents.push_back(tangents[i].in);
        m_tangents.push_back(tangents[i].out);
        m_constant = m_constant && m_keys[i].value == m_keys.front().value &&
                     (m_keys.size() == 1 || (tangents[i].in == zero && tangents[i].out == zero));
    }
}

Vec3 VectorTrack::at(double frame) const {
    if (!std::isfinite(frame))
        throw MathError(fmt::format("VectorTrack::at: expected a finite frame, found {}", frame));
    if (m_constant || frame <= m_keys.front().frame) return m_keys.front().value;
    if (frame >= m_keys.back().frame) return m_keys.back().value;

    // The clamps above leave the segment's first key in [0, size - 2].
    const auto [i, u] = keySegmentAt(std::span<const VectorKey>(m_keys), frame);
    const VectorKey& k0 = m_keys[i];
    const VectorKey& k1 = m_keys[i + 1];
    if (m_interpolation == VectorInterpolation::Step || frame == k0.frame) return k0.value;
    const double length = k1.frame - k0.frame;
    if (m_interpolation == VectorInterpolation::Linear) return lerp(k0.value, k1.value, u);

    // Cubic Hermite on [0, 1] with the tangents scaled from per frame to per segment:
    //     p(u) = h00 p0 + h10 L m0 + h01 p1 + h11 L m1
    // with h00 = 1 - h01, so p(u) = lerp(p0, p1, h01) + L (h10 m0 + h11 m1); h10 and h11 vanish
    // at both ends and h01 runs from 0 to 1, so the keys are met exactly.
    const auto [h01, h10, h11] = hermiteBasis(u);
    const Vec3& arriving =
        m_interpolation == VectorInterpolation::CubicSpline ? m_inTangents[i + 1] : m_tangents[i + 1];
    return lerp(k0.value, k1.value, h01) + length * (h10 * m_tangents[i] + h11 * arriving);
}

bool VectorTrack::isConstant() const { return m_constant; }

}  // namespace versor
