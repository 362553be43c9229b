#include "geom/vector2d.h"

#include <ostream>

namespace ss2d {

std::ostream& operator<<(std::ostream& os, const Vector2D& v) {
    return os << '(' << v.x << ", " << v.y << ')';
}

}  // namespace ss2d
