ss2d_add_test(world_test
  SOURCES observation_test.cpp self_localizer_test.cpp ball_filter_intercept_test.cpp
          coach_world_test.cpp world_model_test.cpp
  LIBS ss2d_world)

# Accuracy against the fullstate truth of the recordings, through the wm_accuracy tool.
ss2d_add_test(world_accuracy_test SOURCES accuracy_test.cpp LABELS fixtures)
add_dependencies(world_accuracy_test wm_accuracy)
