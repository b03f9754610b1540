# The Python module (python/tests), the shipped Python examples and the Octave script (tests/bindings), run by
# Debian's pytest on Debian's interpreter with the module of this build tree on PYTHONPATH.
set(binding_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "EYEPLANT_BIN=$<TARGET_FILE:eyeplant>"
  "EYEPLANT_SERVER_BIN=$<TARGET_FILE:eyeplant-server>"
  "EYEPLANT_DDS_CONFIG=${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml"
  "EYEPLANT_TEST_SURROGATE=${CMAKE_BINARY_DIR}/test-surrogate.json"
  "EYEPLANT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/python-test-cache")
foreach(suite module examples)
  if(suite STREQUAL module)
    set(where ${PROJECT_SOURCE_DIR}/python/tests)
  else()
    set(where ${CMAKE_CURRENT_SOURCE_DIR}/test_examples.py)
  endif()
  add_test(NAME Python.${suite} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider --basetemp=${CMAKE_BINARY_DIR}/pytest-${suite} ${where})
  set_tests_properties(Python.${suite} PROPERTIES ENVIRONMENT "${binding_env}" FIXTURES_REQUIRED test_surrogate TIMEOUT 900)
endforeach()
