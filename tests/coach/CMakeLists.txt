ss2d_add_test(coach_test SOURCES coach_test.cpp LIBS ss2d_team_coach)
