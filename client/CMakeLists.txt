# The `eyeplant` command-line tool: local science commands and the DDS clients (plan --remote, step, batch).
add_library(eyeplant_remote STATIC remote/remote_client.cpp remote/remote_saccades.cpp)
target_include_directories(eyeplant_remote PUBLIC $<BUILD_INTERFACE:${EYEPLANT_INCLUDE_ROOT}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
eyeplant_include_link(${CMAKE_CURRENT_SOURCE_DIR}/remote remote)
target_link_libraries(eyeplant_remote PRIVATE $<BUILD_INTERFACE:eyeplant_warnings> spdlog::spdlog)
eyeplant_build_cheaply(eyeplant_remote)
eyeplant_folder_uses(eyeplant_remote client/remote wire wire_service experiments)
# installed as eyeplant::client (find_package(eyeplant))
set_target_properties(eyeplant_remote PROPERTIES EXPORT_NAME client)
install(TARGETS eyeplant_remote EXPORT eyeplantTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY remote DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/eyeplant COMPONENT dev FILES_MATCHING PATTERN "*.hpp")

# The command-line pieces both programs share (number checks, --config, --domain/--dds-config, the stop flag).
add_library(eyeplant_options STATIC options/cli_options.cpp)
target_include_directories(eyeplant_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eyeplant_options PUBLIC CLI11::CLI11 PRIVATE eyeplant_warnings)
eyeplant_build_cheaply(eyeplant_options)
eyeplant_folder_uses(eyeplant_options client/options wire plant)

# The robot bridge, the robot's side of the streams: the 1 kHz loop (its DDS streams, the trajectory it plays with
# its feedback, its recording), serial framing and robot transports, and its program eyeplant-bridge.
add_library(eyeplant_bridge STATIC
  bridge/serial_frame.cpp
  bridge/trajectory_player.cpp
  bridge/feedback.cpp
  bridge/serial_port.cpp
  bridge/transport.cpp
  bridge/bridge_streams.cpp
  bridge/trajectory_run.cpp
  bridge/recorder.cpp
  bridge/bridge.cpp
  bridge/bridge_command.cpp
)
target_include_directories(eyeplant_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eyeplant_bridge PRIVATE eyeplant_warnings spdlog::spdlog)
eyeplant_build_cheaply(eyeplant_bridge)
eyeplant_folder_uses(eyeplant_bridge client/bridge wire robot pretension linearize options)
add_executable(eyeplant-bridge bridge/main.cpp)
target_link_libraries(eyeplant-bridge PRIVATE eyeplant_bridge eyeplant_warnings spdlog::spdlog)

# The controller's side of the robot streams: a bridge found and streamed to, a plan run on the robot, an excitation
# played and recorded (identify).
add_library(eyeplant_controller STATIC controller/robot_stream.cpp controller/robot_run.cpp controller/excitation_run.cpp)
target_include_directories(eyeplant_controller PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(eyeplant_controller PRIVATE eyeplant_warnings spdlog::spdlog)
eyeplant_build_cheaply(eyeplant_controller)
eyeplant_folder_uses(eyeplant_controller client/controller wire execution robot)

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
eyeplant_folder_uses(eyeplant_view client/view wire wire_service io)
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
eyeplant_folder_uses(eyeplant client wire wire_service remote options bridge controller view experiments robot identify)
target_compile_definitions(eyeplant PRIVATE EYEPLANT_THREE_JS="${EYEPLANT_THREE_JS}")
