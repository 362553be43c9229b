# Team communication: the compact say-message codec (ball, players, pass intention, stamina
# packed into say_msg_size characters). Knows nothing of the world model.
add_library(ss2d_comm STATIC
  say_codec.cpp
)
target_include_directories(ss2d_comm PUBLIC ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(ss2d_comm PUBLIC ss2d_geom ss2d_protocol)
