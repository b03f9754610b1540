# ROS 2 reaches the services: a plain Cyclone DDS participant with exactly the types rmw_cyclonedds puts on the wire
# for ros2/eyeplant_interfaces (generated here from its msg/ and srv/ files by rosidl_wire_idl.py, then idlc), in the
# default partition, XCDR1, with rmw_cyclonedds' request header, against real eyeplant processes. It links none of
# eyeplant's libraries: what it knows of the wire comes from the ROS 2 package alone.
set(rmw_idl ${CMAKE_CURRENT_BINARY_DIR}/eyeplant_interfaces_rmw.idl)
file(GLOB ros_interfaces CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ros2/eyeplant_interfaces/msg/*.msg ${PROJECT_SOURCE_DIR}/ros2/eyeplant_interfaces/srv/*.srv)
add_custom_command(OUTPUT ${rmw_idl}
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/rosidl_wire_idl.py ${PROJECT_SOURCE_DIR}/ros2/eyeplant_interfaces ${rmw_idl}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rosidl_wire_idl.py ${ros_interfaces}
  COMMENT "rmw_cyclonedds' wire types of ros2/eyeplant_interfaces")
add_custom_target(eyeplant_ros2_rmw_idl DEPENDS ${rmw_idl})
idlc_generate(TARGET eyeplant_ros2_rmw_types FILES ${rmw_idl} DEFAULT_EXTENSIBILITY final)
add_dependencies(eyeplant_ros2_rmw_types eyeplant_ros2_rmw_idl)

add_executable(eyeplant_ros2_tests test_ros2_wire.cpp)
target_link_libraries(eyeplant_ros2_tests PRIVATE eyeplant_ros2_rmw_types CycloneDDS::ddsc eyeplant_warnings GTest::gtest_main)
eyeplant_process_program(eyeplant_ros2_tests ros2-tmp)
gtest_discover_tests(eyeplant_ros2_tests DISCOVERY_TIMEOUT 60 PROPERTIES FIXTURES_REQUIRED test_surrogate TIMEOUT 120)

# Every message and service of the package against its struct in idl/eyeplant.idl, field by field.
add_test(NAME Ros2.InterfacesMirrorTheIdl COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/interfaces_mirror_idl.py
         ${PROJECT_SOURCE_DIR}/idl/eyeplant.idl ${PROJECT_SOURCE_DIR}/ros2/eyeplant_interfaces)
