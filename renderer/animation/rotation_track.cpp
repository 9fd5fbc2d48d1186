// RotationTrack: checking and sign-chaining the keys once, what squad and Euler interpolation
// precompute, and evaluating the rotation at a frame by binary search for its segment.
#include "renderer/animation/rotation_track.h"

#include <fmt/format.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "renderer/animation/key_segment.h"
#include "renderer/core/error.h"

namespace versor {
namespace {

// How far from 1 a key's squared length may be: keys are unit by contract (the loader
// normalizes what users write), so this only tells a rounded unit quaternion from a bug.
constexpr double kUnitTolerance = 1e-9;

bool isValid(RotationInterpolation interpolation) {
    switch (interpolation) {
        case RotationInterpolation::Slerp:
        case RotationInterpolation::Nlerp:
        case RotationInterpolation::Squad:
        case RotationInterpolation::Step:
        case RotationInterpolation::Euler:
        case RotationInterpolation::CubicSpline: return true;
    }
    return false;
}

bool isValid(const EulerSequence& euler) {
    switch (euler.order) {
        case EulerOrder::XYZ:
        case EulerOrder::XZY:
        case EulerOrder::YXZ:
        case EulerOrder::YZX:
        case EulerOrder::ZXY:
        case EulerOrder::ZYX: break;
        default: return false;
    }
    return euler.convention == EulerConvention::Extrinsic || euler.convention == EulerConvention::Intrinsic;
}

// The key's rotation, checked to be unit. One that is unit to rounding keeps its bits, so the
// track returns exactly the caller's key at the key's frame; a slightly longer drift is removed.
Quaternion unitRotation(const RotationKey& key, std::size_t index) {
    const double n2 = lengthSquared(key.rotation);
    if (!isFinite(key.rotation) || !(std::abs(n2 - 1.0) <= kUnitTolerance))
        throw std::invalid_argument(
            fmt::format("RotationTrack: key {} (frame {}): expected a unit quaternion, found "
                        "{} (squared length {})",
                        index, key.frame, toString(key.rotation), n2));
    return std::abs(n2 - 1.0) <= 4.0 * DBL_EPSILON ? key.rotation : normalize(key.rotation);
}

void checkFrames(const std::vector<RotationKey>& keys) {
    if (keys.empty()) throw std::invalid_argument("RotationTrack: expected at least one key, found none");
    for (std::size_t i = 0; i < keys.size(); ++i) {
        if (!std::isfinite(keys[i].frame))
            throw std::invalid_argument(
                fmt::format("RotationTrack: key {}: expected a finite frame, found {}", i, keys[i].frame));
        if (i > 0 && !(keys[i - 1].frame < keys[i].frame))
            throw std::invalid_argument(
                fmt::format("RotationTrack: key {}: expected a frame after key {}'s {}, found {}", i, i - 1,
                            keys[i - 1].frame, keys[i].frame));
        if (const auto& e = keys[i].eulerRadians;
            e && !(std::isfinite(e->x) && std::isfinite(e->y) && std::isfinite(e->z)))
            throw std::invalid_argument(
                fmt::format("RotationTrack: key {} (frame {}): expected finite Euler angles, "
                            "found ({}, {}, {})",
                            i, keys[i].frame, e->x, e->y, e->z));
    }
}

// angle + 2 pi k, the one within pi of `reference`.
double unwrapNear(double angle, double reference) {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    return angle + kTwoPi * std::round((reference - angle) / kTwoPi);
}

bool sameAngles(const EulerAngles& a, const EulerAngles& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

}  // namespace

std::string_view toString(RotationInterpolation interpolation) {
    switch (interpolation) {
        case RotationInterpolation::Slerp: return "slerp";
        case RotationInterpolation::Nlerp: return "nlerp";
        case RotationInterpolation::Squad: return "squad";
        case RotationInterpolation::Step: return "step";
        case RotationInterpolation::Euler: return "euler";
        case RotationInterpolation::CubicSpline: return "cubicspline";
    }
    return "?";
}

RotationTrack::RotationTrack(const Quaternion& constant)
    : RotationTrack({RotationKey{0.0, constant, std::nullopt}}, RotationInterpolation::Slerp) {}

RotationTrack::RotationTrack(std::vector<RotationKey> keys, RotationInterpolation interpolation, RotationPath path,
                             EulerSequence euler)
    : m_keys(std::move(keys)), m_interpolation(interpolation), m_path(path), m_euler(euler) {
    if (!isValid(interpolation))
        throw std::invalid_argument(
            fmt::format("RotationTrack: unknown interpolation {}", static_cast<int>(interpolation)));
    if (path != RotationPath::Shortest && path != RotationPath::Long)
        throw std::invalid_argument(fmt::format("RotationTrack: unknown path {}", static_cast<int>(path)));
    if (path == RotationPath::Long && interpolation != RotationInterpolation::Slerp)
        throw std::invalid_argument("RotationTrack: RotationPath::Long needs Slerp interpolation");
    if (!isValid(euler))
        throw std::invalid_argument(fmt::format("RotationTrack: unknown Euler sequence (order {}, convention {})",
                                                static_cast<int>(euler.order), static_cast<int>(euler.convention)));
    checkFrames(m_keys);
    for (std::size_t i = 0; i < m_keys.size(); ++i) {
        Quaternion q = unitRotation(m_keys[i], i);
        // Onto the previous key's hemisphere, so every segment starts where the one before
        // ended. Long slerp chooses the far arc from a . b itself; flipping would not change
        // its motion, so its keys are kept as given.
        if (path == RotationPath::Shortest && i > 0 && dot(q, m_keys[i - 1].rotation) < 0) q = -q;
        m_keys[i].rotation = q;
    }
    precompute();
}

RotationTrack::RotationTrack(std::vector<RotationKey> keys, std::vector<QuaternionTangents> tangents)
    : m_keys(std::move(keys)), m_interpolation(RotationInterpolation::CubicSpline), m_tangents(std::move(tangents)) {
    checkFrames(m_keys);
    if (m_tangents.size() != m_keys.size())
        throw std::invalid_argument(fmt::format("RotationTrack: expected {} tangent pairs, one per key, found {}",
                                                m_keys.size(), m_tangents.size()));
    for (std::size_t i = 0; i < m_keys.size(); ++i) {
        m_keys[i].rotation = unitRotation(m_keys[i], i);
        if (!isFinite(m_tangents[i].in) || !isFinite(m_tangents[i].out))
            throw std::invalid_argument(fmt::format("RotationTrack: key {}: expected finite tangents", i));
    }
    precompute();
}

void RotationTrack::precompute() {
    if (m_interpolation == RotationInterpolation::Squad) {
        std::vector<Quaternion> rotations;
        rotations.reserve(m_keys.size());
        for (const RotationKey& key : m_keys) rotations.push_back(key.rotation);
        m_squad = squadControlPoints(rotations);
    }
    if (m_interpolation == RotationInterpolation::Euler) {
        m_eulerRadians.reserve(m_keys.size());
        for (std::size_t i = 0; i < m_keys.size(); ++i) {
            if (m_keys[i].eulerRadians) {
                // As the user wrote them: 0 to 360 degrees is meant as a full turn.
                m_eulerRadians.push_back(*m_keys[i].eulerRadians);
                continue;
            }
            // Derived angles lie in [-pi, pi]; unwrapping each onto the previous key's keeps a
            // 170 to -170 degree pair from turning 340 degrees the long way.
            EulerAngles a = toEuler(m_keys[i].rotation, m_euler.order, m_euler.convention);
            if (i > 0) {
                const EulerAngles& previous = m_eulerRadians.back();
                a = {unwrapNear(a.x, previous.x), unwrapNear(a.y, previous.y), unwrapNear(a.z, previous.z)};
            }
            m_eulerRadians.push_back(a);
        }
    }
    // A Long segment turns the far way even between equal keys (a full turn), so only one key
    // makes a Long track constant.
    m_constant = m_keys.size() == 1;
    if (!m_constant && m_path == RotationPath::Shortest) {
        m_constant = true;
        for (std::size_t i = 1; i < m_keys.size() && m_constant; ++i) {
            m_constant = m_keys[i].rotation == m_keys[0].rotation;
            if (m_interpolation == RotationInterpolation::Euler)
                m_constant = m_constant && sameAngles(m_eulerRadians[i], m_eulerRadians[0]);
        }
        const Quaternion zero{0, 0, 0, 0};
        for (std::size_t i = 0; i < m_tangents.size() && m_constant; ++i)
            m_constant = m_tangents[i].in == zero && m_tangents[i].out == zero;
    }
}

Quaternion RotationTrack::keyValue(std::size_t i) const {
    // An Euler track's value at a key is the composition of the key's (unwrapped) angles, so
    // that its quaternions run on continuously through the key.
    if (m_interpolation == RotationInterpolation::Euler)
        return normalize(quaternionFromEuler(m_eulerRadians[i], m_euler.order, m_euler.convention));
    return m_keys[i].rotation;
}

Quaternion RotationTrack::at(double frame) const {
    if (!std::isfinite(frame))
        throw MathError(fmt::format("RotationTrack::at: expected a finite frame, found {}", frame));
    if (m_constant || frame <= m_keys.front().frame) return keyValue(0);
    if (frame >= m_keys.back().frame) return keyValue(m_keys.size() - 1);

    // The clamps above leave the segment's first key in [0, size - 2].
    const auto [i, u] = keySegmentAt(std::span<const RotationKey>(m_keys), frame);
    if (m_interpolation == RotationInterpolation::Step) return m_keys[i].rotation;

    // u is exactly 0 at f[i], and x / x = 1 at f[i + 1]. At the ends the key itself is returned,
    // not an interpolant that rounds near it.
    if (u == 0.0) return keyValue(i);
    if (u == 1.0) return keyValue(i + 1);
    const Quaternion& a = m_keys[i].rotation;
    const Quaternion& b = m_keys[i + 1].rotation;
    switch (m_interpolation) {
        case RotationInterpolation::Slerp:
            // A hold between equal keys returns the key, bit for bit, at every frame.
            if (m_path == RotationPath::Shortest && a == b) return a;
            // versor::slerp measures the angle by chords (|b - a| and |b + a|), which are
            // accurate at every angle, so it has no nearly-equal fallback to nlerp; it decides
            // the arc (b or -b, by the sign of a . b and the path) before anything else, so the
            // chained signs here and the path alone choose the way round.
            return slerp(a, b, u, m_path);
        case RotationInterpolation::Nlerp:
            if (a == b) return a;
            return nlerp(a, b, u);
        case RotationInterpolation::Squad: return squad(m_squad, i, u);
        case RotationInterpolation::Euler: {
            const EulerAngles& e0 = m_eulerRadians[i];
            const EulerAngles& e1 = m_eulerRadians[i + 1];
            const EulerAngles e{std::lerp(e0.x, e1.x, u), std::lerp(e0.y, e1.y, u), std::lerp(e0.z, e1.z, u)};
            return normalize(quaternionFromEuler(e, m_euler.order, m_euler.convention));
        }
        case RotationInterpolation::CubicSpline: {
            const double length = m_keys[i + 1].frame - m_keys[i].frame;
            const auto [h01, h10, h11] = hermiteBasis(u);
            const Quaternion p =
                (1.0 - h01) * a + (h10 * length) * m_tangents[i].out + h01 * b + (h11 * length) * m_tangents[i + 1].in;
            const double n2 = lengthSquared(p);
            return n2 > 0.0 && std::isfinite(n2) ? p / std::sqrt(n2) : a;
        }
        case RotationInterpolation::Step: break;
    }
    return m_keys[i].rotation;
}

bool RotationTrack::isConstant() const { return m_constant; }

}  // namespace versor
