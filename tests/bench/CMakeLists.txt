# Parser throughput over recorded fixtures (tests/data/*.log), falling back to
# the protocol samples and then to a built-in set.
add_executable(bench_parser bench_parser.cpp)
target_link_libraries(bench_parser PRIVATE ss2d_protocol benchmark::benchmark)
target_compile_definitions(bench_parser PRIVATE
  SS2D_TEST_DATA_DIR="${SS2D_TEST_DATA_DIR}"
  SS2D_PROTOCOL_SAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../protocol/data")

# World-model update cost per cycle (mean, p99) over a recorded session.
add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE ss2d_world benchmark::benchmark)
target_compile_definitions(bench_world PRIVATE SS2D_TEST_DATA_DIR="${SS2D_TEST_DATA_DIR}")

# Skills: kick table construction, smart-kick decision, intercept-table update.
add_executable(bench_action bench_action.cpp)
target_link_libraries(bench_action PRIVATE ss2d_action benchmark::benchmark)

# Formation lookup per cycle (position() for 11 players) on formations-dt/normal-defense.conf.
add_executable(bench_formation bench_formation.cpp)
target_link_libraries(bench_formation PRIVATE ss2d_formation benchmark::benchmark)
target_compile_definitions(bench_formation PRIVATE SS2D_FORMATION_DIR="${PROJECT_SOURCE_DIR}/formations-dt")

# The chain-action search at its default budget (time, states and reach estimates a search).
add_executable(bench_chain bench_chain.cpp)
target_link_libraries(bench_chain PRIVATE ss2d_chain benchmark::benchmark)
