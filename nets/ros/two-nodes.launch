<!-- Two ImageNets nodes chained through a topic: a camera (a recording played in a loop at
     10 frames a second) and the Table 4 net, tuned by a launch argument.
       roslaunch nets/ros/two-nodes.launch level:=97
     ROS finds the package "imagenets" in /usr/share (installed) or on ROS_PACKAGE_PATH (a
     build tree's share folder). The nets are taken from beside this file. -->
<launch>
  <arg name="nets" default="$(dirname)"/>
  <arg name="level" default="128"/>
  <node name="camera" pkg="imagenets" type="inet-ros" required="true"
        args="$(arg nets)/camera-node.inet image:=/camera/image_raw --rate 10">
    <param name="video/loop" value="true"/>
  </node>
  <node name="threshold_node" pkg="imagenets" type="inet-ros"
        args="$(arg nets)/threshold-node.inet image:=/camera/image_raw mask:=/camera/mask --latest">
    <!-- Block parameters live under the node's private namespace: ~BLOCK/PARAM. -->
    <param name="threshold/value" value="$(arg level)"/>
  </node>
</launch>
