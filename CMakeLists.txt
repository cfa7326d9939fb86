cmake_minimum_required(VERSION 3.22)
project(wns_gps VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# A set of system services packaged for Debian: /usr unless told otherwise.
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX /usr CACHE PATH "Install prefix" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)

option(WNS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WNS_BUILD_TESTS "Build the tests" ON)
option(WNS_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(WNS_FUZZ "Build only the decoder libraries and their libFuzzer targets (clang)" OFF)

# Warnings and sanitizers as an interface target every project target links.
add_library(wns_warnings INTERFACE)
target_compile_options(wns_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(WNS_SANITIZE)
  target_compile_options(wns_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(wns_warnings INTERFACE -fsanitize=address,undefined)
endif()
if(WNS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WNS_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  # Every library gets fuzzer coverage and the sanitizers; tests/fuzz links the fuzzer's main.
  # -O1 and line tables only, as libFuzzer builds usually are: quicker to build, same findings.
  target_compile_options(wns_warnings INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
    -O1 -gline-tables-only)
  target_link_options(wns_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GeographicLib REQUIRED MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

add_library(GeographicLib::GeographicLib UNKNOWN IMPORTED)
set_target_properties(GeographicLib::GeographicLib PROPERTIES
  IMPORTED_LOCATION "${GeographicLib_LIBRARIES}"
  INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}")

add_subdirectory(common/nav)

# The fuzz build: the decoders' libraries and their fuzz targets, nothing
# that needs DDS code generation.
if(WNS_FUZZ)
  foreach(module pdr io gnss mcap)  # io: only its frame codec (common/io/CMakeLists.txt)
    add_subdirectory(common/${module})
  endforeach()
  add_subdirectory(tests/fuzz)
  return()
endif()

# The libraries, each after those it links: the core (above), the front end,
# I/O, GNSS, simulation, the services' support, fusion, the DDS types and
# adapters, recording, export. Then the services, then what tests and
# packages them.
foreach(module pdr io gnss sim service fusion)
  add_subdirectory(common/${module})
endforeach()
add_subdirectory(idl)
foreach(module dds mcap export)
  add_subdirectory(common/${module})
endforeach()

# The services, each after the services whose libraries it links
# (wns-record's file side: wns-export; wns-fusion's options: wns-replay).
foreach(service gateway-common wns-sim wns-pdr wns-gnss wns-fuse wns-sensor-gateway wns-gnss-gateway wns-fusion
                wns-echo wns-dashboard wns-record wns-replay wns-info wns-export)
  add_subdirectory(services/${service})
endforeach()

if(WNS_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
if(WNS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(WNS_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()

# Installation rules and the Debian package (deploy/CMakeLists.txt).
add_subdirectory(deploy)
