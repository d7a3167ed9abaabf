# Parameters at run time: the whole-set check and --save without DDS, the server and
# client over a loopback domain, and the real navigators changed by `pasillo param`.
pasillo_add_test(test_param_update SOURCES test_param_update.cpp
  LIBS pasillo_params_text pasillo_config)
pasillo_add_test(test_yaml_values SOURCES test_yaml_values.cpp
  LIBS pasillo_params_text pasillo_config)
target_compile_definitions(test_yaml_values PRIVATE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
pasillo_add_test(test_param_server SOURCES test_param_server.cpp
  LIBS pasillo::params pasillo_testkit)
target_compile_definitions(test_param_server PRIVATE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

pasillo_add_test(test_param_live SOURCES test_param_live.cpp LIBS pasillo::dds pasillo_testkit)
target_compile_definitions(test_param_live PRIVATE
  PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PASILLO_CLI="$<TARGET_FILE:pasillo>"
  PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>"
  PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>"
  PASILLO_GATEWAY="$<TARGET_FILE:pasillo-gateway>"
  PASILLO_LASER="$<TARGET_FILE:pasillo-laser>")
add_dependencies(test_param_live pasillo pasillo-navigator pasillo-filter pasillo-gateway
  pasillo-laser)
