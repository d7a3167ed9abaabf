# The navigator process: its selection rules.
pasillo_add_test(test_nav_selection SOURCES test_selection.cpp LIBS pasillo_nav_selection)
pasillo_add_test(test_command_hold SOURCES test_command_hold.cpp)
target_include_directories(test_command_hold PRIVATE ${PROJECT_SOURCE_DIR})
