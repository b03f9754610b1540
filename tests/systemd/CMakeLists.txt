# The unit file and the server's side of systemd (sd_notify, the watchdog) and of its log, in pytest.
add_test(NAME Systemd.UnitNotifyAndLog COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_BINARY_DIR}/pytest-systemd
         ${CMAKE_CURRENT_SOURCE_DIR}/test_unit.py)
set_tests_properties(Systemd.UnitNotifyAndLog PROPERTIES
  ENVIRONMENT "EYEPLANT_BIN=$<TARGET_FILE:eyeplant>;EYEPLANT_SERVER_BIN=$<TARGET_FILE:eyeplant-server>;EYEPLANT_DDS_CONFIG=${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml;EYEPLANT_TEST_SURROGATE=${CMAKE_BINARY_DIR}/test-surrogate.json;EYEPLANT_SOURCE_DIR=${PROJECT_SOURCE_DIR};XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/systemd-test-cache"
  FIXTURES_REQUIRED test_surrogate TIMEOUT 300)
