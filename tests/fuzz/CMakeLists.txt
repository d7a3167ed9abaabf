# libFuzzer targets (clang only): configure with -DPASILLO_BUILD_FUZZERS=ON.
# Run e.g.: build-fuzz/tests/fuzz/fuzz_scip_parser -max_total_time=60 tests/fuzz/corpus/scip
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "PASILLO_BUILD_FUZZERS needs clang++; fuzz targets skipped")
  return()
endif()

# The core is built again with the sanitizers so that its bugs are caught too.
file(GLOB PASILLO_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/common/*.cpp
  ${PROJECT_SOURCE_DIR}/core/scip/*.cpp)

add_executable(fuzz_scip_parser fuzz_scip_parser.cpp ${PASILLO_FUZZ_CORE_SOURCES})
target_include_directories(fuzz_scip_parser PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_scip_parser PRIVATE -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(fuzz_scip_parser PRIVATE -fsanitize=fuzzer,address,undefined)
pasillo_target_warnings(fuzz_scip_parser)

# Serial link: XBee frame parser (both API modes), API frames and messages.
file(GLOB PASILLO_FUZZ_LINK_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/link/*.cpp)
add_executable(fuzz_link_parser fuzz_link_parser.cpp ${PASILLO_FUZZ_LINK_SOURCES}
  ${PROJECT_SOURCE_DIR}/core/common/status.cpp)
target_include_directories(fuzz_link_parser PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_link_parser PRIVATE -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(fuzz_link_parser PRIVATE -fsanitize=fuzzer,address,undefined)
pasillo_target_warnings(fuzz_link_parser)

# The SCIP session: sensor bytes and commands in any order (uses the same core build).
add_executable(fuzz_scip_session fuzz_scip_session.cpp ${PASILLO_FUZZ_CORE_SOURCES})
target_include_directories(fuzz_scip_session PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(fuzz_scip_session PRIVATE -fsanitize=fuzzer,address,undefined
  -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(fuzz_scip_session PRIVATE -fsanitize=fuzzer,address,undefined)
pasillo_target_warnings(fuzz_scip_session)

# The file and message readers: the libraries they live in are instrumented in this
# tree (cmake/PasilloCompileOptions.cmake), so each target links them as they are.
# pasillo_add_fuzzer(NAME SOURCE [SOURCE...] LIBS lib... [DEFINES def...])
function(pasillo_add_fuzzer name source)
  cmake_parse_arguments(ARG "" "" "LIBS;DEFINES" ${ARGN})
  add_executable(${name} ${source} ${ARG_UNPARSED_ARGUMENTS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  pasillo_target_warnings(${name})
endfunction()

# Every component's configuration file (the viewer reads the navigator's).
foreach(reader laser filter navigator)
  string(TOUPPER ${reader} READER)
  pasillo_add_fuzzer(fuzz_${reader}_config fuzz_config.cpp LIBS pasillo_config
    DEFINES PASILLO_FUZZ_CONFIG_${READER}=1)
endforeach()
pasillo_add_fuzzer(fuzz_gateway_config fuzz_config.cpp LIBS pasillo_gateway_link
  DEFINES PASILLO_FUZZ_CONFIG_GATEWAY=1)
pasillo_add_fuzzer(fuzz_firmware_config fuzz_config.cpp LIBS pasillo_firmware_host_port
  DEFINES PASILLO_FUZZ_CONFIG_FIRMWARE=1)
# Scenario files, launch files, recorded logs (through the core pipeline).
pasillo_add_fuzzer(fuzz_scenario fuzz_scenario.cpp LIBS pasillo_sim)
pasillo_add_fuzzer(fuzz_launch_file fuzz_launch_file.cpp LIBS pasillo_launch)
pasillo_add_fuzzer(fuzz_scan_log fuzz_scan_log.cpp LIBS pasillo_scan_log pasillo::core)
# `pasillo topic pub` JSON (topic_json.cpp alone: no participant is needed).
find_package(nlohmann_json 3 REQUIRED)
pasillo_add_fuzzer(fuzz_topic_json fuzz_topic_json.cpp
  ${PROJECT_SOURCE_DIR}/components/cli/live/topic_json.cpp
  LIBS pasillo::idl nlohmann_json::nlohmann_json)
# rt/yaw_cmd through the gateway's conversion and link session to the firmware's parser.
pasillo_add_fuzzer(fuzz_yaw_command fuzz_yaw_command.cpp
  LIBS pasillo_link_conversions pasillo_gateway_link pasillo_firmware_app)
# The link signing key file (pasillo-gateway --link-key, pasillo-firmware-host).
pasillo_add_fuzzer(fuzz_link_key_file fuzz_link_key_file.cpp LIBS pasillo_link_key_file)
# MCAP files (components/common/mcap): the streaming reader behind `pasillo bag`,
# check() and recover() (whose output must be sound).
pasillo_add_fuzzer(fuzz_mcap_reader fuzz_mcap_reader.cpp LIBS pasillo_mcap)
# `pasillo bag export`'s decoding of recorded CDR bytes (message_json.cpp, csv_row.cpp, to_json).
pasillo_add_fuzzer(fuzz_bag_export fuzz_bag_export.cpp
  ${PROJECT_SOURCE_DIR}/components/cli/bag/message_json.cpp
  ${PROJECT_SOURCE_DIR}/components/cli/bag/csv_row.cpp
  ${PROJECT_SOURCE_DIR}/components/cli/live/topic_json.cpp
  LIBS pasillo_recorded_message nlohmann_json::nlohmann_json)
