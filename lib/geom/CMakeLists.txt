# 2D geometry: vectors, angles (degrees, rcssserver convention) and shapes.
add_library(ss2d_geom STATIC
  angle_deg.cpp
  vector2d.cpp
  segment2d.cpp
  ray2d.cpp
  circle2d.cpp
  sector2d.cpp
  rect2d.cpp
  triangle2d.cpp
  polygon2d.cpp
)
target_include_directories(ss2d_geom PUBLIC ${PROJECT_SOURCE_DIR}/lib)
