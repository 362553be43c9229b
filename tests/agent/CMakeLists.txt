ss2d_add_test(agent_test
  SOURCES options_test.cpp game_state_test.cpp debug_log_test.cpp agent_loop_test.cpp
  LIBS ss2d_agent)

# Replays the recorded sessions through the real binaries.
ss2d_add_test(replay_fixtures_test SOURCES replay_fixtures_test.cpp LIBS ss2d_protocol LABELS fixtures)
add_dependencies(replay_fixtures_test sample_player sample_coach)
target_compile_definitions(replay_fixtures_test PRIVATE
  SS2D_FORMATION_DIR="${PROJECT_SOURCE_DIR}/formations-dt")
