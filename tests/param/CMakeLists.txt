# tests for param
ss2d_add_test(param_test
  SOURCES
    server_param_test.cpp
    player_param_test.cpp
    player_type_test.cpp
    player_types_test.cpp
    fixture_test.cpp
  LIBS ss2d_param)
# The recorded server messages for these tests live next to them.
target_compile_definitions(param_test PRIVATE
  SS2D_PARAM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
