include(GoogleTest)

# Recorded sessions (fixtures) live in tests/data.
set(SS2D_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# ss2d_add_test(NAME SOURCES... LIBS libs...): one gtest binary, registered with ctest.
function(ss2d_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SS2D_TEST_DATA_DIR="${SS2D_TEST_DATA_DIR}"
                                              SS2D_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(geom)
add_subdirectory(param)
add_subdirectory(protocol)
add_subdirectory(agent)
add_subdirectory(integration)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/CMakeLists.txt)
  add_subdirectory(scripts)
endif()

if(SS2D_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: benchmarks are not built")
  endif()
endif()

if(SS2D_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
