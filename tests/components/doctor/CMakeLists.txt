# `pasillo doctor`: the request/offered rules and the checks (units), and the real command against
# test participants on a fresh loopback domain, one fault per test (docs/DOCTOR.md).
find_package(nlohmann_json 3 REQUIRED)
pasillo_add_test(test_doctor_qos SOURCES test_doctor_qos.cpp LIBS pasillo_cli_doctor)
pasillo_add_test(test_doctor_checks SOURCES test_doctor_checks.cpp LIBS pasillo_cli_doctor)

pasillo_add_test(test_doctor SOURCES test_doctor.cpp
  LIBS pasillo_testkit_dds nlohmann_json::nlohmann_json)
target_compile_definitions(test_doctor PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>")
add_dependencies(test_doctor pasillo)

# A secure participant seen by a plain doctor (the security tests' material).
find_program(PASILLO_OPENSSL openssl)
find_program(PASILLO_FLOCK flock)
if(PASILLO_OPENSSL AND PASILLO_FLOCK)
  pasillo_add_test(test_doctor_secure SOURCES test_doctor_secure.cpp
    LIBS pasillo_testkit_dds nlohmann_json::nlohmann_json)
  target_compile_definitions(test_doctor_secure PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>"
    PASILLO_SECURITY_TEST_DIR="${PROJECT_SOURCE_DIR}/tests/security"
    PASILLO_SECURITY_MATERIAL="${CMAKE_CURRENT_BINARY_DIR}/material")
  add_dependencies(test_doctor_secure pasillo)
endif()

# The real chain up to the filter, as doctor lists it.
pasillo_add_test(test_doctor_chain SOURCES test_doctor_chain.cpp
  LIBS pasillo_testkit_dds nlohmann_json::nlohmann_json)
target_compile_definitions(test_doctor_chain PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>"
  PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
  PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
  PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>")
add_dependencies(test_doctor_chain pasillo pasillo-urg-emulator pasillo-laser pasillo-filter)
