<?xml version="1.0"?>
<!-- A scene for Robot/SimulatedCamera: a shel name="back"/>
    </visual>
  </link>
  <joint name="shelf_back_place" type="fixed">
    <parent link="world"/>
    <child link="shelf_back"/>
    <origin xyz="1.0 0 0.5" rpy="0 0 0"/>
  </joint>

  <link name="shelf_left">
    <visual>
      <geometry><box size="0.3 0.02 1.0"/></geometry>
      <material name="wood"/>
    </visual>
  </link>
  <joint name="shelf_left_place" type="fixed">
    <parent link="world"/>
    <child link="shelf_left"/>
    <origin xyz="0.85 0.44 0.5" rpy="0 0 0"/>
  </joint>

  <link name="shelf_right">
    <visual>
      <geometry><box size="0.3 0.02 1.0"/></geometry>
      <material name="wood"/>
    </visual>
  </link>
  <joint name="shelf_right_place" type="fixed">
    <parent link="world"/>
    <child link="shelf_right"/>
    <origin >
  </joint>

  <link name="board_low">
    <visual>
      <geometry><box size="0.3 0.86 0.02"/></geometry>
      <material name="wood"/>
    </visual>
  </link>
  <joint name="board_low_place" type="fixed">
    <parent link="world"/>
    <child link="board_low"/>
    <origin xyz="0.85 0 0.29" rpy="0 0 0"/>
  </joint>

  <link name="board_high">
    <visual>
      <geometry><box size="0.3 0.86 0.02"/></geometry>
      <material name="wood"/>
    </visual>
  </link>
  <joint name="board_high_place" type="fixed">
    <parent link="world"/>
    <child link="board_high"/>
    <origin xyz="0.85 0 0.59" rpy="0 0 0"/>
  </joint>

  <link name="board_top">
    <visual>
      <geometry><box size="0.3 0.86 0.02"/></geometry>
      <material name="wood"/>
    </visual>
  </link>
  <joint name="board_top_place" type="fixed">
    <parent link="world"/>
    <child link="board_top"/>
    <origin xyz="0.85 0 0.99" rpy="0 0 0"/>
  </joint>

  <link name="book">
    <visual>
      <geometry><box size="0.03 0.17 0.24"/></geometry>
      <material name="cover"/>
    </visual>
  </link>
  <joint name="book_place" typf in front of the ImageNets arm with a book standing
     on its middle board, its cover (the graffiti image of OpenCV's samples) facing the arm, and
     a box on the lower board, its picture facing the arm too. Every piece is a fixed link of the root link 'world'; the world
     frame is the arm's (nets/robots/imagenets-arm.urdf): x forward, z up, in metres.
     The book's centre is at (0.86, 0.08, 0.72); its cover is the face at x = 0.845. -->
<robot name="shelf_scene">
  <material name="floor"><color rgba="0.55 0.55 0.52 1"/></material>
  <material name="back"><color rgba="0.8 0.8 0.8 1"/><texture filename="file:///usr/share/doc/opencv-doc/examples/data/building.jpg"/></material>
  <material name="wood"><color rgba="0.62 0.45 0.28 1"/></material>
  <material name="cover"><color rgba="0.9 0.9 0.9 1"/><texture filename="file:///usr/share/doc/opencv-doc/examples/data/graf1.png"/></material>
  <material name="cardboard"><color rgba="0.75 0.6 0.4 1"/><texture filename="file:///usr/share/doc/opencv-doc/examples/data/box.png"/></material>

  <link name="world"/>

  <link name="floor">
    <visual>
      <geometry><box size="3 3 0.01"/></geometry>
      <material name="floor"/>
    </visual>
  </link>
  <joint name="floor_place" type="fixed">
    <parent link="world"/>
    <child link="floor"/>
    <origin xyz="0.4 0 -0.005" rpy="0 0 0"/>
  </joint>

  <link name="shelf_back">
    <visual>
      <geometry><box size="0.02 0.9 1.0"/></geometry>
      <material name="back"/>
    </visual>
  </link>
  <joint name="shelf_back_place" type="fixed">
    <parent link="world"/>
    <child link="shelf_back"/>
    <origin xyz="1.0 0 0.5" rpy="0 0 0"/>
  </joint>

  <link name="shelf_left">
    <visual>
      <geometry><box size="0.3 0.02 1.0"/></geometry>
      <material name="wood"/>
    </visual>
  </link>
  <joint name="shelf_left_place" type="fixed">
    <parent link="world"/>
    <child link="shelf_left"/>
    <origin xyz="0.85 0.44 0.5" rpy="0 0 0"/>
  </joint>

  <link name="shelf_right">
    <visual>
      <geometry><box size="0.3 0.02 1.0"/></geometry>
      <material name="wood"/>
    </visual>
  </link>
  <joint name="shelf_right_place" type="fixed">
    <parent link="world"/>
    <child link="shelf_right"/>
    <origin xyz="0.85 -0.44 0.5" rpy="0 0 0"/>
  </joint>

  <link name="board_low">
    <visual>
      <geometry><box size="0.3 0.86 0.02"/></geometry>
      <material name="wood"/>
    </visual>
  </link>
  <joint name="board_low_place" type="fixed">
    <parent link="world"/>
    <child link="board_low"/>
    <origin xyz="0.85 0 0.29" rpy="0 0 0"/>
  </joint>

  <link name="board_high">
    <visual>
      <geometry><box size="0.3 0.86 0.02"/></geometry>
      <material name="wood"/>
    </visual>
  </link>
  <joint name="board_h&gh_place" type="fixed">
    <parent link="world"/>
    <child link="board_high"/>
    <origin xyz="0.85 0 0.59" rpy="0 0 0"/>
  </joint>

  <link name="board_top">
    <visual>
      <geometry><box size="0.3 0.86 0.02"/></geometry>
      <material name="wood"/>
    </visual>
  </link>
  <joint name="board_top_place" type="fixed">
    <parent link="world"/>
    <child link="board_top"/>
    <origin xyz="0.85 0 0.99" rpy="0 0 0"/>
  </joint>

  <link name="book">
    <visual>
      <geometry><box size="0.03 0.17 0.24"/></geometry>
      <material name="cover"/>
    </visual>
  </link>
  <joint name="book_place" type="fixed">
    <parent link="world"/>
    <child link="book"/>
    <origin xyz="0.86 0.08 0.72" rpy="0 0 0"/>
  </joint>

  <link name="box">
    <visual>
      <geometry><box size="0.08 0.14 0.12"/></geometry>
      <material name="cardboard"/>
    </visual>
  </link>
  <joint name="box_place" type="fixed">
    <parent link="world"/>
    <child link="box"/>
    <origin xyz="0.88 -0.22 0.36" rpy="0 0 0"/>
  </joint>
</robot>
