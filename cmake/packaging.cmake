# The Debian packages (docs/DEPLOYMENT.md): `cpack` in the build folder makes one
# .deb per component of cmake/PasilloInstall.cmake, for the architecture the
# toolchain builds for, its Depends from dpkg-shlibdeps, the /etc files of
# deploy/layout.txt as conffiles and the maintainer scripts of cmake/debian/.

# The Debian architecture of the compiler's target (arm64 from the aarch64 cross
# toolchain), never the build host's.
function(pasillo_debian_architecture out)
  set(arch "")
  find_program(PASILLO_DPKG_ARCHITECTURE dpkg-architecture)
  if(CMAKE_LIBRARY_ARCHITECTURE AND PASILLO_DPKG_ARCHITECTURE)
    execute_process(COMMAND ${PASILLO_DPKG_ARCHITECTURE} -t ${CMAKE_LIBRARY_ARCHITECTURE} -qDEB_HOST_ARCH
      OUTPUT_VARIABLE arch OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  endif()
  if(NOT arch)
    set(by_processor_x86_64 amd64)
    set(by_processor_aarch64 arm64)
    set(by_processor_armv7l armhf)
    set(arch ${by_processor_${CMAKE_SYSTEM_PROCESSOR}})
  endif()
  if(NOT arch)
    message(FATAL_ERROR "packaging: no Debian architecture for ${CMAKE_SYSTEM_PROCESSOR}")
  endif()
  set(${out} ${arch} PARENT_SCOPE)
endfunction()

# pasillo_debian_control(PACKAGE TARGET_UNIT SERVICES): its conffiles (deploy/install.sh
# --list) and maintainer scripts in build/packaging/PACKAGE/, for CPack's control.tar;
# SERVICES is the glob of the services its removal stops.
function(pasillo_debian_control package target_unit services)
  set(dir ${CMAKE_BINARY_DIR}/packaging/${package})
  execute_process(COMMAND ${PROJECT_SOURCE_DIR}/deploy/install.sh --list ${package} --prefix /usr
      --sysconfdir /etc --unitdir /lib/systemd/system
    OUTPUT_VARIABLE listed COMMAND_ERROR_IS_FATAL ANY)
  string(REGEX MATCHALL "(copy|host) /etc/[^\n]+" conffiles "${listed}")
  list(TRANSFORM conffiles REPLACE "^[a-z]+ " "")
  list(JOIN conffiles "\n" conffiles)
  file(WRITE ${dir}/conffiles "${conffiles}\n")
  set(PASILLO_DEB_PACKAGE ${package})
  set(PASILLO_DEB_TARGET_UNIT ${target_unit})
  set(PASILLO_DEB_SERVICES ${services})
  set(control ${dir}/conffiles)
  foreach(script postinst prerm postrm)
    configure_file(${PROJECT_SOURCE_DIR}/cmake/debian/${script}.in ${dir}/${script} @ONLY
      FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
    list(APPEND control ${dir}/${script})
  endforeach()
  string(TOUPPER ${package} upper)
  set(CPACK_DEBIAN_${upper}_PACKAGE_CONTROL_EXTRA "${control}" PARENT_SCOPE)
endfunction()

# The conffiles lists are made here: a changed layout.txt or a file added to
# deploy/ re-runs the configure step at the next build.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/layout.txt)
file(GLOB_RECURSE pasillo_deploy_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/*)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME pasillo)
set(CPACK_PACKAGE_VENDOR pasillo)
set(CPACK_PACKAGE_CONTACT "pasillo maintainers <pasillo@localhost>")
# /etc and /lib/systemd/system are absolute: everything is staged under DESTDIR,
# the programs in /usr/bin (whatever CMAKE_INSTALL_PREFIX a source install uses).
set(CPACK_SET_DESTDIR ON)
set(CPACK_INSTALL_PREFIX /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)
pasillo_debian_architecture(CPACK_DEBIAN_PACKAGE_ARCHITECTURE)
# A cross build against a sysroot: dpkg-shlibdeps through cmake/debian/shlibdeps_sysroot.sh.in.
if(CMAKE_CROSSCOMPILING AND CMAKE_SYSROOT)
  set(PASILLO_DEB_SYSROOT ${CMAKE_SYSROOT})
  set(PASILLO_DEB_OBJDUMP ${CMAKE_OBJDUMP})
  set(PASILLO_DEB_SHLIBDEPS ${CMAKE_BINARY_DIR}/packaging/shlibdeps_sysroot.sh)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/debian/shlibdeps_sysroot.sh.in ${PASILLO_DEB_SHLIBDEPS} @ONLY
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/debian/cpack_project_config.cmake.in
    ${CMAKE_BINARY_DIR}/packaging/cpack_project_config.cmake @ONLY)
  set(CPACK_PROJECT_CONFIG_FILE ${CMAKE_BINARY_DIR}/packaging/cpack_project_config.cmake)
endif()

set(CPACK_COMPONENTS_ALL pasillo)
set(CPACK_DEBIAN_PASILLO_PACKAGE_NAME pasillo)
set(CPACK_DEBIAN_PASILLO_DESCRIPTION "corridor-following yaw control from a 2D laser: the companion board
The laser driver, median filter, ND navigator, F28335 gateway, the pasillo CLI
and launcher, the Fast DDS profiles, default configs, launch files and systemd
units. Enable with: systemctl enable --now pasillo-companion.target")
# useradd (postinst); the Discovery Server wrapper runs `fastdds discovery`.
set(CPACK_DEBIAN_PASILLO_PACKAGE_DEPENDS "passwd")
set(CPACK_DEBIAN_PASILLO_PACKAGE_SUGGESTS "fastdds-tools")
pasillo_debian_control(pasillo pasillo-companion.target pasillo-*.service)

if(TARGET pasillo-viewer)
  list(APPEND CPACK_COMPONENTS_ALL pasillo-ground)
  set(CPACK_DEBIAN_PASILLO-GROUND_PACKAGE_NAME pasillo-ground)
  set(CPACK_COMPONENT_PASILLO-GROUND_DEPENDS pasillo)
  set(CPACK_DEBIAN_PASILLO-GROUND_DESCRIPTION "corridor-following yaw control from a 2D laser: the ground PC
The OpenCV viewer, the ground PC's target (standby navigator, viewer,
Discovery Server) and launch files. Enable with:
systemctl enable --now pasillo-ground.target")
  set(CPACK_DEBIAN_PASILLO-GROUND_PACKAGE_RECOMMENDS "fastdds-tools")
  pasillo_debian_control(pasillo-ground pasillo-ground.target pasillo-viewer@*.service)
endif()

if(NOT CMAKE_CROSSCOMPILING)
  list(APPEND CPACK_COMPONENTS_ALL pasillo-sim)
  set(CPACK_DEBIAN_PASILLO-SIM_PACKAGE_NAME pasillo-sim)
  set(CPACK_DEBIAN_PASILLO-SIM_DESCRIPTION "corridor-following yaw control from a 2D laser: the bench tools
The simulator (laser, F28335 and airframe), the firmware as a Linux process
and the URG-04LX and XBee emulators, for rehearsals without the vehicle.")
endif()

include(CPack)
