# ND against MRPT's CHolonomicND on the real logs (docs/PERFORMANCE.md "ND against
# MRPT"). Benchmark-only peer: built only when Debian's libmrpt-nav-dev is installed
# (scripts/setup_bench.sh); nothing else needs it.
find_package(MRPT QUIET COMPONENTS nav)
if(NOT TARGET mrpt::nav)
  message(STATUS "MRPT nav not found: nd_vs_mrpt not built (scripts/setup_bench.sh installs it)")
  return()
endif()
add_executable(nd_vs_mrpt nd_vs_mrpt.cpp mrpt_nd_peer.cpp mrpt_obstacles.cpp)
target_link_libraries(nd_vs_mrpt PRIVATE pasillo::core pasillo::eval pasillo_scan_log mrpt::nav)
pasillo_target_warnings(nd_vs_mrpt)

# The scan-to-sectors conversion against a marching reference; a one-pass smoke run.
pasillo_add_test(test_mrpt_obstacles SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_mrpt_obstacles.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mrpt_obstacles.cpp)
add_test(NAME nd_vs_mrpt_smoke COMMAND nd_vs_mrpt --passes 1
  ${PASILLO_SHARED_DIR}/data/real/carmen/aces-corrected.log.gz)
if(TARGET pasillo)
  add_test(NAME free_share_same_in_nav_offline_and_bench
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/same_share.sh $<TARGET_FILE:pasillo> $<TARGET_FILE:nd_vs_mrpt>
            ${PASILLO_SHARED_DIR}/data/real/urg04lx-breezyslam/exp1.dat)
endif()
