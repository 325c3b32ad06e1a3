<?xml version="1.0"?>
<!-- The ROS package the roslaunch files refer to ("holdwatch"). CMake copies it, with links to
     the node executables, to <build>/ros/holdwatch; put <build>/ros on ROS_PACKAGE_PATH. -->
<package format="2">
  <name>holdwatch</name>
  <version>0.1.0</version>
  <description>holdwatch simulator and predictor nodes (plain CMake build, not catkin)</description>
  <maintainer email="maintainers@example.invalid">holdwatch maintainers</maintainer>
  <license>proprietary</license>
  <buildtool_depend>cmake</buildtool_depend>
</package>
