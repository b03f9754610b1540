# Benchmarks print figures; they are not pass/fail tests. Run: build/bin/eyeplant_bench_plant
add_executable(eyeplant_bench_plant bench_plant.cpp)
target_link_libraries(eyeplant_bench_plant PRIVATE eyeplant_core eyeplant_warnings benchmark::benchmark)
add_executable(eyeplant_bench_linear_planner bench_linear_planner.cpp)
target_link_libraries(eyeplant_bench_linear_planner PRIVATE eyeplant_core eyeplant_warnings)
add_executable(eyeplant_bench_narx_planner bench_narx_planner.cpp)
target_link_libraries(eyeplant_bench_narx_planner PRIVATE eyeplant_core eyeplant_warnings)
add_executable(eyeplant_bench_service bench_service.cpp ../integration/process.cpp)
target_link_libraries(eyeplant_bench_service PRIVATE eyeplant_remote eyeplant_core eyeplant_warnings)
target_compile_definitions(eyeplant_bench_service PRIVATE
  EYEPLANT_BIN="$<TARGET_FILE:eyeplant>"
  EYEPLANT_SERVER_BIN="$<TARGET_FILE:eyeplant-server>"
  EYEPLANT_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml"
  EYEPLANT_TEST_TMP="${CMAKE_BINARY_DIR}/bench-tmp")
add_executable(eyeplant_bench_bridge bench_bridge.cpp ../integration/process.cpp)
target_link_libraries(eyeplant_bench_bridge PRIVATE eyeplant_bridge eyeplant_core eyeplant_warnings)
target_compile_definitions(eyeplant_bench_bridge PRIVATE
  EYEPLANT_BIN="$<TARGET_FILE:eyeplant>"
  EYEPLANT_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml"
  EYEPLANT_TEST_TMP="${CMAKE_BINARY_DIR}/bench-tmp")
add_executable(eyeplant_bench_security bench_security.cpp ../integration/process.cpp)
target_link_libraries(eyeplant_bench_security PRIVATE eyeplant_remote eyeplant_core eyeplant_warnings)
target_compile_definitions(eyeplant_bench_security PRIVATE
  EYEPLANT_SERVER_BIN="$<TARGET_FILE:eyeplant-server>"
  EYEPLANT_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml"
  EYEPLANT_TEST_SURROGATE="${CMAKE_BINARY_DIR}/test-surrogate.json"
  EYEPLANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EYEPLANT_TEST_TMP="${CMAKE_BINARY_DIR}/bench-tmp")
