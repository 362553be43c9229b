#pragma once

// Result of an intersection that has at most two points (circle/line, rect/segment, ...).

#include "geom/vector2d.h"

namespace ss2d {

struct Intersections {
    int count = 0;  // 0, 1 or 2; unused points stay invalid
    Vector2D p1 = Vector2D::invalid();
    Vector2D p2 = Vector2D::invalid();

    void add(const Vector2D& p) {
        if (count == 0) {
            p1 = p;
            count = 1;
        } else if (count == 1) {
            p2 = p;
            count = 2;
        }
    }
};

}  // namespace ss2d
