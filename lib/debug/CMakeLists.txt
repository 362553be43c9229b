# Debug logging shared by every layer (world, actions, strategy): soccerwindow2's text format.
add_library(ss2d_debug STATIC debug_log.cpp)
target_include_directories(ss2d_debug PUBLIC ${PROJECT_SOURCE_DIR}/lib)
