cmake_minimum_required(VERSION 3.18)
project(ss2d_base VERSION 0.1.0 LANGUAGES CXX)

# Cyrus2D-style RoboCup Soccer Simulation 2D base team for rcssserver 19.
# lib/ is the in-tree agent library (it knows nothing of src/);
# src/ holds the team: sample_player and sample_coach.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SS2D_BUILD_TESTS "Build the unit and fixture tests" ON)
option(SS2D_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(SS2D_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(SS2D_WERROR "Treat warnings as errors" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_compile_options(-Wall -Wextra)
if(SS2D_WERROR)
  add_compile_options(-Werror)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
find_package(Threads REQUIRED)

# Where the recorded fixtures are unpacked (tests/CMakeLists.txt); tools default to it.
set(SS2D_FIXTURE_DIR ${CMAKE_BINARY_DIR}/tests/data)

add_subdirectory(lib)
add_subdirectory(src)

if(SS2D_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
