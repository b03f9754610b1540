# The `eyeplant` command-line tool: local science commands and the DDS clients (plan --remote, step, batch).
add_library(eyeplant_remote STATIC remote/remote_client.cpp)
target_include_directories(eyeplant_remote PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eyeplant_remote PUBLIC eyeplant_wire PRIVATE eyeplant_warnings spdlog::spdlog)

add_executable(eyeplant
  main.cpp
  cli_common.cpp
  cmd_config.cpp
  cmd_simulate.cpp
  cmd_pretension.cpp
  cmd_plan.cpp
  cmd_surrogate.cpp
  cmd_step.cpp
  cmd_batch.cpp
  cmd_experiment.cpp
)
target_compile_definitions(eyeplant PRIVATE EYEPLANT_DEFAULT_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml")
target_link_libraries(eyeplant PRIVATE eyeplant_core eyeplant_remote eyeplant_warnings CLI11::CLI11 spdlog::spdlog)
