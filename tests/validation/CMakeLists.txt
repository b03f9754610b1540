# The seeds' figures, measured on the physics: each test prints its figure beside the seeds' and
# asserts the property (not the seeds' number, which depends on choices the seeds leave open).
add_executable(eyeplant_validation_tests
  test_linear_validity.cpp
)
target_link_libraries(eyeplant_validation_tests PRIVATE eyeplant_core eyeplant_warnings GTest::gtest_main)
# ::testing::TempDir() in the build tree: two trees testing at once never share a file
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)
gtest_discover_tests(eyeplant_validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-cache"
  ENVIRONMENT_MODIFICATION "TEST_TMPDIR=set:${CMAKE_BINARY_DIR}/test-tmp")
