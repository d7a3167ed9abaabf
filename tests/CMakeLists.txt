# Tests, fuzz targets and benchmarks, one folder per tier.
find_package(GTest REQUIRED)

# pasillo_add_test(NAME SOURCES src... [LIBS lib...]): a GoogleTest binary
# registered with CTest, run from the build tree with PASILLO_SHARED_DIR set.
function(pasillo_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE pasillo::core GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE PASILLO_SHARED_DIR="${PASILLO_SHARED_DIR}")
  pasillo_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "PASILLO_SHARED_DIR=${PASILLO_SHARED_DIR}")
endfunction()
include(GoogleTest)

# The loopback test kit (processes, /dev/shm, domain ids).
add_subdirectory(kit)

# Synthetic scenes and an ideal ray-cast laser (header only), for tests and benchmarks.
add_library(pasillo_test_support INTERFACE)
target_link_libraries(pasillo_test_support INTERFACE pasillo::core)

if(PASILLO_BUILD_TESTS)
  file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/core/*
       ${CMAKE_CURRENT_SOURCE_DIR}/components/*)
  foreach(dir ${test_dirs})
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
  # Bounded fuzzing in its own clang build tree.
  find_program(PASILLO_CLANGXX clang++)
  if(PASILLO_CLANGXX AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
    add_test(NAME fuzz_bounded COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh ${CMAKE_BINARY_DIR}/fuzz 10)
    set_tests_properties(fuzz_bounded PROPERTIES TIMEOUT 900)
  endif()
  foreach(dir sim gateway firmware tools portability security deploy soak)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
if(PASILLO_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
if(PASILLO_BUILD_FUZZERS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
