# Chaos flights: the sim's referee, pilot, link injector and control lines (unit),
# the harness's schedule and report (unit), and `pasillo chaos` itself: a short run
# of real flights under faults (label "chaos": ctest -L chaos; docs/RELIABILITY.md).
find_package(nlohmann_json 3 REQUIRED)
pasillo_add_test(test_chaos_monitor SOURCES test_chaos_monitor.cpp LIBS pasillo_sim_coupling)
pasillo_add_test(test_chaos_schedule SOURCES test_chaos_schedule.cpp
  LIBS pasillo_cli_chaos nlohmann_json::nlohmann_json)
# dds_delay / dds_reorder measured in a private network namespace of its own (skips
# without one): netem where the kernel has it, else the NFQUEUE PacketDelayer.
pasillo_add_test(test_packet_delayer SOURCES test_packet_delayer.cpp LIBS pasillo_cli_chaos)

# The short chaos run: 4 flights of the gallery (seed 3) and the pipe, 3 faults each, from a
# fixed schedule seed; bounds from the measured distribution (docs/RELIABILITY.md).
add_test(NAME chaos_flights_short
  COMMAND $<TARGET_FILE:pasillo> chaos --seed 11 --flights 4 --faults-per-flight 3
    --kinds kill9:nav_active,stop:gateway,restart:laser,laser_hangup,laser_noise,link_duplicate,link_silence,link_drop,dds_loss,dds_delay,dds_reorder,supervisor_kill
    --families gallery,pipe --variant-seeds 3
    --recovery-bound-s 6 --neutral-bound-ms 300
    --json ${CMAKE_BINARY_DIR}/chaos_flights_short.json
    --logs ${CMAKE_BINARY_DIR}/chaos_flights_short_logs
    --source-dir ${PROJECT_SOURCE_DIR})
set_tests_properties(chaos_flights_short PROPERTIES LABELS "chaos" TIMEOUT 500
  RUN_SERIAL TRUE)
# The signed link: 2 flights of the gallery, a fresh key per flight, the attacker's replay
# among the link and gateway faults; no set-point the firmware may not act on moves the pulse.
add_test(NAME chaos_flights_signed
  COMMAND $<TARGET_FILE:pasillo> chaos --signed --seed 12 --flights 2 --faults-per-flight 3
    --kinds link_replay,link_corrupt,kill9:gateway,restart:gateway,link_silence,link_duplicate
    --families gallery --variant-seeds 3
    --recovery-bound-s 6 --neutral-bound-ms 300
    --json ${CMAKE_BINARY_DIR}/chaos_flights_signed.json
    --logs ${CMAKE_BINARY_DIR}/chaos_flights_signed_logs
    --source-dir ${PROJECT_SOURCE_DIR})
set_tests_properties(chaos_flights_signed PROPERTIES LABELS "chaos" TIMEOUT 300
  RUN_SERIAL TRUE)
add_custom_target(chaos_programs DEPENDS pasillo pasillo-sim pasillo-laser pasillo-filter
  pasillo-navigator pasillo-gateway)
if(TARGET pasillo-viewer)
  add_dependencies(chaos_programs pasillo-viewer)
endif()
