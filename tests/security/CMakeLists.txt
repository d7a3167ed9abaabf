# DDS Security (issue 7, section 2): the material script, the secure profile's
# access control against real processes (gateway + firmware on ptys, laser),
# and a secure flight of the real chain in the simulator. The material is made
# by deploy/security/make_security.sh under this build folder (never committed);
# openssl and flock must be installed.
# The permissions table reader (bash: mutation fuzzing, not libFuzzer), bounded for CI:
# tests/security/fuzz_table.py; a failing input is left in the build folder.
find_program(PASILLO_PYTHON3 python3 REQUIRED)  # scripts/setup.sh installs it
add_test(NAME permissions_table_fuzz COMMAND ${PASILLO_PYTHON3}
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_table.py ${PROJECT_SOURCE_DIR}/deploy/security/make_security.sh
  ${PROJECT_SOURCE_DIR}/deploy/security/permissions.table ${CMAKE_CURRENT_BINARY_DIR}/fuzz_table 200 1)
set_tests_properties(permissions_table_fuzz PROPERTIES TIMEOUT 300)
if(NOT TARGET pasillo_testkit_dds)
  return()
endif()
find_program(PASILLO_OPENSSL openssl)
find_program(PASILLO_FLOCK flock)
if(NOT PASILLO_OPENSSL OR NOT PASILLO_FLOCK)
  message(WARNING "tests/security skipped: openssl or flock (util-linux) not found")
  return()
endif()

set(security_defs
  PASILLO_SECURITY_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  PASILLO_SECURITY_MATERIAL="${CMAKE_CURRENT_BINARY_DIR}/material")

pasillo_add_test(test_make_security SOURCES test_make_security.cpp LIBS pasillo_testkit_dds)
target_compile_definitions(test_make_security PRIVATE ${security_defs}
  PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>")
add_dependencies(test_make_security pasillo-filter)

if(TARGET pasillo-firmware-host)
  pasillo_add_test(test_secure_access SOURCES test_secure_access.cpp
    LIBS pasillo_testkit_dds pasillo_serial pasillo::firmware_app)
  target_compile_definitions(test_secure_access PRIVATE ${security_defs}
    PASILLO_GATEWAY="$<TARGET_FILE:pasillo-gateway>"
    PASILLO_FIRMWARE_HOST="$<TARGET_FILE:pasillo-firmware-host>"
    PASILLO_URG_EMULATOR="$<TARGET_FILE:pasillo-urg-emulator>"
    PASILLO_LASER="$<TARGET_FILE:pasillo-laser>")
  add_dependencies(test_secure_access pasillo-gateway pasillo-firmware-host pasillo-urg-emulator
    pasillo-laser)
endif()

if(TARGET pasillo-sim)
  pasillo_add_test(test_secure_flight SOURCES test_secure_flight.cpp LIBS pasillo_testkit_dds)
  target_compile_definitions(test_secure_flight PRIVATE ${security_defs}
    PASILLO_SIM="$<TARGET_FILE:pasillo-sim>"
    PASILLO_LASER="$<TARGET_FILE:pasillo-laser>"
    PASILLO_FILTER="$<TARGET_FILE:pasillo-filter>"
    PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>"
    PASILLO_GATEWAY="$<TARGET_FILE:pasillo-gateway>")
  add_dependencies(test_secure_flight pasillo-sim pasillo-laser pasillo-filter pasillo-navigator
    pasillo-gateway)
endif()

if(TARGET pasillo-navigator)
  pasillo_add_test(test_secure_select SOURCES test_secure_select.cpp
    LIBS pasillo_testkit_dds pasillo_test_support)
  target_compile_definitions(test_secure_select PRIVATE ${security_defs}
    PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>")
  add_dependencies(test_secure_select pasillo-navigator)
endif()

if(TARGET pasillo-navigator AND TARGET pasillo)
  pasillo_add_test(test_secure_params SOURCES test_secure_params.cpp LIBS pasillo_testkit_dds)
  target_compile_definitions(test_secure_params PRIVATE ${security_defs}
    PASILLO_CLI="$<TARGET_FILE:pasillo>"
    PASILLO_NAVIGATOR="$<TARGET_FILE:pasillo-navigator>")
  add_dependencies(test_secure_params pasillo pasillo-navigator)
endif()
