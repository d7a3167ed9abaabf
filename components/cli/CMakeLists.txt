# `pasillo`: the host command line. main.cpp parses and dispatches; each family of
# subcommands is a library of its own with only what it needs (commands.hpp declares
# their options and entry points):
#   offline/  scip decode, nav offline, SVG scenes: the core and the log reader, no DDS;
#             recordings (nav offline FILE.mcap, nav replay): MCAP and the IDL types
#   rta/      response-time analysis: no DDS
#   sim/      sim batch: the simulation library and the configuration loaders
#   live/     topic list/echo/hz/pub, laser, nav select: DDS
#   launch/   launch files, the process supervisor and `pasillo launch`: no DDS
#   config/   config describe: the parameter tables, no DDS
#   chaos/    chaos flights: real processes under a seeded fault schedule, no DDS
#   bag/      bag info/export/check/recover: MCAP recordings (export decodes with the IDL types)
#   param/    param list|describe|get|set|dump|load: a running node's parameters (DDS)
#   record/   record: DDS topics into MCAP files (raw CDR); play/ publishes them again
#   doctor/   doctor: what is wrong with a running system (discovery, diagnostics, /dev/shm)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_subdirectory(offline)
add_subdirectory(rta)
add_subdirectory(sim)
add_subdirectory(live)
add_subdirectory(launch)
add_subdirectory(config)
add_subdirectory(chaos)
add_subdirectory(bag)
add_subdirectory(record)
add_subdirectory(play)
add_subdirectory(param)
add_subdirectory(doctor)

add_executable(pasillo main.cpp)
target_link_libraries(pasillo PRIVATE pasillo_cli_offline pasillo_cli_recording pasillo_cli_rta pasillo_cli_sim
                                      pasillo_cli_live pasillo_cli_launch pasillo_cli_config pasillo_cli_chaos
                                      pasillo_cli_bag
                                      pasillo_cli_record pasillo_cli_play pasillo_cli_param pasillo_cli_doctor
                                      CLI11::CLI11)
pasillo_target_warnings(pasillo)
