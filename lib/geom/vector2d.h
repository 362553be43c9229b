#pragma once

// 2D point/vector in field coordinates (metres). See angle_deg.h for the axis and
// angle conventions (y points down on the monitor; angles are atan2(y, x)).

#include <cmath>
#include <iosfwd>
#include <limits>

#include "geom/angle_deg.h"

namespace ss2d {

// Tolerance for geometric predicates (on-edge, parallel, tangent). The field is ~100 m,
// so 1e-9 m is far below any physical resolution yet well above double rounding.
inline constexpr double kGeomEps = 1e-9;

struct Vector2D {
    double x = 0.0;
    double y = 0.0;

    constexpr Vector2D() = default;
    constexpr Vector2D(double x_, double y_) : x(x_), y(y_) {}

    // Sentinel returned by operations that have no answer (parallel lines, ...).
    static constexpr Vector2D invalid() {
        return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    }
    // Valid means both components are finite (NaN and infinity are invalid). Written with
    // comparisons only so that it stays usable in constant expressions on every compiler.
    constexpr bool isValid() const { return isFinite(x) && isFinite(y); }

    static Vector2D polar2vector(double r, AngleDeg dir) { return {r * dir.cos(), r * dir.sin()}; }

    constexpr double r2() const { return x * x + y * y; }
    double r() const { return std::sqrt(r2()); }
    // Direction of the vector; the zero vector has direction 0.
    AngleDeg th() const { return AngleDeg(AngleDeg::atan2_deg(y, x)); }

    constexpr double dist2(const Vector2D& p) const {
        return (x - p.x) * (x - p.x) + (y - p.y) * (y - p.y);
    }
    double dist(const Vector2D& p) const { return std::sqrt(dist2(p)); }

    constexpr double innerProduct(const Vector2D& v) const { return x * v.x + y * v.y; }
    // z component of the 3D cross product; > 0 when v is at a larger angle than *this.
    constexpr double outerProduct(const Vector2D& v) const { return x * v.y - y * v.x; }

    // Unit length; the zero vector stays zero.
    Vector2D& normalize() { return setLength(1.0); }
    Vector2D normalized() const { return Vector2D(*this).normalize(); }
    // Keeps the direction; the zero vector stays zero (it has no direction).
    Vector2D& setLength(double len) {
        const double cur = r();
        if (cur > 0.0) {
            x *= len / cur;
            y *= len / cur;
        }
        return *this;
    }
    Vector2D& rotate(AngleDeg a) {
        const double c = a.cos();
        const double s = a.sin();
        const double nx = x * c - y * s;
        y = x * s + y * c;
        x = nx;
        return *this;
    }
    Vector2D rotatedVector(AngleDeg a) const { return Vector2D(*this).rotate(a); }

    constexpr bool equalsWeakly(const Vector2D& p, double eps = 1e-6) const {
        return (x - p.x <= eps && p.x - x <= eps) && (y - p.y <= eps && p.y - y <= eps);
    }

    static constexpr bool isFinite(double v) {
        return v == v && v != std::numeric_limits<double>::infinity() &&
               v != -std::numeric_limits<double>::infinity();
    }

    constexpr Vector2D operator-() const { return {-x, -y}; }
    constexpr Vector2D& operator+=(const Vector2D& v) {
        x += v.x;
        y += v.y;
        return *this;
    }
    constexpr Vector2D& operator-=(const Vector2D& v) {
        x -= v.x;
        y -= v.y;
        return *this;
    }
    constexpr Vector2D& operator*=(double s) {
        x *= s;
        y *= s;
        return *this;
    }
    // Division by zero yields an invalid (non-finite) vector, detectable with isValid().
    constexpr Vector2D& operator/=(double s) {
        x /= s;
        y /= s;
        return *this;
    }
};

constexpr Vector2D operator+(Vector2D a, const Vector2D& b) {
    return a += b;
}
constexpr Vector2D operator-(Vector2D a, const Vector2D& b) {
    return a -= b;
}
constexpr Vector2D operator*(Vector2D a, double s) {
    return a *= s;
}
constexpr Vector2D operator*(double s, Vector2D a) {
    return a *= s;
}
constexpr Vector2D operator/(Vector2D a, double s) {
    return a /= s;
}
// Exact comparison; use equalsWeakly() for tolerance.
constexpr bool operator==(const Vector2D& a, const Vector2D& b) {
    return a.x == b.x && a.y == b.y;
}
constexpr bool operator!=(const Vector2D& a, const Vector2D& b) {
    return !(a == b);
}

std::ostream& operator<<(std::ostream& os, const Vector2D& v);

}  // namespace ss2d
