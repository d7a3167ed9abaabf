# The soak (issue 13 item 2, docs/RELIABILITY.md "Soak"): the whole chain as real
# processes at its highest rate, sampled from /proc once a second and judged for
# growth, drops and restarts. The judgment, the ledger and the CSV are unit-tested;
# soak_short runs the tool for 60 s (label soak: ctest -L soak).
add_library(pasillo_soak_judge STATIC soak_judge.cpp soak_csv.cpp scan_ledger.cpp proc_sample.cpp)
target_include_directories(pasillo_soak_judge PUBLIC ${PROJECT_SOURCE_DIR})
pasillo_target_warnings(pasillo_soak_judge)

pasillo_add_test(test_soak_judge SOURCES test_soak_judge.cpp LIBS pasillo_soak_judge)

# The tool needs every program of the chain.
if(NOT (TARGET pasillo_testkit_dds AND TARGET pasillo-viewer AND TARGET pasillo-firmware-host))
  return()
endif()
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(soak soak.cpp soak_chain.cpp chain_watch.cpp soak_plot.cpp)
target_include_directories(soak SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(soak PRIVATE pasillo_soak_judge pasillo::dds pasillo_testkit pasillo_serial
  pasillo_launch CLI11::CLI11 opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_definitions(soak PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_SHARED_DIR="${PASILLO_SHARED_DIR}"
  PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
  PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
  PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>"
  PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>"
  PASILLO_GATEWAY="$<TARGET_FILE:pasillo-gateway>"
  PASILLO_FIRMWARE_HOST="$<TARGET_FILE:pasillo-firmware-host>"
  PASILLO_VIEWER="$<TARGET_FILE:pasillo-viewer>"
  PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(soak pasillo-urg-emulator pasillo-laser pasillo-filter pasillo-navigator
  pasillo-gateway pasillo-firmware-host pasillo-viewer pasillo)
pasillo_target_warnings(soak)

# 60 s of the chain at 40 Hz x 1081 readings; alone on the machine (RUN_SERIAL): its CPU
# figures and drops are the chain's, not a neighbour test's.
# Warm-up 30 s: the recorder's heap settles in 25 s (its readers' histories and the
# compressor's buffers; steps seen at 17 and 24 s in a fresh-clone CI run, none after).
add_test(NAME soak_short COMMAND soak --seconds 60 --warmup-s 30 --out ${CMAKE_BINARY_DIR}/soak_short)
set_tests_properties(soak_short PROPERTIES LABELS "soak" RUN_SERIAL TRUE TIMEOUT 180)
