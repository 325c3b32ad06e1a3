<!-- A voyage over ROS 1: the wave/hull simulator and the predictor as two nodes against the
     running roscore (ROS_MASTER_URI, ROS_IP=127.0.0.1). Run from the build tree:
       ROS_PACKAGE_PATH=<build>/ros:$ROS_PACKAGE_PATH roslaunch holdwatch holdwatch_voyage.launch \
         scene:=$PWD/launch_configs/scenes/t1_small_voyage.yaml
     Arguments: scene (absolute path), rate (simulated seconds per wall second), duration [s],
     use_sim_time (true: the simulator publishes /clock and the predictor follows it). -->
<launch>
  <arg name="scene"/>
  <arg name="rate" default="1"/>
  <arg name="duration" default="0"/>
  <arg name="use_sim_time" default="true"/>
  <param name="use_sim_time" value="$(arg use_sim_time)"/>
  <arg name="sim_time_flag" value="--use-sim-time" if="$(arg use_sim_time)"/>
  <arg name="sim_time_flag" value="" unless="$(arg use_sim_time)"/>
  <node pkg="holdwatch" type="holdwatch_predictor_node" name="holdwatch_predictor" output="screen"
        args="--transport ros --scene $(arg scene) --duration $(arg duration) $(arg sim_time_flag) --node-name holdwatch_predictor"/>
  <node pkg="holdwatch" type="holdwatch_simulator_node" name="holdwatch_simulator" output="screen" required="true"
        args="--transport ros --scene $(arg scene) --rate $(arg rate) --duration $(arg duration) $(arg sim_time_flag) --wait-for-subscribers 1 --node-name holdwatch_simulator"/>
</launch>
