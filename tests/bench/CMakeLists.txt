# Google Benchmark kernels (figures in docs/PERFORMANCE.md) and the
# instruction-count driver run under callgrind.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(bench_core ${bench_sources})
target_link_libraries(bench_core PRIVATE pasillo::core pasillo_test_support benchmark::benchmark benchmark::benchmark_main)
pasillo_target_warnings(bench_core)

# A quick smoke run so the suite proves the benchmarks work; figures come from
# scripts/bench.sh, never from timed assertions.
add_test(NAME bench_core_smoke COMMAND bench_core --benchmark_min_time=0.001 "--benchmark_filter=(/682|N:682)")

add_executable(instructions_per_scan instructions_per_scan.cpp)
target_link_libraries(instructions_per_scan PRIVATE pasillo::core pasillo_scan_log)
pasillo_target_warnings(instructions_per_scan)
find_program(VALGRIND valgrind)
if(VALGRIND)
  # Instruction counts are exact and repeatable, so this is a real check, not a timing.
  # 180 000 since issue 13's finding 7: the drift estimate costs ~30 000 per scan.
  add_test(NAME instructions_per_scan_budget
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/count_instructions.sh $<TARGET_FILE:instructions_per_scan>
            ${PASILLO_SHARED_DIR}/data/real/urg04lx-breezyslam/exp1.dat 180000)
endif()

add_executable(kernel_instructions kernel_instructions.cpp)
target_link_libraries(kernel_instructions PRIVATE pasillo::core pasillo_test_support)
pasillo_target_warnings(kernel_instructions)
add_subdirectory(chain)
add_subdirectory(mrpt)

# The viewer: render time and received vs rendered scan rate (docs/VIEWER.md), printed.
if(TARGET pasillo-viewer)
  find_package(CLI11 CONFIG REQUIRED)
  add_executable(viewer_rate viewer_rate.cpp)
  target_link_libraries(viewer_rate PRIVATE pasillo_viewer_render pasillo_testkit_dds CLI11::CLI11)
  target_compile_definitions(viewer_rate PRIVATE PASILLO_VIEWER="$<TARGET_FILE:pasillo-viewer>")
  add_dependencies(viewer_rate pasillo-viewer)
  pasillo_target_warnings(viewer_rate)
  add_test(NAME viewer_rate_smoke COMMAND viewer_rate --seconds 2 --iterations 5)
endif()

# Link signing (docs/PERFORMANCE.md "Link signing"): instructions per message of the
# firmware's decode + verify, checked against a budget under callgrind.
add_executable(signing_instructions signing_instructions.cpp)
target_link_libraries(signing_instructions PRIVATE pasillo::core)
pasillo_target_warnings(signing_instructions)
if(VALGRIND)
  add_test(NAME signing_instructions_budget
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/count_signing_instructions.sh
            $<TARGET_FILE:signing_instructions> 14000)
endif()

# DDS security (docs/SECURITY.md, docs/PERFORMANCE.md "DDS security"): round trips of
# rt/yaw_cmd and rt/scan between processes, loopback vs secure profile, printed.
if(TARGET pasillo_testkit_dds)
  find_package(CLI11 CONFIG REQUIRED)
  add_executable(secure_latency secure_latency.cpp)
  target_link_libraries(secure_latency PRIVATE pasillo_testkit_dds CLI11::CLI11)
  pasillo_target_warnings(secure_latency)
  # Runtime ownership-strength changes of rt/yaw_cmd under each profile (a Fast DDS 2.9
  # limitation on secure, docs/SECURITY.md), printed.
  add_executable(secure_ownership secure_ownership.cpp)
  target_link_libraries(secure_ownership PRIVATE pasillo_testkit_dds CLI11::CLI11)
  pasillo_target_warnings(secure_ownership)
endif()
