add_library(ss2d_team_coach STATIC sample_coach.cpp team_graphic.cpp)
target_include_directories(ss2d_team_coach PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ss2d_team_coach PUBLIC ss2d_agent)

add_executable(sample_coach main.cpp)
target_link_libraries(sample_coach PRIVATE ss2d_team_coach)
