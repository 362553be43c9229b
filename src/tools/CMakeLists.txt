# World-model accuracy against the server's truth in fullstate recordings.
add_executable(wm_accuracy wm_accuracy.cpp)
target_link_libraries(wm_accuracy PRIVATE ss2d_world)
target_compile_definitions(wm_accuracy PRIVATE SS2D_TEST_DATA_DIR="${SS2D_FIXTURE_DIR}")
