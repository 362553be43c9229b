# The player's and the coach's picture of the game: game state, self-localisation, ball and
# player tracking, from the parsed sensor messages and the commands sent.
add_library(ss2d_world STATIC
  game_state.cpp
  self_localizer.cpp
  ball_filter.cpp
  world_model.cpp
  intercept_table.cpp
  coach_world.cpp
)
target_include_directories(ss2d_world PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ss2d_world PUBLIC ss2d_comm ss2d_geom ss2d_param ss2d_physics ss2d_protocol Eigen3::Eigen)
