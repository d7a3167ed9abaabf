# `pasillo play`: a recording's CDR bytes published again with the recorded timing.
add_library(pasillo_cli_play STATIC play_command.cpp)
target_include_directories(pasillo_cli_play PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_cli_play PUBLIC pasillo_cli_record pasillo_recorded_message)
pasillo_target_warnings(pasillo_cli_play)
