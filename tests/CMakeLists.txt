include(GoogleTest)

# A program (test or benchmark) that starts eyeplant processes: the programs it runs, the DDS configurations,
# the shared test surrogate, and `tmp`, the folder under the build tree where it writes.
function(eyeplant_process_program target tmp)
  target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration/process.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration)
  target_compile_definitions(${target} PRIVATE
    EYEPLANT_BIN="$<TARGET_FILE:eyeplant>"
    EYEPLANT_SERVER_BIN="$<TARGET_FILE:eyeplant-server>"
    EYEPLANT_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml"
    EYEPLANT_MULTIHOST_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/multihost.xml"
    EYEPLANT_TEST_SURROGATE="${CMAKE_BINARY_DIR}/test-surrogate.json"
    EYEPLANT_TEST_TMP="${CMAKE_BINARY_DIR}/${tmp}"
    EYEPLANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(${target} eyeplant eyeplant-server)
endfunction()

add_subdirectory(unit)
add_subdirectory(validation)
add_subdirectory(integration)
add_subdirectory(bench)
if(EYEPLANT_BUILD_PYTHON)
  add_subdirectory(bindings)
  add_subdirectory(systemd)
  add_subdirectory(view)
endif()

# Every #include of core/ follows the layers the build declares (core/CMakeLists.txt).
add_test(NAME Layers.CoreIncludesFollowTheLayers
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DLAYERS=${CMAKE_BINARY_DIR}/core-layers.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/layers.cmake)

# The installed tree, an outside project built against it, and the Debian package (tests/package/installed_tree.sh).
add_test(NAME Package.InstalledTreeOutsideProjectAndDeb
  COMMAND ${PROJECT_SOURCE_DIR}/tests/package/installed_tree.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/package-test)
set_tests_properties(Package.InstalledTreeOutsideProjectAndDeb PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
