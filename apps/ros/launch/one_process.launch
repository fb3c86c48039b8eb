<!-- c3to on one process: the planner node runs the pipeline's field itself, fed by the clouds.
     roslaunch apps/ros/launch/one_process.launch pipeline:=$PWD/examples/pipelines/flight_voxel.yaml -->
<launch>
  <arg name="pipeline" />
  <arg name="frame_id" default="map" />
  <arg name="rate_hz" default="2.0" />
  <arg name="cloud_topic" default="cloud" />
  <arg name="odom_topic" default="odom" />
  <arg name="path_topic" default="global_path" />
  <node pkg="c3to" type="c3to_planner_node" name="c3to_planner" output="screen" required="true">
    <param name="pipeline" value="$(arg pipeline)" />
    <param name="field" value="in_process" />
    <param name="frame_id" value="$(arg frame_id)" />
    <param name="rate_hz" value="$(arg rate_hz)" />
    <param name="cloud_topic" value="$(arg cloud_topic)" />
    <param name="odom_topic" value="$(arg odom_topic)" />
    <param name="path_topic" value="$(arg path_topic)" />
  </node>
</launch>
