# The `eyeplant` command-line tool: local science commands and the DDS clients (plan --remote, step, batch).
add_library(eyeplant_remote STATIC remote/remote_client.cpp remote/remote_saccades.cpp)
target_include_directories(eyeplant_remote PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/eyeplant>)
target_link_libraries(eyeplant_remote PRIVATE $<BUILD_INTERFACE:eyeplant_warnings> spdlog::spdlog)
eyeplant_build_cheaply(eyeplant_remote)
eyeplant_folder_uses(eyeplant_remote client/remote wire experiments)
# installed as eyeplant::client (find_package(eyeplant))
set_target_properties(eyeplant_remote PROPERTIES EXPORT_NAME client)
install(TARGETS eyeplant_remote EXPORT eyeplantTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY remote DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/eyeplant COMPONENT dev FILES_MATCHING PATTERN "*.hpp")

# The robot bridge: serial framing, transports, the 1 kHz loop, and the controller's side of the streams.
add_library(eyeplant_bridge STATIC
  bridge/clock.cpp
  bridge/serial_frame.cpp
  bridge/trajectory_player.cpp
  bridge/feedback.cpp
  bridge/serial_port.cpp
  bridge/transport.cpp
  bridge/bridge.cpp
  bridge/robot_stream.cpp
  bridge/robot_run.cpp
  bridge/excitation_run.cpp
)
target_include_directories(eyeplant_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eyeplant_bridge PRIVATE eyeplant_warnings spdlog::spdlog)
eyeplant_build_cheaply(eyeplant_bridge)
eyeplant_folder_uses(eyeplant_bridge client/bridge wire robot planners)

# The 3D view's server (Boost.Beast: HTTP and WebSocket on 127.0.0.1) and its live DDS feed; the page's files lie in
# share/eyeplant/view beside the program (as installed), three.js is Debian's libjs-three.
find_file(EYEPLANT_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
if(NOT EYEPLANT_THREE_JS)
  message(FATAL_ERROR "eyeplant view needs three.js: install the Debian package 'libjs-three' "
                      "(or run deploy/install-deps.sh, which installs every dependency).")
endif()
add_library(eyeplant_view STATIC view/view_server.cpp view/live_feed.cpp)
target_include_directories(eyeplant_view PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eyeplant_view PUBLIC Boost::headers PRIVATE eyeplant_warnings spdlog::spdlog Threads::Threads)
eyeplant_build_cheaply(eyeplant_view)
eyeplant_folder_uses(eyeplant_view client/view wire io)
foreach(f index.html view.js view.css)
  configure_file(view/web/${f} ${CMAKE_BINARY_DIR}/share/eyeplant/view/${f} COPYONLY)
  install(FILES view/web/${f} DESTINATION ${CMAKE_INSTALL_DATADIR}/eyeplant/view COMPONENT runtime)
endforeach()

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
  cmd_bridge.cpp
  cmd_firmware.cpp
  cmd_execute.cpp
  cmd_status.cpp
  cmd_costs.cpp
  cmd_sweep.cpp
  cmd_fit.cpp
  cmd_view.cpp
  cmd_atlas.cpp
  cmd_identify.cpp
)
target_link_libraries(eyeplant PRIVATE eyeplant_warnings CLI11::CLI11 spdlog::spdlog)
eyeplant_build_cheaply(eyeplant <CLI/CLI.hpp>)
eyeplant_folder_uses(eyeplant client wire remote bridge view experiments robot identify)
target_compile_definitions(eyeplant PRIVATE EYEPLANT_THREE_JS="${EYEPLANT_THREE_JS}")
