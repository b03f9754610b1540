# Real server and client processes over loopback DDS; each test uses its own domain id.

# A test program that starts eyeplant processes (see eyeplant_process_program in tests/).
function(eyeplant_process_tests target)
  add_executable(${target} ${ARGN})
  target_link_libraries(${target} PRIVATE eyeplant_warnings GTest::gtest_main)
  eyeplant_process_program(${target} integration-tmp)
endfunction()

eyeplant_process_tests(eyeplant_integration_tests service_env.cpp raw_participant.cpp request_fuzzer.cpp test_service.cpp test_security.cpp
                       test_hostile.cpp test_sweep.cpp test_full_disk.cpp test_fit.cpp)
target_link_libraries(eyeplant_integration_tests PRIVATE eyeplant_remote eyeplant_core)
eyeplant_build_cheaply(eyeplant_integration_tests <gtest/gtest.h>)

# A small surrogate, trained once for all the tests that start servers.
add_test(NAME train_test_surrogate
  COMMAND ${CMAKE_COMMAND} -E env XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/integration-tmp/cache
          $<TARGET_FILE:eyeplant> surrogate train --quick --out ${CMAKE_BINARY_DIR}/test-surrogate.json)
set_tests_properties(train_test_surrogate PROPERTIES FIXTURES_SETUP test_surrogate)
gtest_discover_tests(eyeplant_integration_tests DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED test_surrogate TIMEOUT 300)

# The 1 kHz robot loop as separate processes: real time on a 2-core machine, so these run alone (RUN_SERIAL);
# with other tests beside them a quarter of the commands can miss their period.
eyeplant_process_tests(eyeplant_robot_tests robot_env.cpp test_robot.cpp)
target_link_libraries(eyeplant_robot_tests PRIVATE eyeplant_controller eyeplant_bridge eyeplant_core)
gtest_discover_tests(eyeplant_robot_tests DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED test_surrogate TIMEOUT 120 RUN_SERIAL TRUE)

# Several hosts as network namespaces (root only; skipped with a message otherwise).
eyeplant_process_tests(eyeplant_multihost_tests test_multihost.cpp)
gtest_discover_tests(eyeplant_multihost_tests DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED test_surrogate TIMEOUT 400)

# Closing the loop on the robot (issue 31): real time as the robot tests, alone.
eyeplant_process_tests(eyeplant_closed_loop_tests robot_env.cpp test_closed_loop.cpp)
target_link_libraries(eyeplant_closed_loop_tests PRIVATE eyeplant_controller eyeplant_bridge eyeplant_core)
gtest_discover_tests(eyeplant_closed_loop_tests DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED test_surrogate TIMEOUT 900 RUN_SERIAL TRUE)
