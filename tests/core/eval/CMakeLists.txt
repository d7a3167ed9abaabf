# The free-command share against a sampled reference and hand-made scans.
pasillo_add_test(test_free_command SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_free_command.cpp
  LIBS pasillo::eval)
