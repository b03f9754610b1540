<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>eyeplant_interfaces</name>
  <version>0.3.0</version>
  <description>The messages and services of eyeplant (a six-cable robotic eye's simulation and planning service) for
    ROS 2: plan and step requests to eyeplant-server --ros2, and the robot bridge's streams. They mirror idl/eyeplant.idl
    field for field, so that rmw_cyclonedds puts exactly eyeplant's wire types on the network.</description>
  <maintainer email="eyeplant@localhost">eyeplant developers</maintainer>
  <license>Apache-2.0</license>

  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>

  <export>
    <build_type>ament_cmake</build_type>
  </export>
</package>
