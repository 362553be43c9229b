# Delaunay-triangulation formations: home positions from the ball position (formations-dt/).
add_library(ss2d_formation STATIC
  triangulation.cpp
  formation.cpp
  formation_set.cpp
)
target_include_directories(ss2d_formation PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ss2d_formation PUBLIC ss2d_geom ss2d_param)
