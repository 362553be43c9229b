ss2d_add_test(comm_test
  SOURCES say_codec_test.cpp world_comm_test.cpp
  LIBS ss2d_comm ss2d_world)
