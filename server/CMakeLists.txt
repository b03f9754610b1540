# eyeplant-server: the DDS adapter around core (thin: no science here).
add_executable(eyeplant-server
  main.cpp
  server.cpp
  sessions.cpp
)
target_link_libraries(eyeplant-server PRIVATE eyeplant_wire eyeplant_core eyeplant_warnings CLI11::CLI11 spdlog::spdlog)
