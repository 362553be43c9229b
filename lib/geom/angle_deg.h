#pragma once

// Angles in degrees, the unit rcssserver uses on the wire.
//
// Convention: angles follow atan2(y, x) in field coordinates. The server's field has
// its y axis pointing "down" (towards the bottom touch line as the monitor draws it),
// so a positive angle turns clockwise on screen, and from an observer's viewpoint a
// smaller angle is to the LEFT, a larger one to the RIGHT (the server reports objects
// on the left with negative direction).

#include <cmath>
#include <iosfwd>

namespace ss2d {

class AngleDeg {
  public:
    static constexpr double kPi = 3.14159265358979323846;
    static constexpr double kDeg2Rad = kPi / 180.0;
    static constexpr double kRad2Deg = 180.0 / kPi;

    constexpr AngleDeg() = default;
    // Implicit on purpose: `AngleDeg a = 90.0;` reads naturally and is always normalised.
    AngleDeg(double deg) : deg_(normalize(deg)) {}  // NOLINT(google-explicit-constructor)

    constexpr double degree() const { return deg_; }
    double radian() const { return deg_ * kDeg2Rad; }

    // Magnitude in [0, 180].
    double abs() const { return std::fabs(deg_); }
    double sin() const { return std::sin(radian()); }
    double cos() const { return std::cos(radian()); }
    double tan() const { return std::tan(radian()); }
    bool isFinite() const { return std::isfinite(deg_); }

    AngleDeg operator-() const { return AngleDeg(-deg_); }
    AngleDeg& operator+=(AngleDeg o) { return *this = AngleDeg(deg_ + o.deg_); }
    AngleDeg& operator-=(AngleDeg o) { return *this = AngleDeg(deg_ - o.deg_); }
    AngleDeg& operator*=(double s) { return *this = AngleDeg(deg_ * s); }
    AngleDeg& operator/=(double s) { return *this = AngleDeg(deg_ / s); }

    // True when *this is strictly left of (smaller than, going the short way) `o`.
    // Equal or exactly opposite angles are neither left nor right.
    bool isLeftOf(AngleDeg o) const {
        const double d = normalize(o.deg_ - deg_);
        return d > 0.0;
    }
    bool isRightOf(AngleDeg o) const {
        const double d = normalize(o.deg_ - deg_);
        return d < 0.0 && d > -180.0;
    }
    // True when *this lies on the arc swept from `left` towards increasing angle
    // (rightwards) up to `right`, both ends included. left == right is a single ray.
    bool isWithin(AngleDeg left, AngleDeg right) const;

    // Bisector of the shorter arc between a and b. For exactly opposite angles the
    // result is a - 90 (the bisector reached by turning left from a).
    static AngleDeg average(AngleDeg a, AngleDeg b);

    // Any finite value maps into [-180, 180); NaN or infinity give NaN.
    static double normalize(double deg) {
        if (deg >= -180.0 && deg < 180.0) return deg;
        double d = std::fmod(deg + 180.0, 360.0);
        if (d < 0.0) d += 360.0;
        d -= 180.0;
        // Rounding in the line above can land exactly on +180.
        return d >= 180.0 ? d - 360.0 : d;
    }
    static constexpr double deg2rad(double deg) { return deg * kDeg2Rad; }
    static constexpr double rad2deg(double rad) { return rad * kRad2Deg; }
    // atan2 in degrees; (0, 0) gives 0 rather than a platform-dependent signed zero.
    static double atan2_deg(double y, double x) {
        if (y == 0.0 && x == 0.0) return 0.0;
        return rad2deg(std::atan2(y, x));
    }
    // Inputs outside [-1, 1] (rounding noise) are clamped instead of producing NaN.
    static double acos_deg(double v) {
        return rad2deg(std::acos(v > 1.0 ? 1.0 : v < -1.0 ? -1.0 : v));
    }
    static double asin_deg(double v) {
        return rad2deg(std::asin(v > 1.0 ? 1.0 : v < -1.0 ? -1.0 : v));
    }

  private:
    double deg_ = 0.0;
};

inline AngleDeg operator+(AngleDeg a, AngleDeg b) {
    return AngleDeg(a.degree() + b.degree());
}
inline AngleDeg operator-(AngleDeg a, AngleDeg b) {
    return AngleDeg(a.degree() - b.degree());
}
inline AngleDeg operator*(AngleDeg a, double s) {
    return AngleDeg(a.degree() * s);
}
inline AngleDeg operator*(double s, AngleDeg a) {
    return AngleDeg(a.degree() * s);
}
inline AngleDeg operator/(AngleDeg a, double s) {
    return AngleDeg(a.degree() / s);
}
// Exact comparison of normalised values; use abs() of the difference for tolerance.
inline bool operator==(AngleDeg a, AngleDeg b) {
    return a.degree() == b.degree();
}
inline bool operator!=(AngleDeg a, AngleDeg b) {
    return !(a == b);
}

std::ostream& operator<<(std::ostream& os, AngleDeg a);

}  // namespace ss2d
