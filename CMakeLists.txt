# pasillo: corridor-following yaw control for indoor quadcopters from a 2D laser.
cmake_minimum_required(VERSION 3.22)
project(pasillo VERSION 0.1.0 LANGUAGES C CXX)

option(PASILLO_CORE_ONLY "Build only the portable core library (cross builds)" OFF)
option(PASILLO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PASILLO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PASILLO_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ON)
option(PASILLO_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(PASILLO_BUILD_VIEWER "Build pasillo-viewer, the OpenCV ground station (OFF: the arm64 companion build)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ccache, when present, shares compiled objects across build trees and worktrees.
find_program(PASILLO_CCACHE ccache)
if(PASILLO_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${PASILLO_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PASILLO_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PasilloCompileOptions)
include(PasilloDependencyCheck)

# Test and demo data lives beside the checkout, read-only.
set(PASILLO_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "Path to the shared data folder")

add_subdirectory(core)

if(NOT PASILLO_CORE_ONLY)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/idl/CMakeLists.txt)
    add_subdirectory(idl)
  endif()
  # Every program in one folder, build/bin/, where `pasillo launch` finds them.
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_subdirectory(components)
  foreach(dir sim gateway firmware)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
  # The Discovery Server wrapper sits beside the programs, where `pasillo launch` finds it.
  configure_file(deploy/systemd/pasillo-discovery-server ${CMAKE_BINARY_DIR}/bin/pasillo-discovery-server
    COPYONLY)
  unset(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  # What the companion board runs (docs/ARM64.md): the chain, the gateway, the CLI with
  # `pasillo launch`'s supervisor.
  # pasillo_ros2_package: `cmake --install` installs it.
  add_custom_target(pasillo_companion DEPENDS pasillo-laser pasillo-filter pasillo-navigator
    pasillo-gateway pasillo pasillo_ros2_package)
  # `cmake --install build --prefix P`: the programs in P/bin, the deployment
  # files and docs in P/share/pasillo (deploy/install.sh puts a host's share in /etc).
  # One component per Debian package; `cpack` in the build folder makes the .debs.
  include(PasilloInstall)
  include(packaging)
  if(PASILLO_BUILD_TESTS OR PASILLO_BUILD_BENCHMARKS OR PASILLO_BUILD_FUZZERS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()
