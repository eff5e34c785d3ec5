<!-- Two ImageNets nodes chained through a topic: a camera (here a recording) and the Table 4
     net. Run from the source tree:  roslaunch nets/ros/two-nodes.launch
     (with an installed package, nets are in /usr/share/imagenets/nets/ros). -->
<launch>
  <arg name="nets" default="$(dirname)"/>
  <arg name="level" default="128"/>
  <node name="camera" pkg="imagenets" type="inet-ros" args="$(arg nets)/camera-node.inet image:=/camera/image_raw"
        launch-prefix="" required="true"/>
  <node name="threshold_node" pkg="imagenets" type="inet-ros"
        args="$(arg nets)/threshold-node.inet image:=/camera/image_raw mask:=/camera/mask">
    <!-- Block parameters live under the node's private namespace: ~BLOCK/PARAM. -->
    <param name="threshold/value" value="$(arg level)"/>
  </node>
</launch>
