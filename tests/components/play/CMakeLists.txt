# `pasillo play`: recordings published again to a second recorder, real processes on loopback.
pasillo_add_test(test_play_process SOURCES test_play_process.cpp LIBS pasillo_testkit_dds pasillo_mcap)
target_compile_definitions(test_play_process PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_play_process pasillo)
