# Skills: kick table, movement, intercept, kick skills, dribble, neck and view, effector;
# fixture tests replay the recordings (intercept reach cycles, effector predictions).
ss2d_add_test(action_test
  SOURCES
    kick_table_test.cpp
  LIBS ss2d_action ss2d_protocol
  LABELS action)
