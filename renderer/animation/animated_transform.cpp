// AnimatedTransform's evaluation, and the choice of motion-blur time steps: the fewest uniform
// steps over the shutter for which no step turns more than kMaxMotionStepDegrees.
#include "renderer/animation/animated_transform.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "renderer/math/degrees.h"

namespace versor {
namespace {

// The rotation's path length sampled at kFineSteps + 1 uniform times over the shutter: 8
// samples per step at the most steps allowed, more at fewer steps.
constexpr int kFineSteps = 8 * (kMaxMotionSteps - 1);

// The frame of step i of n over [open, close]; the last is close itself.
double stepTime(double open, double close, int i, int n) {
    if (i == n - 1) return close;
    return open + i * ((close - open) / (n - 1));
}

struct FineSampling {
    std::vector<Quaternion> rotations;  // at the kFineSteps + 1 uniform times
    std::vector<double> cumulative;     // path length in radians from open to each of them
};

FineSampling sampleFinely(const AnimatedTransform& transform, double open, double close) {
    FineSampling fine;
    fine.rotations.reserve(kFineSteps + 1);
    fine.cumulative.reserve(kFineSteps + 1);
    double length = 0;
    for (int j = 0; j <= kFineSteps; ++j) {
        fine.rotations.push_back(transform.rotationAt(stepTime(open, close, j, kFineSteps + 1)));
        if (j > 0) length += angularDistance(fine.rotations[j - 1], fine.rotations[j]);
        fine.cumulative.push_back(length);
    }
    return fine;
}

// The widest step, in radians, of `n` uniform steps: each step's path runs from the rotation
// at its start through the fine samples strictly inside it to the rotation at its end.
double widestStep(const AnimatedTransform& transform, const FineSampling& fine, double open, double close, int n) {
    double widest = 0;
    Quaternion start = transform.rotationAt(open);
    for (int i = 0; i + 1 < n; ++i) {
        const Quaternion end = transform.rotationAt(stepTime(open, close, i + 1, n));
        // Step i covers fine positions i M / (n - 1) to (i + 1) M / (n - 1); a and b are the
        // first and last fine samples strictly inside (there are at least 7, as M / (n - 1) >= 8).
        const int a = i * kFineSteps / (n - 1) + 1;
        const int b = ((i + 1) * kFineSteps + n - 2) / (n - 1) - 1;
        const double turn = angularDistance(start, fine.rotations[a]) + (fine.cumulative[b] - fine.cumulative[a]) +
                            angularDistance(fine.rotations[b], end);
        widest = std::max(widest, turn);
        start = end;
    }
    return widest;
}

// `transform`'s parts at `frame`, composed with its parent's parts there (`parentParts`,
// null without a parent): at()'s one step, shared by the memoised evaluation.
TrsTransform placedAt(const AnimatedTransform& transform, double frame, const TrsTransform* parentParts) {
    const TrsTransform own{transform.translation.at(frame), transform.rotation.at(frame), transform.scale.at(frame),
                           transform.pivot};
    TrsTransform placed = parentParts ? composeTrs(*parentParts, own) : own;
    if (transform.dropsScale) placed.scale = {1, 1, 1};
    return placed;
}

}  // namespace

AnimatedTransform AnimatedTransform::constant(const TrsTransform& transform) {
    AnimatedTransform constant;
    constant.translation = VectorTrack(transform.translation);
    constant.rotation = RotationTrack(transform.rotation);
    constant.scale = VectorTrack(transform.scale);
    constant.pivot = transform.pivot;
    return constant;
}

TrsTransform AnimatedTransform::at(double frame) const {
    if (!parent) return placedAt(*this, frame, nullptr);
    const TrsTransform parentParts = parent->at(frame);
    return placedAt(*this, frame, &parentParts);
}

TrsTransform TransformsAtFrame::at(const AnimatedTransform& transform) {
    if (!transform.parent) return placedAt(transform, m_frame, nullptr);
    const AnimatedTransform* parent = transform.parent.get();
    auto found = m_parents.find(parent);
    if (found == m_parents.end()) found = m_parents.emplace(parent, at(*parent)).first;
    return placedAt(transform, m_frame, &found->second);
}

Quaternion AnimatedTransform::rotationAt(double frame) const {
    return parent ? normalize(parent->rotationAt(frame) * rotation.at(frame)) : rotation.at(frame);
}

bool AnimatedTransform::isConstant() const {
    return translation.isConstant() && rotation.isConstant() && scale.isConstant() && (!parent || parent->isConstant());
}

bool AnimatedTransform::rotationIsConstant() const {
    return rotation.isConstant() && (!parent || parent->rotationIsConstant());
}

MotionSampling sampleMotion(const AnimatedTransform& transform, double open, double close) {
    if (!std::isfinite(open) || !std::isfinite(close) || !(open < close))
        throw std::invalid_argument(
            fmt::format("motionSteps: expected finite shutter frames open < close, found {} and {}", open, close));
    MotionSampling result;
    int n = 2;
    if (!transform.rotationIsConstant()) {
        const FineSampling fine = sampleFinely(transform, open, close);
        // Within rounding of the limit counts as within it, so that exactly 90 degrees in 6
        // steps of 15 is not pushed to 7.
        const double limit = degreesToRadians(kMaxMotionStepDegrees) * (1.0 + 1e-9);
        // The step paths add up to at least the fine path (triangle inequality), so fewer than
        // its length / limit steps cannot all be within the limit: start the search there.
        const double lowerBound = std::ceil(fine.cumulative.back() / limit) + 1.0;
        n = static_cast<int>(std::clamp(lowerBound, 2.0, double(kMaxMotionSteps)));
        for (;; ++n) {
            const double widest = widestStep(transform, fine, open, close, n);
            result.maxStepDegrees = radiansToDegrees(widest);
            if (widest <= limit) break;
            if (n == kMaxMotionSteps) {
                result.capped = true;
                break;
            }
        }
    }
    result.steps.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) result.steps.push_back(transform.at(stepTime(open, close, i, n)));
    return result;
}

std::vector<TrsTransform> motionSteps(const AnimatedTransform& transform, double open, double close) {
    return sampleMotion(transform, open, close).steps;
}

}  // namespace versor
