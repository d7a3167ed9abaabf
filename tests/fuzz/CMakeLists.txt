# libFuzzer targets (clang only): configure with -DPASILLO_BUILD_FUZZERS=ON.
# Run e.g.: build-fuzz/tests/fuzz/fuzz_scip_parser -max_total_time=60 tests/fuzz/corpus/scip
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "PASILLO_BUILD_FUZZERS needs clang++; fuzz targets skipped")
  return()
endif()

# The core is built again with the sanitizers so that its bugs are caught too.
file(GLOB PASILLO_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/common/*.cpp
  ${PROJECT_SOURCE_DIR}/core/scip/*.cpp)

add_executable(fuzz_scip_parser fuzz_scip_parser.cpp ${PASILLO_FUZZ_CORE_SOURCES})
target_include_directories(fuzz_scip_parser PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_scip_parser PRIVATE -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(fuzz_scip_parser PRIVATE -fsanitize=fuzzer,address,undefined)
pasillo_target_warnings(fuzz_scip_parser)

# Serial link: XBee frame parser (both API modes), API frames and messages.
file(GLOB PASILLO_FUZZ_LINK_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/link/*.cpp)
add_executable(fuzz_link_parser fuzz_link_parser.cpp ${PASILLO_FUZZ_LINK_SOURCES}
  ${PROJECT_SOURCE_DIR}/core/common/status.cpp)
target_include_directories(fuzz_link_parser PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_link_parser PRIVATE -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(fuzz_link_parser PRIVATE -fsanitize=fuzzer,address,undefined)
pasillo_target_warnings(fuzz_link_parser)

# The SCIP session: sensor bytes and commands in any order (uses the same core build).
add_executable(fuzz_scip_session fuzz_scip_session.cpp ${PASILLO_FUZZ_CORE_SOURCES})
target_include_directories(fuzz_scip_session PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_scip_session PRIVATE -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(fuzz_scip_session PRIVATE -fsanitize=fuzzer,address,undefined)
pasillo_target_warnings(fuzz_scip_session)
