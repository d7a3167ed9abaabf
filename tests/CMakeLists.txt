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
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR "${PASILLO_TEST_EXECUTOR}")
    add_dependencies(${name} pasillo_qemu_socket_shim)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "PASILLO_SHARED_DIR=${PASILLO_SHARED_DIR}")
endfunction()
include(GoogleTest)
# Cross builds (docs/ARM64.md): a test runs under the toolchain's emulator with
# PASILLO_TEST_EMULATOR, so that the arm64 children it starts run under it too, and
# PASILLO_TEST_TIME_SCALE, which stretches the kit's waits (set through env(1): a list of
# ENVIRONMENT entries does not survive gtest_discover_tests in CMake 3.25).
set(PASILLO_TEST_TIME_SCALE 5 CACHE STRING "Wait stretch of the kit's timeouts under an emulator")
# The arm64 programs also preload tests/kit/qemu_socket_shim.c (qemu-user 7.2 lacks a
# socket option Fast DDS sets).
if(CMAKE_CROSSCOMPILING_EMULATOR)
  find_program(PASILLO_ENV_PROGRAM env REQUIRED)
  set(emulator ${CMAKE_CROSSCOMPILING_EMULATOR} -E
    "LD_PRELOAD=${CMAKE_BINARY_DIR}/tests/kit/libpasillo_qemu_socket_shim.so")
  string(JOIN " " emulator_words ${emulator})
  set(PASILLO_TEST_EXECUTOR ${PASILLO_ENV_PROGRAM} "PASILLO_TEST_EMULATOR=${emulator_words}"
    "PASILLO_TEST_TIME_SCALE=${PASILLO_TEST_TIME_SCALE}" ${emulator})
endif()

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
  # pasillo_core_tests, pasillo_component_tests: every test program of tests/core/*,
  # tests/components/* (and the kit's), built in one go (the arm64 build, docs/ARM64.md).
  add_custom_target(pasillo_core_tests)
  add_custom_target(pasillo_component_tests)
  foreach(dir ${test_dirs} ${CMAKE_CURRENT_SOURCE_DIR}/kit)
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
      get_directory_property(dir_targets DIRECTORY ${dir} BUILDSYSTEM_TARGETS)
      set(group pasillo_component_tests)
      if(dir MATCHES "/tests/core/")
        set(group pasillo_core_tests)
      endif()
      foreach(t ${dir_targets})
        get_target_property(type ${t} TYPE)
        if(type STREQUAL "EXECUTABLE")
          add_dependencies(${group} ${t})
        endif()
      endforeach()
    endif()
  endforeach()
  # Bounded fuzzing in its own clang build tree.
  find_program(PASILLO_CLANGXX clang++)
  if(PASILLO_CLANGXX AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
    add_test(NAME fuzz_bounded COMMAND ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh ${CMAKE_BINARY_DIR}/fuzz 10)
    set_tests_properties(fuzz_bounded PROPERTIES TIMEOUT 900)
  endif()
  # tools/ and deploy/ run every program, the viewer among them: not without it.
  set(system_test_dirs sim gateway firmware tools portability security deploy soak)
  if(NOT PASILLO_BUILD_VIEWER)
    list(REMOVE_ITEM system_test_dirs tools deploy)
  endif()
  foreach(dir ${system_test_dirs})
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
