<?xml version="1.0"?>
<!-- Skewed joint axes written to 5-6 decimals by a CAD exporter (norms 1 +- 1e-6). Written for ARDL's loader tests. -->
<robot name="skewed_axes">
  <link name="base"></link>
  <link name="a"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="b"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="c"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="skew_1" type="revolute"><parent link="base"/><child link="a"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0.707107 0.707107"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="skew_2" type="revolute"><parent link="a"/><child link="b"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0.57735 0.57735 0.57735"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="skew_3" type="prismatic"><parent link="b"/><child link="c"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0.894427 0 -0.447214"/><limit lower="-0.1" upper="0.1" effort="10" velocity="0.5"/></joint>
</robot>
