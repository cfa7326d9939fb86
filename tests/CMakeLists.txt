# Shared test helpers (numerical Jacobians, matrix assertions).
add_library(wns_test_support INTERFACE)
target_include_directories(wns_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(wns_test_support INTERFACE Eigen3::Eigen GTest::gtest GTest::gtest_main)
target_compile_definitions(wns_test_support INTERFACE
  WNS_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
  WNS_SCENARIO_DIR="${CMAKE_SOURCE_DIR}/deploy/scenarios")

foreach(suite nav sim service pdr io gnss fusion dds system dashboard security mcap export tools)
  add_subdirectory(${suite})
endforeach()

# The repository on its own: copied into an empty directory, the demo and a
# quick subset of the suite run there (tests/repo/clean_clone.sh).
add_test(NAME repo.clean_clone COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/repo/clean_clone.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(repo.clean_clone PROPERTIES TIMEOUT 1800 PROCESSORS 2 LABELS clone)
