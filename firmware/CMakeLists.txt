# The F28335 firmware: the portable app (C++14 on core, static memory only),
# the host port (pasillo-firmware-host on serial devices / ptys) and, checked
# by tests, the register-level F28335 port.
add_library(pasillo_firmware_app STATIC
  app/app.cpp
  app/failsafe.cpp
  app/firmware_config.cpp
  app/link_endpoint.cpp
  app/task_set.cpp
  app/yaw_pwm.cpp)
add_library(pasillo::firmware_app ALIAS pasillo_firmware_app)
target_include_directories(pasillo_firmware_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_firmware_app PUBLIC pasillo::core)
set_target_properties(pasillo_firmware_app PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(pasillo_firmware_app PRIVATE -fno-exceptions -fno-rtti)
pasillo_target_warnings(pasillo_firmware_app)

add_subdirectory(port/host)
