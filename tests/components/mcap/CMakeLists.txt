# The MCAP codec (components/common/mcap): record layouts, round trips, cut and
# corrupted files, and the MCAP project's own TypeScript reader on our files.
pasillo_add_test(test_mcap_records SOURCES test_mcap_records.cpp LIBS pasillo_mcap)
pasillo_add_test(test_mcap_codec SOURCES test_mcap_codec.cpp LIBS pasillo_mcap)
target_include_directories(test_mcap_codec PRIVATE ${PROJECT_SOURCE_DIR})

# Sample files for the independent reader (and the fuzz seed).
add_executable(mcap_write_samples mcap_write_samples.cpp)
target_include_directories(mcap_write_samples PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mcap_write_samples PRIVATE pasillo_mcap)
pasillo_target_warnings(mcap_write_samples)

# @mcap/core (McapIndexedReader, McapStreamReader) from the npm registry into the
# build tree (tests/components/mcap/npm/package-lock.json), then on our files.
find_program(PASILLO_NODE node)
find_program(PASILLO_NPM npm)
if(PASILLO_NODE AND PASILLO_NPM)
  add_test(NAME mcap_independent_reader
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/independent_reader_test.sh
      ${CMAKE_BINARY_DIR}/npm $<TARGET_FILE:mcap_write_samples>
      ${CMAKE_CURRENT_BINARY_DIR}/independent_reader)
  set_tests_properties(mcap_independent_reader PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# Attachments and metadata, the streaming reader's memory bound, recovery of cut files,
# one writer for several files, the pull cursor in log-time order.
foreach(name attachments streaming recover writer_reopen log_time_cursor)
  pasillo_add_test(test_mcap_${name} SOURCES test_mcap_${name}.cpp LIBS pasillo_mcap)
  target_include_directories(test_mcap_${name} PRIVATE ${PROJECT_SOURCE_DIR})
endforeach()

# Streaming read throughput on a file (docs/PERFORMANCE.md).
add_executable(mcap_read_bench mcap_read_bench.cpp)
target_include_directories(mcap_read_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mcap_read_bench PRIVATE pasillo_mcap)
pasillo_target_warnings(mcap_read_bench)

# Recovered files (mcap::recover on cut recordings) for the independent reader.
add_executable(mcap_write_recovered mcap_write_recovered.cpp)
target_include_directories(mcap_write_recovered PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mcap_write_recovered PRIVATE pasillo_mcap)
pasillo_target_warnings(mcap_write_recovered)
if(PASILLO_NODE AND PASILLO_NPM)
  add_test(NAME mcap_independent_reader_recovered
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/independent_recovered_test.sh
      ${CMAKE_BINARY_DIR}/npm $<TARGET_FILE:mcap_write_recovered>
      ${CMAKE_CURRENT_BINARY_DIR}/independent_recovered)
  set_tests_properties(mcap_independent_reader_recovered PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()
