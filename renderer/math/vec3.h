// Three-component vectors. Double precision (Vec3) for animation and transforms, single
// precision (Vec3f) where the renderer talks to Embree and shades hits.
#pragma once

#include <cmath>
#include <cstddef>

namespace versor {

template <typename T>
struct Vector3 {
    T x{}, y{}, z{};  // zero; {} also zeroes a vector lane type

    constexpr Vector3() = default;
    constexpr Vector3(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
    template <typename U>
    constexpr explicit Vector3(const Vector3<U>& v) : x(T(v.x)), y(T(v.y)), z(T(v.z)) {}

    constexpr T operator[](std::size_t i) const { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr T& operator[](std::size_t i) { return i == 0 ? x : (i == 1 ? y : z); }

    constexpr Vector3 operator-() const { return {-x, -y, -z}; }
    constexpr Vector3& operator+=(const Vector3& v) {
        x += v.x;
        y += v.y;
        z += v.z;
        return *this;
    }
    constexpr Vector3& operator-=(const Vector3& v) {
        x -= v.x;
        y -= v.y;
        z -= v.z;
        return *this;
    }
    constexpr Vector3& operator*=(T s) {
        x *= s;
        y *= s;
        z *= s;
        return *this;
    }
    constexpr Vector3& operator/=(T s) {
        x /= s;
        y /= s;
        z /= s;
        return *this;
    }

    friend constexpr bool operator==(const Vector3&, const Vector3&) = default;
};

using Vec3 = Vector3<double>;
using Vec3f = Vector3<float>;

template <typename T>
constexpr Vector3<T> operator+(Vector3<T> a, const Vector3<T>& b) {
    return a += b;
}
template <typename T>
constexpr Vector3<T> operator-(Vector3<T> a, const Vector3<T>& b) {
    return a -= b;
}
template <typename T>
constexpr Vector3<T> operator*(Vector3<T> v, T s) {
    return v *= s;
}
template <typename T>
constexpr Vector3<T> operator*(T s, Vector3<T> v) {
    return v *= s;
}
template <typename T>
constexpr Vector3<T> operator/(Vector3<T> v, T s) {
    return v /= s;
}

/// Component-wise product (colours, scales).
template <typename T>
constexpr Vector3<T> hadamard(const Vector3<T>& a, const Vector3<T>& b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}

template <typename T>
constexpr T dot(const Vector3<T>& a, const Vector3<T>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

/// Right-handed cross product: cross(x, y) = z.
template <typename T>
constexpr Vector3<T> cross(const Vector3<T>& a, const Vector3<T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <typename T>
constexpr T lengthSquared(const Vector3<T>& v) {
    return dot(v, v);
}

template <typename T>
T length(const Vector3<T>& v) {
    return std::sqrt(dot(v, v));
}

/// v / |v|; the caller guarantees v is not zero (use length() to check first).
template <typename T>
Vector3<T> normalize(const Vector3<T>& v) {
    return v / length(v);
}

template <typename T>
bool isFinite(const Vector3<T>& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace versor
