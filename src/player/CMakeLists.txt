add_executable(sample_player main.cpp sample_player.cpp)
target_link_libraries(sample_player PRIVATE ss2d_agent ss2d_geom)
target_include_directories(sample_player PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
