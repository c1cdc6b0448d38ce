<?xml version="1.0"?>
<!-- A wrist with two prismatic fingers that carry no mass. Written for ARDL's loader tests. -->
<robot name="gripper_massless_fingers">
  <link name="base"></link>
  <link name="wrist"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="finger_left"></link>
  <link name="finger_right"></link>
  <joint name="wrist_joint" type="revolute"><parent link="base"/><child link="wrist"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="finger_left_joint" type="prismatic"><parent link="wrist"/><child link="finger_left"/>
    <origin xyz="0 0.02 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.1"/></joint>
  <joint name="finger_right_joint" type="prismatic"><parent link="wrist"/><child link="finger_right"/>
    <origin xyz="0 -0.02 0.1" rpy="0 0 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="20" velocity="0.1"/></joint>
</robot>
