# Server <-> client text protocol: message structs, parsers, command composers,
# offline session logs. Standard library only.
add_library(ss2d_protocol STATIC
  command.cpp
  markers.cpp
  messages.cpp
  offline_log.cpp
  parser.cpp
  sexp.cpp
  player_command.cpp
)
target_include_directories(ss2d_protocol PUBLIC ${PROJECT_SOURCE_DIR}/lib)
