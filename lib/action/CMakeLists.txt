# Skills: body actions (turn, go to, intercept, kicks, dribble, tackle, goalie), neck and view
# control, and the action effector that predicts what this cycle's commands do. Built on the
# world model and the one physics model; knows nothing of the agent loop.
add_library(ss2d_action STATIC
  action_context.cpp
  action_effector.cpp
  body_move.cpp
  intercept.cpp
  kick_table.cpp
  kick_skills.cpp
  dribble.cpp
  tackle_goalie.cpp
  neck_view.cpp
)
target_include_directories(ss2d_action PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ss2d_action PUBLIC ss2d_world ss2d_physics ss2d_protocol)
