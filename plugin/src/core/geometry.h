// geometry.h: points and vectors in the canvas frame, kept apart by type (pbrt style).
#pragma once

#include <array>
#include <cmath>

namespace dlls {

// floor(a / b) for b > 0 (C++ division truncates toward zero).
constexpr int floorDiv(int a, int b) {
    return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// floor(v) as an int, saturated to +-1e9 (NaN gives -1e9): table lookups far off any table,
// e.g. at a tiny scale or a far origin, stay defined and miss. Branch free, so loops using it
// still vectorize.
inline int floorToInt(double v) {
    v = v < 1e9 ? v : 1e9;
    v = v > -1e9 ? v : -1e9;
    const int i = int(v);
    return i - (double(i) > v);
}
inline int ceilToInt(double v) { return -floorToInt(-v); }

struct Vector2 {
    double x = 0, y = 0;
    constexpr Vector2() = default;
    constexpr Vector2(double x_, double y_) : x(x_), y(y_) {}
    constexpr Vector2 operator+(Vector2 v) const { return {x + v.x, y + v.y}; }
    constexpr Vector2 operator-(Vector2 v) const { return {x - v.x, y - v.y}; }
    constexpr Vector2 operator-() const { return {-x, -y}; }
    constexpr Vector2 operator*(double s) const { return {x * s, y * s}; }
    constexpr Vector2 operator/(double s) const { return {x / s, y / s}; }
    constexpr bool operator==(const Vector2 &) const = default;
};
constexpr Vector2 operator*(double s, Vector2 v) {
    return v * s;
}
constexpr double dot(Vector2 a, Vector2 b) {
    return a.x * b.x + a.y * b.y;
}
constexpr double cross(Vector2 a, Vector2 b) {
    return a.x * b.y - a.y * b.x;
}
constexpr double lengthSquared(Vector2 v) {
    return dot(v, v);
}
inline double length(Vector2 v) {
    return std::hypot(v.x, v.y);
}
// Component-wise division (the ⊘ of docs/design.md).
constexpr Vector2 divide(Vector2 a, Vector2 b) {
    return {a.x / b.x, a.y / b.y};
}

struct Point2 {
    double x = 0, y = 0;
    constexpr Point2() = default;
    constexpr Point2(double x_, double y_) : x(x_), y(y_) {}
    constexpr Point2 operator+(Vector2 v) const { return {x + v.x, y + v.y}; }
    constexpr Point2 operator-(Vector2 v) const { return {x - v.x, y - v.y}; }
    constexpr Vector2 operator-(Point2 p) const { return {x - p.x, y - p.y}; }
    constexpr bool operator==(const Point2 &) const = default;
};

struct Vector3 {
    double x = 0, y = 0, z = 0;
};

struct Point3 {
    double x = 0, y = 0, z = 0;
};

// A unit vector at `degrees` from +x toward +y (clockwise on screen, like SVG rotate()).
inline Vector2 unitFromDegrees(double degrees) {
    const double radians = degrees * (M_PI / 180.0);
    return {std::cos(radians), std::sin(radians)};
}

// The same, exact at multiples of 90 degrees (a quarter turn is then a permutation with signs,
// not cos(pi/2) = 6e-17).
inline Vector2 unitFromDegreesExact(double degrees) {
    const double turn = std::fmod(degrees, 360.0);
    if (turn == 0) return {1, 0};
    if (turn == 90 || turn == -270) return {0, 1};
    if (turn == 180 || turn == -180) return {-1, 0};
    if (turn == 270 || turn == -90) return {0, -1};
    return unitFromDegrees(turn);
}

// A rectangle in canvas units, SVG convention (x, y is the top-left corner, y down).
struct Rect {
    double x = 0, y = 0, width = 0, height = 0;
    Point2 center() const { return {x + 0.5 * width, y + 0.5 * height}; }
    Vector2 size() const { return {width, height}; }
    bool operator==(const Rect &) const = default;
};

}  // namespace dlls
