# Main loops of the player and the coach, their options, and the transports behind them
# (live UDP, recording, offline replay).
add_library(ss2d_agent STATIC
  options.cpp
  transport.cpp
  session.cpp
  player_agent.cpp
  coach_agent.cpp
)
target_include_directories(ss2d_agent PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ss2d_agent PUBLIC ss2d_debug ss2d_param ss2d_protocol ss2d_net ss2d_world
                                         Boost::program_options)
