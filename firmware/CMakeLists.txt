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

# Issue 16: the Cortex-M4 images for qemu's mps2-an386 (firmware/port/mps2_an386), built by
# scripts/firmware_m4.sh with arm-none-eabi-g++: `cmake --build B --target firmware-m4`, or the
# CTest fixture firmware_m4_image (tests/firmware; tests that run the image in qemu require it).
find_program(PASILLO_ARM_NONE_EABI_GXX arm-none-eabi-g++)
if(PASILLO_ARM_NONE_EABI_GXX)
  set(PASILLO_FIRMWARE_M4_DIR ${CMAKE_BINARY_DIR}/firmware-m4 CACHE INTERNAL "")
  add_custom_target(firmware-m4 COMMAND ${PROJECT_SOURCE_DIR}/scripts/firmware_m4.sh
    ${PROJECT_SOURCE_DIR} ${PASILLO_FIRMWARE_M4_DIR} USES_TERMINAL)
endif()
