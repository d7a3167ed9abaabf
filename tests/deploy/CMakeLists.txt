# Deployment tests: the two-host flight in two network namespaces (needs root:
# `ip netns`, veth, nftables or tc netem), once per network profile, and the
# systemd units and install script. `secure` is DDS Security over the veth.
add_executable(test_two_host test_two_host.cpp)
target_link_libraries(test_two_host PRIVATE pasillo_testkit_dds GTest::gtest)
find_program(PASILLO_IP_PROGRAM ip PATHS /usr/sbin /sbin REQUIRED)
target_compile_definitions(test_two_host PRIVATE PASILLO_CLI="$<TARGET_FILE:pasillo>"
  IP_PROGRAM="${PASILLO_IP_PROGRAM}")
pasillo_target_warnings(test_two_host)
add_dependencies(test_two_host pasillo pasillo-sim pasillo-laser pasillo-filter
  pasillo-navigator pasillo-gateway pasillo-viewer)

set(two_host_net ${CMAKE_CURRENT_SOURCE_DIR}/two_host_net.sh)
add_test(NAME two_host_net_up COMMAND ${two_host_net} up)
add_test(NAME two_host_net_down COMMAND ${two_host_net} down)
set_tests_properties(two_host_net_up PROPERTIES FIXTURES_SETUP two_host_net)
set_tests_properties(two_host_net_down PROPERTIES FIXTURES_CLEANUP two_host_net)
foreach(profile lan discovery secure)
  add_test(NAME TwoHost.${profile}
    COMMAND ${PASILLO_IP_PROGRAM} netns exec pasillo-companion $<TARGET_FILE:test_two_host> --profile ${profile})
  set_tests_properties(TwoHost.${profile} PROPERTIES
    FIXTURES_REQUIRED two_host_net RESOURCE_LOCK two_host_net RUN_SERIAL TRUE TIMEOUT 300
    ENVIRONMENT "PASILLO_SHARED_DIR=${PASILLO_SHARED_DIR}")
endforeach()

add_test(NAME deploy_install
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR})
set_tests_properties(deploy_install PROPERTIES TIMEOUT 300)

# The Debian packages: cpack, dpkg into a folder root, systemd-analyze --root (needs
# root for dpkg's chroot; 77: skipped otherwise).
add_test(NAME deploy_package
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_package.sh ${CMAKE_BINARY_DIR})
set_tests_properties(deploy_package deploy_install PROPERTIES RESOURCE_LOCK pasillo_install)
set_tests_properties(deploy_package PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
