# The service: a library (endpoint, dispatcher and worker pool, sessions, status) over core and the wire, and
# eyeplant-server, its program. No science here.
add_library(eyeplant_service STATIC
  endpoint.cpp
  dispatcher.cpp
  plan_cost.cpp
  sessions.cpp
  plants.cpp
  trainings.cpp
  atlases.cpp
  server.cpp
  request_log.cpp
  service_manager.cpp
)
target_include_directories(eyeplant_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eyeplant_service PRIVATE eyeplant_warnings spdlog::spdlog PkgConfig::LIBSYSTEMD)
eyeplant_build_cheaply(eyeplant_service)
eyeplant_folder_uses(eyeplant_service server wire wire_service execution)

add_executable(eyeplant-server main.cpp)
target_link_libraries(eyeplant-server PRIVATE eyeplant_service eyeplant_warnings CLI11::CLI11 spdlog::spdlog)
