# ROS 2 package of eyeplant's wire types: colcon build --packages-select eyeplant_interfaces (ROS 2 Humble or later).
cmake_minimum_required(VERSION 3.8)
project(eyeplant_interfaces)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  msg/Vec3.msg
  msg/MotorAngles.msg
  msg/FeedbackPoint.msg
  msg/StateSample.msg
  msg/NamedValue.msg
  msg/Costs.msg
  msg/DurationCost.msg
  msg/PlantHeld.msg
  msg/ServerStatus.msg
  msg/MotorCommand.msg
  msg/EyeState.msg
  msg/RobotStatus.msg
  msg/RobotControl.msg
  msg/MotorTrajectory.msg
  srv/Plan.srv
  srv/Step.srv
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
