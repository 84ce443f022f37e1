# rtplan_msgs as a ROS 2 interface package: `colcon build --packages-select rtplan_msgs` in a
# workspace that has this folder. The .msg files are generated from the IDL the DDS build
# uses (ros/generate_msgs.py; ctest house.ros_msgs_current keeps them equal).
cmake_minimum_required(VERSION 3.16)
project(rtplan_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/ReferencePath.msg"
  "msg/GoalSlice.msg"
  "msg/SpeedLimit.msg"
  "msg/StopLine.msg"
  "msg/Goal.msg"
  "msg/Diagnostics.msg"
  "msg/SupervisorStatus.msg"
  DEPENDENCIES std_msgs geometry_msgs)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
