# Navigation core tests: median filter, principal axis, potential field, ND,
# navigator scenes and the real URG-04LX log, against reference implementations.
find_package(Eigen3 REQUIRED NO_MODULE)
pasillo_add_test(test_nav
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_median_filter.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_principal_axis.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_potential_field.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_nd.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_clear_heading.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_nd_pocket.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_navigator.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_real_log.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_config.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_scan_pipeline.cpp
  LIBS Eigen3::Eigen)
pasillo_add_test(test_obstacle_sectors SOURCES test_obstacle_sectors.cpp)
