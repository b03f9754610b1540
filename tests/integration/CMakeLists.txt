# Real server and client processes over loopback DDS; each test uses its own domain id.
add_executable(eyeplant_integration_tests test_service.cpp test_robot.cpp process.cpp)
target_link_libraries(eyeplant_integration_tests PRIVATE eyeplant_remote eyeplant_bridge eyeplant_core eyeplant_warnings GTest::gtest_main)
target_compile_definitions(eyeplant_integration_tests PRIVATE
  EYEPLANT_BIN="$<TARGET_FILE:eyeplant>"
  EYEPLANT_SERVER_BIN="$<TARGET_FILE:eyeplant-server>"
  EYEPLANT_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml"
  EYEPLANT_TEST_SURROGATE="${CMAKE_BINARY_DIR}/test-surrogate.json"
  EYEPLANT_TEST_TMP="${CMAKE_BINARY_DIR}/integration-tmp")
add_dependencies(eyeplant_integration_tests eyeplant eyeplant-server)

# A small surrogate, trained once for all the tests that start servers.
add_test(NAME train_test_surrogate
  COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/integration-tmp/cache
          $<TARGET_FILE:eyeplant> surrogate train --quick --out ${CMAKE_BINARY_DIR}/test-surrogate.json)
set_tests_properties(train_test_surrogate PROPERTIES FIXTURES_SETUP test_surrogate)
gtest_discover_tests(eyeplant_integration_tests DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED test_surrogate TIMEOUT 300)
