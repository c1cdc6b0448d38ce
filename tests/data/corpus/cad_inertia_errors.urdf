<?xml version="1.0"?>
<!-- Nominal inertias with CAD errors: l1 violates the triangle inequality, l2 has a negative principal moment, l3 has inertia but mass 0; the pedestal (welded to the world) violates it too but never enters the dynamics. Written for ARDL's loader tests. -->
<robot name="cad_inertia_errors">
  <link name="world"></link>
  <link name="pedestal"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.5"/></inertial></link>
  <link name="l1"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.004"/></inertial></link>
  <link name="l2"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="-0.001" iyz="0" izz="0.02"/></inertial></link>
  <link name="l3"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <link name="l4"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="pedestal_weld" type="fixed"><parent link="world"/><child link="pedestal"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/></joint>
  <joint name="j1" type="revolute"><parent link="pedestal"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
</robot>
