<?xml version="1.0"?>
<package format="2">
  <name>holdwatch_msgs</name>
  <version>0.1.0</version>
  <description>
    holdwatch's custom ROS 1 messages (cargo state, forecast, stability warning/ack, truth).
    The same definitions exist for LCM (../lcm) and Fast DDS (../dds); a test keeps them in step.
  </description>
  <maintainer email="holdwatch@example.invalid">holdwatch</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
