#include "geom/angle_deg.h"

#include <ostream>

namespace ss2d {

namespace {
// Maps to [0, 360): the clockwise-on-screen distance used for arcs.
double wrap360(double deg) {
    const double d = AngleDeg::normalize(deg);
    if (d >= 0.0) return d;
    const double w = d + 360.0;
    return w >= 360.0 ? 0.0 : w;  // a tiny negative d rounds up to 360
}
}  // namespace

bool AngleDeg::isWithin(AngleDeg left, AngleDeg right) const {
    const double span = wrap360(right.deg_ - left.deg_);
    const double off = wrap360(deg_ - left.deg_);
    return off <= span;
}

AngleDeg AngleDeg::average(AngleDeg a, AngleDeg b) {
    // normalize() yields [-180, 180), so opposite angles give -180 and we turn left.
    return AngleDeg(a.deg_ + normalize(b.deg_ - a.deg_) * 0.5);
}

std::ostream& operator<<(std::ostream& os, AngleDeg a) {
    return os << a.degree() << "deg";
}

}  // namespace ss2d
