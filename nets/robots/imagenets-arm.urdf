<?xml version="1.0"?>
<!-- The ImageNets arm: a six-joint arm of about 1 m reach with a two-finger gripper and a
     stereo camera on the gripper. Joint values are in rad (m for the fingers).
     At zero the arm stands straight up; the gripper and its camera look along +z.
     Chain: base_link -shoulder_pan(z)- shoulder_link -shoulder_lift(y)- upper_arm_link
            -elbow(y)- forearm_link -wrist_1(y)- wrist_1_link -wrist_2(z)- wrist_2_link
            -wrist_3(y)- wrist_3_link -gripper_mount(fixed)- gripper_link
     gripper_link carries finger_left (prismatic), finger_right (mimics finger_left) and
     gripper_camera (fixed): the left camera of the stereo pair, in the optical convention
     (z forward, x to the right, y down), baseline 0.16 m to the right camera.
     Behind the arm a mast carries a pan-tilt head with a camera:
            base_link -head_mount(fixed)- head_mast -head_pan(z)- head_pan_link
            -head_tilt(y)- head_tilt_link -head_camera_mount(fixed)- head_camera
     At zero the head camera looks along +x over the arm (optical convention as above). -->
<robot name="imagenets_arm">
  <material name="graphite"><color rgba="0.25 0.25 0.28 1"/></material>
  <material name="orange"><color rgba="0.95 0.45 0.1 1"/></material>
  <material name="silver"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="blue"><color rgba="0.15 0.35 0.8 1"/></material>
  <material name="black"><color rgba="0.05 0.05 0.05 1"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.1" length="0.1"/></geometry>
      <material name="graphite"/>
    </visual>
  </link>

  <link name="shoulder_link">
    <visual>
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.15"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <link name="upper_arm_link">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.13"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.225" rpy="0 0 0"/>
      <geometry><box size="0.08 0.08 0.45"/></geometry>
      <material name="silver"/>
    </visual>
  </link>

  <link name="forearm_link">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.055" length="0.11"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.4"/></geometry>
      <material name="silver"/>
    </visual>
  </link>

  <link name="wrist_1_link">
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.08"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <link name="wrist_2_link">
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <link name="wrist_3_link">
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.03"/></geometry>
      <material name="graphite"/>
    </visual>
  </link>

  <link name="gripper_link">
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><box size="0.14 0.05 0.04"/></geometry>
      <material name="graphite"/>
    </visual>
  </link>

  <link name="finger_left">
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.06"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="0.0075 0 0.045" rpy="0 0 3.141592653589793"/>
      <geometry><mesh filename="meshes/finger_pad.stl" scale="1 1 1"/></geometry>
      <material name="black"/>
    </visual>
  </link>

  <link name="finger_right">
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.015 0.03 0.06"/></geometry>
      <material name="silver"/>
    </visual>
    <visual>
      <origin xyz="-0.0075 0 0.045" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/finger_pad.stl" scale="1 1 1"/></geometry>
      <material name="black"/>
    </visual>
  </link>

  <link name="head_mast">
    <visual>
      <origin xyz="0 0 0.425" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.85"/></geometry>
      <material name="graphite"/>
    </visual>
  </link>

  <link name="head_pan_link">
    <visual>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.04"/></geometry>
      <material name="orange"/>
    </visual>
  </link>

  <link name="head_tilt_link">
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.09"/></geometry>
      <material name="orange"/>
    </visual>
    <visual>
      <origin xyz="0.02 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.12 0.05"/></geometry>
      <material name="graphite"/>
    </visual>
  </link>

  <link name="head_camera">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.015" length="0.02"/></geometry>
      <material name="black"/>
    </visual>
  </link>

  <link name="gripper_camera">
    <visual>
      <origin xyz="0.08 0 -0.02" rpy="0 0 0"/>
      <geometry><box size="0.22 0.035 0.04"/></geometry>
      <material name="blue"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.01"/></geometry>
      <material name="black"/>
    </visual>
    <visual>
      <origin xyz="0.16 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.012" length="0.01"/></geometry>
      <material name="black"/>
    </visual>
  </link>

  <joint name="shoulder_pan" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="150" velocity="2.0"/>
  </joint>

  <joint name="shoulder_lift" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="150" velocity="2.0"/>
  </joint>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 0 0.45" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="100" velocity="2.5"/>
  </joint>

  <joint name="wrist_1" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="30" velocity="3.0"/>
  </joint>

  <joint name="wrist_2" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.14159" upper="3.14159" effort="30" velocity="3.0"/>
  </joint>

  <joint name="wrist_3" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.14159" upper="3.14159" effort="30" velocity="3.0"/>
  </joint>

  <joint name="gripper_mount" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="gripper_link"/>
    <origin xyz="0 0 0.03" rpy="0 0 0"/>
  </joint>

  <joint name="finger_left_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="finger_left"/>
    <origin xyz="-0.01 0 0.04" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.05" effort="20" velocity="0.1"/>
  </joint>

  <joint name="finger_right_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="finger_right"/>
    <origin xyz="0.01 0 0.04" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.05" effort="20" velocity="0.1"/>
    <mimic joint="finger_left_joint" multiplier="1" offset="0"/>
  </joint>

  <joint name="camera_mount" type="fixed">
    <parent link="gripper_link"/>
    <child link="gripper_camera"/>
    <origin xyz="-0.08 0.06 0.03" rpy="0 0 0"/>
  </joint>

  <joint name="head_mount" type="fixed">
    <parent link="base_link"/>
    <child link="head_mast"/>
    <origin xyz="-0.3 0 0" rpy="0 0 0"/>
  </joint>

  <joint name="head_pan" type="revolute">
    <parent link="head_mast"/>
    <child link="head_pan_link"/>
    <origin xyz="0 0 0.85" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="10" velocity="1.5"/>
  </joint>

  <joint name="head_tilt" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.2" effort="10" velocity="1.5"/>
  </joint>

  <joint name="head_camera_mount" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="head_camera"/>
    <origin xyz="0.05 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
</robot>
