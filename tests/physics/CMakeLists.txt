# physics tests: hand-worked formulas plus checks against recorded server truth
# (fullstate in tests/data/*.ocl; the protocol parser is used by the test only).
ss2d_add_test(physics_test
  SOURCES
    ball_model_test.cpp
    player_model_test.cpp
    stamina_model_test.cpp
    kick_model_test.cpp
    tackle_catch_test.cpp
    collision_test.cpp
    fixture_test.cpp
  LIBS ss2d_physics ss2d_protocol
  LABELS physics)
