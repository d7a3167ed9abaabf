# The loopback test kit: child processes by pid, /dev/shm hygiene, fresh
# domain ids (the DDS participant helpers join it with the DDS layer).
add_library(pasillo_testkit STATIC child_process.cpp foreign_program.cpp)
target_include_directories(pasillo_testkit PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pasillo_testkit PUBLIC GTest::gtest)
pasillo_target_warnings(pasillo_testkit)

pasillo_add_test(test_testkit SOURCES test_child_process.cpp LIBS pasillo_testkit)

# The DDS half: loopback domains and samplers (needs the DDS layer).
if(TARGET pasillo::dds)
  add_library(pasillo_testkit_dds INTERFACE)
  target_link_libraries(pasillo_testkit_dds INTERFACE pasillo_testkit pasillo::dds)
  target_compile_definitions(pasillo_testkit_dds INTERFACE PASILLO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  pasillo_add_test(test_testkit_dds SOURCES test_loopback_domain.cpp LIBS pasillo_testkit_dds)
endif()

# Cross builds: preloaded into the arm64 programs under qemu-user 7.2, which lacks
# setsockopt(IP_MULTICAST_IF) (qemu_socket_shim.c, docs/ARM64.md).
if(CMAKE_CROSSCOMPILING)
  add_library(pasillo_qemu_socket_shim SHARED qemu_socket_shim.c)
  target_link_libraries(pasillo_qemu_socket_shim PRIVATE ${CMAKE_DL_LIBS})
endif()
