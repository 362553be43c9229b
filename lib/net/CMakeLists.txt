add_library(ss2d_net STATIC udp_client.cpp)
target_include_directories(ss2d_net PUBLIC ${PROJECT_SOURCE_DIR}/lib)
