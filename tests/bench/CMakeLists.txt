# Benchmarks print figures; they are not pass/fail tests. Run: build/bin/eyeplant_bench_plant
add_executable(eyeplant_bench_plant bench_plant.cpp)
target_link_libraries(eyeplant_bench_plant PRIVATE eyeplant_core eyeplant_warnings benchmark::benchmark)
add_executable(eyeplant_bench_linear_planner bench_linear_planner.cpp)
target_link_libraries(eyeplant_bench_linear_planner PRIVATE eyeplant_core eyeplant_warnings)
add_executable(eyeplant_bench_narx_planner bench_narx_planner.cpp)
target_link_libraries(eyeplant_bench_narx_planner PRIVATE eyeplant_core eyeplant_warnings)

# A benchmark that starts eyeplant processes (see eyeplant_process_program in tests/).
function(eyeplant_process_bench target source)
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ${ARGN} eyeplant_core eyeplant_warnings)
  eyeplant_process_program(${target} bench-tmp)
endfunction()

eyeplant_process_bench(eyeplant_bench_service bench_service.cpp eyeplant_remote)
eyeplant_process_bench(eyeplant_bench_bridge bench_bridge.cpp eyeplant_controller)
eyeplant_process_bench(eyeplant_bench_security bench_security.cpp eyeplant_remote)
eyeplant_process_bench(eyeplant_bench_sweep bench_sweep.cpp)
eyeplant_process_bench(eyeplant_bench_fit bench_fit.cpp)
eyeplant_process_bench(eyeplant_bench_hostile bench_hostile.cpp eyeplant_remote)
target_sources(eyeplant_bench_hostile PRIVATE ${PROJECT_SOURCE_DIR}/tests/integration/raw_participant.cpp
                                              ${PROJECT_SOURCE_DIR}/tests/integration/request_fuzzer.cpp)
add_executable(eyeplant_bench_identify bench_identify.cpp ${PROJECT_SOURCE_DIR}/tests/unit/identify_helpers.cpp)
target_include_directories(eyeplant_bench_identify PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_link_libraries(eyeplant_bench_identify PRIVATE eyeplant_core eyeplant_bridge eyeplant_warnings)
