add_executable(sample_coach main.cpp sample_coach.cpp)
target_link_libraries(sample_coach PRIVATE ss2d_agent)
