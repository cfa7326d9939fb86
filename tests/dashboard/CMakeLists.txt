# wns-dashboard: unit tests of the pure parts and the in-process server, and
# the multi-process tests (pipeline, dashboard, WebSocket client, Chromium)
# in a network namespace like tests/system.
if(NOT TARGET wns_dashboard_server)
  return()
endif()

add_executable(test_dashboard test_json_convert.cpp test_foxglove.cpp test_server.cpp)
target_link_libraries(test_dashboard PRIVATE wns_dashboard_server wns_test_support wns_warnings)
gtest_discover_tests(test_dashboard)

# The WebSocket client the system test runs against a live dashboard.
find_package(Boost 1.74 REQUIRED COMPONENTS system)
add_executable(dashboard_ws_client dashboard_ws_client.cpp)
target_link_libraries(dashboard_ws_client PRIVATE Boost::headers Boost::system nlohmann_json::nlohmann_json
  wns_warnings)

# The end-to-end tests run the whole pipeline.
foreach(name dashboard_pipeline dashboard_chromium)
  add_test(NAME system.${name}
    COMMAND ${CMAKE_SOURCE_DIR}/tests/system/run_in_netns.sh ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh
            ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(system.${name} PROPERTIES TIMEOUT 180)
endforeach()

# The track channels through the Foxglove protocol's reference client (npm @foxglove/ws-protocol): needs npm.
find_program(NODE node)
find_program(NPM npm)
if(NODE AND NPM)
  add_test(NAME system.dashboard_reference_client
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/foxglove_reference_client_outer.sh ${CMAKE_BINARY_DIR}/dashboard-node
            ${CMAKE_BINARY_DIR}/bin)
  set_tests_properties(system.dashboard_reference_client PROPERTIES TIMEOUT 300 LABELS "network")
endif()
