# rt/diagnostics: the library's unit tests (time injected) and, in the process
# tests, the real components' statuses going WARN/ERROR/STALE.
pasillo_add_test(test_diagnostics
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_frequency_status.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_updater_and_table.cpp
  LIBS pasillo::diagnostics)
