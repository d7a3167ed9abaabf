# pasillo_core: the portable C++14 heart (no heap, no exceptions, no RTTI, no I/O).
file(GLOB PASILLO_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scip/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/filter/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/nav/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/link/*.cpp)

add_library(pasillo_core STATIC ${PASILLO_CORE_SOURCES})
add_library(pasillo::core ALIAS pasillo_core)
target_include_directories(pasillo_core PUBLIC ${PROJECT_SOURCE_DIR})
set_target_properties(pasillo_core PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(pasillo_core PRIVATE -fno-exceptions -fno-rtti)
pasillo_target_warnings(pasillo_core)
# The kernels are written for the vectoriser (unrolled rows, restrict
# pointers); -O3 lets GCC use it fully (the 100x100 potential grid runs ~3x
# faster than at -O2; see docs/PERFORMANCE.md).
target_compile_options(pasillo_core PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
