# Skills: kick table, movement, intercept, kick skills, dribble, neck and view, effector;
# fixture tests replay the recordings (intercept reach cycles, effector predictions).
ss2d_add_test(action_test
  SOURCES
    kick_table_test.cpp
    body_move_test.cpp
    fixture_test.cpp
    skills_test.cpp
  LIBS ss2d_action ss2d_protocol
  LABELS action)

# Real-server scenarios (opt-in, label integration; skipped without $RCSSSERVER): a player on
# the skills dribbles from the centre and shoots, and intercepts a moving ball, with a
# passive opponent on the field; the offline trainer places everything.
add_executable(action_scenario_player scenario_player.cpp)
target_link_libraries(action_scenario_player PRIVATE ss2d_action ss2d_agent)
add_test(NAME action_real_server
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scenario.py
                 $<TARGET_FILE:action_scenario_player>)
set_tests_properties(action_real_server PROPERTIES LABELS integration SKIP_RETURN_CODE 77
                     TIMEOUT 300)
