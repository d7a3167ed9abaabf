# `pasillo chaos`: the chaos flights' harness (schedule, processes, network
# namespace, report); no DDS: it drives real processes and reads the
# simulator's findings (docs/RELIABILITY.md).
# libnetfilter_queue: the NFQUEUE delayer for dds_delay / dds_reorder without sch_netem.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETFILTER_QUEUE REQUIRED IMPORTED_TARGET libnetfilter_queue)
find_package(Threads REQUIRED)
add_library(pasillo_cli_chaos STATIC chaos_schedule.cpp chaos_report.cpp chaos_process.cpp
  packet_delayer.cpp nfqueue_rule.cpp chaos_net.cpp chaos_flight.cpp chaos_command.cpp)
target_include_directories(pasillo_cli_chaos PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_chaos PUBLIC CLI11::CLI11 pasillo_launch Threads::Threads
                                        PRIVATE nlohmann_json::nlohmann_json
                                                PkgConfig::NETFILTER_QUEUE)
target_compile_definitions(pasillo_cli_chaos PRIVATE
  PASILLO_CHAOS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pasillo_target_warnings(pasillo_cli_chaos)
pasillo_forbid_dependency(pasillo_cli_chaos fastrtps fastcdr pasillo_idl pasillo_dds)
