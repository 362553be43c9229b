#pragma once

// Convenience header: the whole 2D geometry library.

#include "geom/angle_deg.h"
#include "geom/circle2d.h"
#include "geom/intersections.h"
#include "geom/line2d.h"
#include "geom/polygon2d.h"
#include "geom/ray2d.h"
#include "geom/rect2d.h"
#include "geom/sector2d.h"
#include "geom/segment2d.h"
#include "geom/triangle2d.h"
#include "geom/vector2d.h"
