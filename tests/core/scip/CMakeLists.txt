# SCIP 2.0 codec tests.
pasillo_add_test(test_scip SOURCES
  test_encoding.cpp
  test_command.cpp
  test_parser.cpp
  test_parser_resync.cpp
  test_scan_helpers.cpp
  test_reply_encoder.cpp
  test_fuzz_regressions.cpp
  test_command_check.cpp
  test_scan_timing.cpp
  test_session.cpp
  test_responder.cpp)
target_compile_definitions(test_scip PRIVATE PASILLO_SCIP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
