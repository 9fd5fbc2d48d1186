// Two-component vectors: texture coordinates, image positions and 2D sample points.
#pragma once

namespace versor {

template <typename T>
struct Vector2 {
    T x{}, y{};

    constexpr Vector2() = default;
    constexpr Vector2(T x_, T y_) : x(x_), y(y_) {}

    friend constexpr Vector2 operator+(const Vector2& a, const Vector2& b) { return {a.x + b.x, a.y + b.y}; }
    friend constexpr Vector2 operator-(const Vector2& a, const Vector2& b) { return {a.x - b.x, a.y - b.y}; }
    friend constexpr Vector2 operator*(const Vector2& v, T s) { return {v.x * s, v.y * s}; }
    friend constexpr Vector2 operator*(T s, const Vector2& v) { return {v.x * s, v.y * s}; }
    friend constexpr bool operator==(const Vector2&, const Vector2&) = default;
};

using Vec2 = Vector2<double>;
using Vec2f = Vector2<float>;

}  // namespace versor
