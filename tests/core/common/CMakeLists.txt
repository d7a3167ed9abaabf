# The parameter description facility (core/common/params.hpp) over the core tables.
pasillo_add_test(test_core_params SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_params.cpp)
