# The `eyeplant` command-line tool: local science commands now, DDS clients later (issue 6).
add_executable(eyeplant
  main.cpp
  cli_common.cpp
  cmd_config.cpp
  cmd_simulate.cpp
  cmd_pretension.cpp
  cmd_plan.cpp
  cmd_surrogate.cpp
)
target_link_libraries(eyeplant PRIVATE eyeplant_core eyeplant_warnings CLI11::CLI11 spdlog::spdlog)
