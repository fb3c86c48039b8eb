<!-- c3to on two processes (the paper's layout): the mapping node integrates the clouds (and trains
     a SIREN) and publishes what changed in its field; the planner node applies the changes to its
     own copy (transport:=files: snapshot files instead, which the planner reloads). Either
     node may run on another machine (machine="..." below, or two roslaunch calls: docs/ros.md).
     roslaunch apps/ros/launch/two_process.launch pipeline:=$PWD/examples/pipelines/flight_voxel.yaml -->
<launch>
  <arg name="pipeline" />
  <arg name="frame_id" default="map" />
  <arg name="rate_hz" default="2.0" />
  <arg name="snapshot_dir" default="/tmp/c3to_snapshots" />
  <arg name="snapshot_period_s" default="1.0" />
  <arg name="transport" default="changes" />
  <node pkg="c3to" type="c3to_mapping_node" name="c3to_mapping" output="screen" required="true">
    <param name="pipeline" value="$(arg pipeline)" />
    <param name="frame_id" value="$(arg frame_id)" />
    <param name="snapshot_dir" value="$(arg snapshot_dir)" />
    <param name="snapshot_period_s" value="$(arg snapshot_period_s)" />
    <param name="transport" value="$(arg transport)" />
  </node>
  <node pkg="c3to" type="c3to_planner_node" name="c3to_planner" output="screen" required="true">
    <param name="pipeline" value="$(arg pipeline)" />
    <param name="field" value="$(eval 'changes' if arg('transport') == 'changes' else 'snapshots')" />
    <param name="frame_id" value="$(arg frame_id)" />
    <param name="rate_hz" value="$(arg rate_hz)" />
  </node>
</launch>
