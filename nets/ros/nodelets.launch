<!-- The two nets of two-nodes.launch as nodelets of one manager: one process, and the camera's
     frames reach the Table 4 net without being copied.
       roslaunch nets/ros/nodelets.launch level:=97 -->
<launch>
  <arg name="nets" default="$(dirname)"/>
  <arg name="level" default="128"/>
  <node name="vision" pkg="nodelet" type="nodelet" args="manager" required="true"/>
  <node name="camera" pkg="nodelet" type="nodelet" args="load imagenets/NetNodelet vision image:=/camera/image_raw">
    <param name="net" value="$(arg nets)/camera-node.inet"/>
    <param name="rate" value="10.0"/>
    <param name="video/loop" value="true"/>
  </node>
  <node name="threshold" pkg="nodelet" type="nodelet"
        args="load imagenets/NetNodelet vision image:=/camera/image_raw mask:=/camera/mask">
    <param name="net" value="$(arg nets)/threshold-node.inet"/>
    <param name="latest" value="true"/>
    <param name="threshold/value" value="$(arg level)"/>
  </node>
</launch>
