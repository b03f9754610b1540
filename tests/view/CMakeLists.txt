# The 3D view in a real browser: `eyeplant view` serves its page, headless Chromium draws it (WebGL in SwiftShader),
# and pytest checks the screenshots' pixels and what the page says it received over the WebSocket.
add_test(NAME View.BrowserDrawsReplaysAndLiveStates COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
         --basetemp=${CMAKE_BINARY_DIR}/pytest-view ${CMAKE_CURRENT_SOURCE_DIR}/test_view.py)
set_tests_properties(View.BrowserDrawsReplaysAndLiveStates PROPERTIES
  ENVIRONMENT "EYEPLANT_BIN=$<TARGET_FILE:eyeplant>;EYEPLANT_DDS_CONFIG=${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml;EYEPLANT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  TIMEOUT 300)
