# Parameter layer: server_param / player_param / player_type messages as typed structs.
add_library(ss2d_param STATIC
  param_table.cpp
  server_param.cpp
  player_param.cpp
  player_type.cpp
  player_types.cpp
)
target_include_directories(ss2d_param PUBLIC ${PROJECT_SOURCE_DIR}/lib)
