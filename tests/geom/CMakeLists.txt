ss2d_add_test(geom_test
  SOURCES
    angle_deg_test.cpp
    vector2d_test.cpp
    line_segment_ray_test.cpp
    circle_sector_test.cpp
    rect2d_test.cpp
    triangle_polygon_test.cpp
  LIBS ss2d_geom
  LABELS geom
)
