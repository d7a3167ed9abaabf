# What each Debian package holds, as install() components (cmake/packaging.cmake
# builds one .deb per component; `cmake --install build` installs them all):
#   pasillo         the companion board: the CLI and launcher, laser, filter,
#                   navigator, gateway, the Discovery Server wrapper, docs and
#                   deploy/ (security templates) in share/pasillo
#   pasillo-ground  the ground PC's additions: the OpenCV viewer, the ground's
#                   target and launch files (so the vehicle never pulls OpenCV)
#   pasillo-sim     the bench: simulator, firmware host, URG and XBee emulators
# The /etc and systemd files of each package are deploy/layout.txt's, staged by
# deploy/install.sh --package into a DESTDIR (cpack's); a plain `cmake --install`
# leaves them to `deploy/install.sh ROLE`.

# pasillo_install_programs(PACKAGE TARGET...): the targets into bin, as part of
# PACKAGE. A program not built stops the install (and cpack) rather than make a
# package without it: from a partial build, `cpack -D CPACK_COMPONENTS_ALL=pasillo`.
function(pasillo_install_programs package)
  foreach(program IN LISTS ARGN)
    if(TARGET ${program})
      install(TARGETS ${program} RUNTIME DESTINATION bin COMPONENT ${package})
    endif()
  endforeach()
endfunction()

# pasillo_install_deploy_files(PACKAGE): deploy/install.sh --package PACKAGE at install time.
function(pasillo_install_deploy_files package)
  install(CODE "
    if(DEFINED ENV{DESTDIR} AND NOT \"\$ENV{DESTDIR}\" STREQUAL \"\")
      execute_process(COMMAND ${PROJECT_SOURCE_DIR}/deploy/install.sh --package ${package}
          --destdir \"\$ENV{DESTDIR}\" --prefix \"\${CMAKE_INSTALL_PREFIX}\" --sysconfdir /etc
          --unitdir /lib/systemd/system
        OUTPUT_QUIET COMMAND_ERROR_IS_FATAL ANY)
    endif()" COMPONENT ${package})
endfunction()

pasillo_install_programs(pasillo pasillo pasillo-laser pasillo-filter pasillo-navigator pasillo-gateway)
install(PROGRAMS ${CMAKE_BINARY_DIR}/bin/pasillo-discovery-server DESTINATION bin COMPONENT pasillo)
# deploy/ as the reference copy (security templates included); never security
# material generated in the tree by mistake (deploy/security/.gitignore's patterns).
install(DIRECTORY deploy/ DESTINATION share/pasillo/deploy USE_SOURCE_PERMISSIONS COMPONENT pasillo
  PATTERN .gitignore EXCLUDE PATTERN *.pem EXCLUDE PATTERN *.p7s EXCLUDE PATTERN *.srl EXCLUDE
  PATTERN *.csr EXCLUDE REGEX "/security/(material|out|identities|ca|private)(/|$)" EXCLUDE)
install(DIRECTORY docs/ DESTINATION share/pasillo/docs COMPONENT pasillo)
pasillo_install_deploy_files(pasillo)

pasillo_install_programs(pasillo-ground pasillo-viewer)
if(TARGET pasillo-viewer)
  pasillo_install_deploy_files(pasillo-ground)
endif()

# The bench is x86: a cross build (the companion's programs only) leaves it out.
if(NOT CMAKE_CROSSCOMPILING)
  pasillo_install_programs(pasillo-sim pasillo-sim pasillo-firmware-host pasillo-firmware-task-costs
    pasillo-urg-emulator pasillo-xbee-emulator)
  install(DIRECTORY sim/scenarios/ DESTINATION share/pasillo/sim/scenarios COMPONENT pasillo-sim)
endif()
