ss2d_add_test(protocol_test
  SOURCES
    parser_player_test.cpp
    parser_coach_test.cpp
    parser_error_test.cpp
    command_test.cpp
    offline_log_test.cpp
    fixture_parse_test.cpp
  LIBS ss2d_protocol
  LABELS protocol)
# Captured samples shipped with these tests (the lead's recordings are in tests/data).
target_compile_definitions(protocol_test PRIVATE
  SS2D_PROTOCOL_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
