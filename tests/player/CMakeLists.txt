ss2d_add_test(player_test SOURCES chain_test.cpp defense_test.cpp LIBS ss2d_chain)
