<?xml version="1.0"?>
<!-- A planar mobile base (x, y prismatic with +-999999 limits, continuous yaw; massless intermediate links) carrying a 3R arm. Written for ARDL's loader tests. -->
<robot name="mobile_manipulator_large_limits">
  <link name="odom"></link>
  <link name="base_x"></link>
  <link name="base_y"></link>
  <link name="base_link"><inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="20"/>
      <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0.8"/></inertial></link>
  <link name="arm_1"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="arm_2"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="arm_3"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="base_x_joint" type="prismatic"><parent link="odom"/><child link="base_x"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-999999" upper="999999" effort="1000" velocity="1"/></joint>
  <joint name="base_y_joint" type="prismatic"><parent link="base_x"/><child link="base_y"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-999999" upper="999999" effort="1000" velocity="1"/></joint>
  <joint name="base_theta_joint" type="continuous"><parent link="base_y"/><child link="base_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="arm_joint_1" type="revolute"><parent link="base_link"/><child link="arm_1"/>
    <origin xyz="0.1 0 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="arm_joint_2" type="revolute"><parent link="arm_1"/><child link="arm_2"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="arm_joint_3" type="revolute"><parent link="arm_2"/><child link="arm_3"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
</robot>
