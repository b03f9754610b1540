# eyeplant-server: the DDS adapter around core (thin: no science here).
add_executable(eyeplant-server
  main.cpp
  server.cpp
  sessions.cpp
)
target_link_libraries(eyeplant-server PRIVATE eyeplant_wire eyeplant_core eyeplant_warnings CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(eyeplant-server PRIVATE EYEPLANT_DEFAULT_DDS_CONFIG="${PROJECT_SOURCE_DIR}/deploy/dds/loopback.xml")
