# Parameter tables of every component, the table-driven YAML reader, the
# deployed files against the tables, and docs/PARAMETERS.md against
# `pasillo config describe --format markdown`.
pasillo_add_test(test_config_params
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/test_tables.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_param_reader.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_deployed_files.cpp
  LIBS pasillo_config pasillo_gateway_link pasillo_firmware_host_port pasillo_sim
    pasillo_viewer_params)
target_compile_definitions(test_config_params PRIVATE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_test(NAME parameters_doc
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/parameters_doc.sh $<TARGET_FILE:pasillo>
          ${PROJECT_SOURCE_DIR}/docs/PARAMETERS.md)

# The text table of one component, and an unknown component (one line, exit 2). COMMAND
# names the target, so a cross build runs it under its emulator.
add_test(NAME config_describe_table COMMAND pasillo config describe navigator)
set_tests_properties(config_describe_table PROPERTIES PASS_REGULAR_EXPRESSION
  "nd\\.security_distance_m +float +1 +m +\\[0, 5\\]; 0 = off +Ds: ")
add_test(NAME config_describe_unknown COMMAND pasillo config describe bogus)
set_tests_properties(config_describe_unknown PROPERTIES WILL_FAIL TRUE)
