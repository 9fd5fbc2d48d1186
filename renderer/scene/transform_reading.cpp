// Reading rotations, colours and translation/rotation/scale keys.
#include <cmath>

#include <fmt/format.h>

#include "renderer/math/degrees.h"
#include "renderer/math/euler_angles.h"
#include "renderer/math/quaternion.h"
#include "renderer/scene/scene_reading.h"

namespace versor {

namespace {

// A quaternion written by the user is normalized, with a warning when that changes it by more
// than rounding (a hand-typed [0, 0.7071, 0, 0.7071] is accepted silently).
constexpr double kUnitLengthTolerance = 1e-6;

Quaternion readQuaternion(const JsonNode& node) {
    const auto q = node.numbers<4>("a quaternion [x, y, z, w] of 4 numbers");
    const Quaternion quaternion{q[0], q[1], q[2], q[3]};
    const double len = length(quaternion);
    if (len == 0.0) throw node.error("a quaternion of length 0 is not a rotation; the identity is [0, 0, 0, 1]");
    if (std::abs(len - 1.0) > kUnitLengthTolerance)
        node.warn(
            fmt::format("quaternion has length {:.6g}, not 1; normalized to {}", len, toString(normalize(quaternion))));
    return normalize(quaternion);
}

Vec3 readAxis(const JsonNode& node) {
    const Vec3 axis = node.vec3("an axis [x, y, z] of 3 numbers");
    if (length(axis) == 0.0) throw node.error("a rotation axis must not be the zero vector");
    return axis;
}

Quaternion readAxisAngle(const JsonNode& node) {
    const Vec3 axis = readAxis(node.required("axis"));
    const bool hasDegrees = node.has("angle"), hasRadians = node.has("angle_rad");
    if (hasDegrees == hasRadians)
        throw node.error("an axis-angle rotation needs exactly one of \"angle\" (degrees) and \"angle_rad\"");
    return hasDegrees ? quaternionFromAxisAngleDegrees(axis, node.required("angle").number())
                      : quaternionFromAxisAngle(axis, node.required("angle_rad").number());
}

WrittenRotation readEuler(const JsonNode& node) {
    const bool hasDegrees = node.has("euler"), hasRadians = node.has("euler_rad");
    if (hasDegrees == hasRadians)
        throw node.error("an Euler rotation needs exactly one of \"euler\" (degrees) and \"euler_rad\"");
    const JsonNode angles = node.required(hasDegrees ? "euler" : "euler_rad");
    const Vec3 a = angles.vec3("Euler angles [about x, about y, about z] of 3 numbers");
    EulerSequence sequence;
    if (const auto o = node.optional("order")) sequence.order = readEulerOrder(*o);
    if (const auto c = node.optional("convention")) sequence.convention = readEulerConvention(*c);
    const EulerAngles angleSet{a.x, a.y, a.z};
    WrittenRotation written;
    written.rotation = hasDegrees ? quaternionFromEulerDegrees(angleSet, sequence.order, sequence.convention)
                                  : quaternionFromEuler(angleSet, sequence.order, sequence.convention);
    written.eulerRadians =
        hasDegrees ? EulerAngles{degreesToRadians(a.x), degreesToRadians(a.y), degreesToRadians(a.z)} : angleSet;
    written.eulerSequence = sequence;
    return written;
}

}  // namespace

EulerOrder readEulerOrder(const JsonNode& node) {
    return node.enumeration<EulerOrder>({{"XYZ", EulerOrder::XYZ},
                                         {"XZY", EulerOrder::XZY},
                                         {"YXZ", EulerOrder::YXZ},
                                         {"YZX", EulerOrder::YZX},
                                         {"ZXY", EulerOrder::ZXY},
                                         {"ZYX", EulerOrder::ZYX}});
}

EulerConvention readEulerConvention(const JsonNode& node) {
    return node.enumeration<EulerConvention>(
        {{"extrinsic", EulerConvention::Extrinsic}, {"intrinsic", EulerConvention::Intrinsic}});
}

Quaternion readRotation(const JsonNode& node) { return readWrittenRotation(node).rotation; }

WrittenRotation readWrittenRotation(const JsonNode& node) {
    if (node.isArray()) return {readQuaternion(node), std::nullopt, {}};
    if (!node.isObject())
        throw node.expected(
            "a rotation: a quaternion [x, y, z, w], {\"axis\": [x, y, z], \"angle\": degrees} or "
            "{\"euler\": [x, y, z], \"order\": \"XYZ\"}");
    if (node.has("quaternion")) {
        node.allowKeys({"quaternion"});
        return {readQuaternion(node.required("quaternion")), std::nullopt, {}};
    }
    if (node.has("axis")) {
        node.allowKeys({"axis", "angle", "angle_rad"});
        return {readAxisAngle(node), std::nullopt, {}};
    }
    if (node.has("euler") || node.has("euler_rad")) {
        node.allowKeys({"euler", "euler_rad", "order", "convention"});
        return readEuler(node);
    }
    node.allowKeys({"quaternion", "axis", "angle", "angle_rad", "euler", "euler_rad", "order", "convention"});
    throw node.error("a rotation object needs \"quaternion\", \"axis\" (with \"angle\") or \"euler\"");
}

Rgb readColor(const JsonNode& node, bool reflectance) {
    const Vec3 c =
        node.vec3(reflectance ? "a colour [r, g, b] of 3 numbers in [0, 1]" : "a colour [r, g, b] of 3 numbers >= 0");
    const double limit = reflectance ? 1.0 : 3.0e38;
    for (int i = 0; i < 3; ++i) {
        if (!(c[i] >= 0.0 && c[i] <= limit)) {
            throw node.element(static_cast<std::size_t>(i))
                .expected(reflectance ? "a reflectance in [0, 1] (more would create energy)" : "a value >= 0");
        }
    }
    return Rgb(c);
}

Vec3 readScale(const JsonNode& node, bool allowZero) {
    const Vec3 scale = node.isNumber() ? Vec3{node.number(), node.number(), node.number()}
                                       : node.vec3("a scale: one number, or [x, y, z] per axis");
    if (!allowZero)
        for (int i = 0; i < 3; ++i)
            if (scale[i] == 0.0)
                throw node.error(
                    "a scale of 0 flattens the object to nothing for good (its matrix has no inverse); "
                    "only an animated scale may pass through 0");
    return scale;
}

}  // namespace versor
