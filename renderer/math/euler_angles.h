// Euler angles (the six Tait-Bryan orders, extrinsic and intrinsic) to and from quaternions.
// The conventions of the rotation library are stated in quaternion.h.
//
// Angles are stored per axis: EulerAngles{x, y, z} holds the angle about X, about Y and about
// Z; the order says in which sequence the three turns are made, the convention about which
// axes:
// - Extrinsic ABC (fixed axes): turn about the world axis A first, then about the world axis
//   B, then about the world axis C:  q = qC * qB * qA  (M = MC * MB * MA).
//   E.g. extrinsic XYZ: q = qz * qy * qx.
// - Intrinsic ABC (body axes): turn about A, then about the body's (already turned) B, then
//   about the body's twice-turned C:  q = qA * qB * qC.
// Hence intrinsic ABC equals extrinsic CBA with the same per-axis angles: intrinsic ZYX (yaw,
// pitch, roll) is extrinsic XYZ. Here qX(a) is the turn by a about +X, right-handed.
//
// From a quaternion, the angle about the order's middle axis is in [-pi/2, pi/2] and the
// other two are in [-pi, pi]. At gimbal lock (the middle angle is +-90 degrees, so the first
// and third axes line up and only their sum or difference is determined), the answer is
// defined as: the middle angle is exactly +-pi/2, the angle about the order's THIRD axis is 0
// and the order's first axis takes the whole remaining turn. Lock is declared when the cosine
// of the middle angle is below kGimbalLockCosine, which is at the rounding noise of a matrix
// entry; nearer to lock than that the individual angles carry no information.
#pragma once

#include <string_view>

#include "renderer/math/quaternion.h"

namespace versor {

/// The sequence of axes of a Tait-Bryan rotation (all three axes distinct).
enum class EulerOrder { XYZ, XZY, YXZ, YZX, ZXY, ZYX };

/// Every order, in declaration order (for listing them, as `versor inspect --euler` does).
inline constexpr EulerOrder kEulerOrders[] = {EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ,
                                              EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX};

/// Whether an Euler sequence turns about the fixed world axes or about the turning body's.
enum class EulerConvention { Extrinsic, Intrinsic };

/// Angles about the X, Y and Z axes (radians or degrees, as the function taking them says).
struct EulerAngles {
    double x = 0;  ///< angle about the X axis
    double y = 0;  ///< angle about the Y axis
    double z = 0;  ///< angle about the Z axis
};

/// Below this cosine of the middle angle, toEuler treats the rotation as gimbal-locked.
inline constexpr double kGimbalLockCosine = 1e-14;

/// The rotation of the three turns, angles in radians. A non-finite angle is a MathError.
Quaternion quaternionFromEuler(const EulerAngles& radians, EulerOrder order, EulerConvention convention);

/// As quaternionFromEuler with angles in degrees; each turn is exact at multiples of 90.
Quaternion quaternionFromEulerDegrees(const EulerAngles& degrees, EulerOrder order, EulerConvention convention);

/// Euler angles in radians of the rotation q (q need not be unit; q and -q give the same
/// angles), with the ranges and the gimbal-lock answer in this file's header comment. Zero or
/// non-finite q is a MathError.
EulerAngles toEuler(const Quaternion& q, EulerOrder order, EulerConvention convention);

/// As toEuler, in degrees.
EulerAngles toEulerDegrees(const Quaternion& q, EulerOrder order, EulerConvention convention);

/// "XYZ", "XZY", ...
std::string_view toString(EulerOrder order);

/// "extrinsic" or "intrinsic", as scene files write it.
std::string_view toString(EulerConvention convention);

}  // namespace versor
