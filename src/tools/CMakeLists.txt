# World-model accuracy against the server's truth in fullstate recordings.
add_executable(wm_accuracy wm_accuracy.cpp)
target_link_libraries(wm_accuracy PRIVATE ss2d_world ss2d_chain)
target_compile_definitions(wm_accuracy PRIVATE SS2D_TEST_DATA_DIR="${SS2D_FIXTURE_DIR}")

# Whether the thread CPU clock the think-time logs use jumps on this machine.
add_executable(thread_clock_check thread_clock_check.cpp)
