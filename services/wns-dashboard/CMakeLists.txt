# wns-dashboard: DDS to the Foxglove WebSocket protocol, and a built-in page
# (page.html, embedded at configure time as a raw string header).
find_package(Boost 1.74 REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)

set(page ${CMAKE_CURRENT_SOURCE_DIR}/page.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${page})
file(READ ${page} WNS_PAGE_HTML)
string(FIND "${WNS_PAGE_HTML}" ")wnspage\"" page_delimiter)
if(NOT page_delimiter EQUAL -1)
  message(FATAL_ERROR "page.html contains the raw string delimiter )wnspage\"")
endif()
configure_file(page_asset.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/page_asset.hpp @ONLY)

# The pure parts (JSON forms, protocol ops and frames, client queue, keys), unit-tested in tests/dashboard.
add_library(wns_dashboard_core channels.cpp foxglove.cpp frame_queue.cpp json_convert.cpp options.cpp)
target_include_directories(wns_dashboard_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(wns_dashboard_core PUBLIC wns_idl wns_dds wns_service nlohmann_json::nlohmann_json
  PRIVATE wns_warnings)

# The HTTP and WebSocket server (Boost.Beast).
add_library(wns_dashboard_server server.cpp ws_session.cpp smoothed_track.cpp)
target_link_libraries(wns_dashboard_server PUBLIC wns_dashboard_core wns_mcap Boost::headers Boost::system Threads::Threads
  PRIVATE wns_warnings)

add_executable(wns-dashboard main.cpp)
target_include_directories(wns-dashboard PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(wns-dashboard PRIVATE wns_dashboard_server wns_dds wns_service wns_warnings)
