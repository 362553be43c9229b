# libFuzzer targets (configure with -DSS2D_BUILD_FUZZ=ON and clang).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SS2D_BUILD_FUZZ needs clang; fuzz targets skipped")
  return()
endif()

add_executable(fuzz_parser fuzz_parser.cpp)
# The library is rebuilt instrumented: linking the normal static lib would leave
# the parser itself without coverage feedback.
get_target_property(_proto_sources ss2d_protocol SOURCES)
get_target_property(_proto_dir ss2d_protocol SOURCE_DIR)
list(TRANSFORM _proto_sources PREPEND "${_proto_dir}/")
add_library(ss2d_protocol_fuzz STATIC ${_proto_sources})
target_include_directories(ss2d_protocol_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/lib)
foreach(t ss2d_protocol_fuzz fuzz_parser)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
endforeach()
target_link_options(fuzz_parser PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_parser PRIVATE ss2d_protocol_fuzz)
