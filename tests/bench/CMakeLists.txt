# Benchmarks print figures; they are not pass/fail tests. Run: build/bin/eyeplant_bench_plant
add_executable(eyeplant_bench_plant bench_plant.cpp)
target_link_libraries(eyeplant_bench_plant PRIVATE eyeplant_core eyeplant_warnings benchmark::benchmark)
add_executable(eyeplant_bench_linear_planner bench_linear_planner.cpp)
target_link_libraries(eyeplant_bench_linear_planner PRIVATE eyeplant_core eyeplant_warnings)
