# Physics layer: the single model of rcssserver 19's movement, dash/turn,
# stamina, kick, tackle, catch and collisions.
add_library(ss2d_physics STATIC
  ball_model.cpp
  catch_model.cpp
  collision.cpp
  kick_model.cpp
  player_model.cpp
  stamina_model.cpp
  tackle_model.cpp
)
target_include_directories(ss2d_physics PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ss2d_physics PUBLIC ss2d_geom ss2d_param)
