# Installation (cmake --install) and the Debian package (cpack -G DEB):
#   PREFIX/bin                    the services and tools
#   PREFIX/share/wns-gps/dds      the Fast DDS profiles (QoS, loopback, LAN, discovery client template)
#   PREFIX/lib/systemd/system     the units (deploy/systemd)
#   PREFIX/lib/sysctl.d           the UDP receive buffer limit the profiles need
#   /etc/wns-gps                  one configuration per service (conffiles in the package)
# The package is built from the targets it installs only:
#   cmake --build B --target wns-package && (cd B && cpack -G DEB)
# (deploy/test-package.sh does that and installs the result in a clean root).
include(GNUInstallDirs)

set(wns_programs
  wns-sensor-gateway wns-gnss-gateway wns-fusion wns-record wns-dashboard
  wns-echo wns-replay wns-info wns-export wns-sim wns-pdr wns-pdr-train wns-gnss wns-fuse)
set(wns_units wns-sensor-gateway wns-gnss-gateway wns-fusion wns-record wns-dashboard)
install(TARGETS ${wns_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_custom_target(wns-package)
add_dependencies(wns-package ${wns_programs})
# Installing (and so cpack) needs only what is installed, not every test.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY TRUE PARENT_SCOPE)

install(FILES dds/wns-qos.xml dds/loopback.xml dds/lan.xml dds/discovery-client.xml.in dds/discovery-server.xml.in
        DESTINATION ${CMAKE_INSTALL_DATADIR}/wns-gps/dds)

# The UDP receive buffer the profiles ask for (net.core.rmem_max).
install(FILES sysctl/60-wns-gps.conf DESTINATION lib/sysctl.d)

# The units and configurations name /usr/bin and /usr/share; another prefix
# gets its own paths written in.
set(wns_conf_dir ${CMAKE_INSTALL_FULL_SYSCONFDIR}/wns-gps)
function(wns_install_for_prefix source destination)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${source} text)
  string(REPLACE "/usr/bin/" "${CMAKE_INSTALL_FULL_BINDIR}/" text "${text}")
  string(REPLACE "/usr/share/" "${CMAKE_INSTALL_FULL_DATADIR}/" text "${text}")
  string(REPLACE "/etc/wns-gps/" "${wns_conf_dir}/" text "${text}")
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${source} CONTENT "${text}" @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${source} DESTINATION ${destination})
endfunction()

set(wns_conffiles "")
foreach(unit IN LISTS wns_units)
  wns_install_for_prefix(systemd/${unit}.service lib/systemd/system)
  wns_install_for_prefix(config/${unit}.json ${wns_conf_dir})
  string(APPEND wns_conffiles "${wns_conf_dir}/${unit}.json\n")
endforeach()

# The Discovery Server unit, its server profile filled in for this machine
# (127.0.0.1), and for a site of several hosts the drop-in and the
# configuration it makes the services read (deployment.md, "Several hosts").
wns_install_for_prefix(systemd/wns-discovery.service lib/systemd/system)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/dds/discovery-server.xml.in server_profile)
string(REPLACE "@SERVER_ADDRESS@" "127.0.0.1" server_profile "${server_profile}")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/discovery-server.xml CONTENT "${server_profile}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dds/discovery-server.xml.in)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/discovery-server.xml DESTINATION ${wns_conf_dir}/dds)
wns_install_for_prefix(config/multi-host.json ${wns_conf_dir})
wns_install_for_prefix(systemd/multi-host.conf ${CMAKE_INSTALL_DATADIR}/wns-gps/systemd)
string(APPEND wns_conffiles "${wns_conf_dir}/dds/discovery-server.xml\n${wns_conf_dir}/multi-host.json\n")

# The Debian package.
set(WNS_PACKAGE_MAINTAINER "wns-gps maintainers <wns-gps@example.org>" CACHE STRING "Maintainer field of the .deb")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME wns-gps)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${WNS_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${WNS_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "pedestrian navigation services: wearable IMU and raw GPS fused over DDS")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "pedestrian navigation services: wearable IMU and raw GPS fused over DDS\n\
 A walking navigation system (steps, step length, gyro heading) corrected by\n\
 raw GPS pseudoranges in a tightly coupled Kalman filter, as services that\n\
 exchange Fast DDS topics on this machine: the sensor and GNSS gateways, the\n\
 fusion, the recorder, with systemd units, and offline tools.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})
set(CPACK_STRIP_FILES TRUE)
# Library dependencies (libfastrtps2.9, libprotobuf32, libgeographiclib, ...)
# computed by dpkg-shlibdeps from the binaries; adduser for the postinst.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "systemd, fastdds-tools")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/debian/conffiles CONTENT "${wns_conffiles}")
list(JOIN wns_units " " wns_units_text)
foreach(script postinst prerm postrm)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/debian/${script} text)
  string(REPLACE "@UNITS@" "${wns_units_text}" text "${text}")
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/debian/${script} CONTENT "${text}" @ONLY)
  file(CHMOD ${CMAKE_CURRENT_BINARY_DIR}/debian/${script}
       PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/debian/${script})
endforeach()
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
  ${CMAKE_CURRENT_BINARY_DIR}/debian/conffiles
  ${CMAKE_CURRENT_BINARY_DIR}/debian/postinst
  ${CMAKE_CURRENT_BINARY_DIR}/debian/prerm
  ${CMAKE_CURRENT_BINARY_DIR}/debian/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
set(CPACK_OUTPUT_FILE_PREFIX ${CMAKE_BINARY_DIR}/packages)
include(CPack)

# The package installed and run in a clean Debian 12 root (deploy/test-package.sh):
# needs root and the Debian archive, and takes minutes, so it is registered
# only on request: -DWNS_PACKAGE_TEST=ON (or WNS_PACKAGE_TEST=1 in the
# environment at configure time), then ctest -L package.
set(wns_package_test_default OFF)
if("$ENV{WNS_PACKAGE_TEST}" STREQUAL "1")
  set(wns_package_test_default ON)
endif()
option(WNS_PACKAGE_TEST "Register the clean-root package test with ctest (label package)" ${wns_package_test_default})
if(WNS_PACKAGE_TEST AND WNS_BUILD_TESTS)
  add_test(NAME package.install_in_clean_root
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test-package.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}/deploy/scenarios/paper_b.json)
  set_tests_properties(package.install_in_clean_root PROPERTIES LABELS package TIMEOUT 3600 RUN_SERIAL TRUE)
endif()
