<?xml version="1.0"?>
<!-- A quadruped tree (4 legs x 3 joints, massless hip links between joints, feet merged through fixed joints), loaded with its trunk fixed. Written for ARDL's loader tests. -->
<robot name="quadruped_fixed_trunk">
  <link name="trunk"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="6"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.07"/></inertial></link>
  <link name="fl_hip"></link>
  <link name="fl_thigh"><inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.001"/></inertial></link>
  <link name="fl_calf"><inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0001"/></inertial></link>
  <link name="fl_foot"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.06"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial></link>
  <joint name="fl_hip_joint" type="revolute"><parent link="trunk"/><child link="fl_hip"/>
    <origin xyz="0.19 0.05 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.8" upper="0.8" effort="33" velocity="21"/></joint>
  <joint name="fl_thigh_joint" type="revolute"><parent link="fl_hip"/><child link="fl_thigh"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="3" effort="33" velocity="21"/></joint>
  <joint name="fl_calf_joint" type="revolute"><parent link="fl_thigh"/><child link="fl_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.7" upper="-0.9" effort="33" velocity="21"/></joint>
  <joint name="fl_foot_fixed" type="fixed"><parent link="fl_calf"/><child link="fl_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/></joint>
  <link name="fr_hip"></link>
  <link name="fr_thigh"><inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.001"/></inertial></link>
  <link name="fr_calf"><inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0001"/></inertial></link>
  <link name="fr_foot"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.06"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial></link>
  <joint name="fr_hip_joint" type="revolute"><parent link="trunk"/><child link="fr_hip"/>
    <origin xyz="0.19 -0.05 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.8" upper="0.8" effort="33" velocity="21"/></joint>
  <joint name="fr_thigh_joint" type="revolute"><parent link="fr_hip"/><child link="fr_thigh"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="3" effort="33" velocity="21"/></joint>
  <joint name="fr_calf_joint" type="revolute"><parent link="fr_thigh"/><child link="fr_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.7" upper="-0.9" effort="33" velocity="21"/></joint>
  <joint name="fr_foot_fixed" type="fixed"><parent link="fr_calf"/><child link="fr_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/></joint>
  <link name="hl_hip"></link>
  <link name="hl_thigh"><inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.001"/></inertial></link>
  <link name="hl_calf"><inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0001"/></inertial></link>
  <link name="hl_foot"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.06"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial></link>
  <joint name="hl_hip_joint" type="revolute"><parent link="trunk"/><child link="hl_hip"/>
    <origin xyz="-0.19 0.05 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.8" upper="0.8" effort="33" velocity="21"/></joint>
  <joint name="hl_thigh_joint" type="revolute"><parent link="hl_hip"/><child link="hl_thigh"/>
    <origin xyz="0 0.08 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="3" effort="33" velocity="21"/></joint>
  <joint name="hl_calf_joint" type="revolute"><parent link="hl_thigh"/><child link="hl_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.7" upper="-0.9" effort="33" velocity="21"/></joint>
  <joint name="hl_foot_fixed" type="fixed"><parent link="hl_calf"/><child link="hl_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/></joint>
  <link name="hr_hip"></link>
  <link name="hr_thigh"><inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="1"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.001"/></inertial></link>
  <link name="hr_calf"><inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="0.2"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0001"/></inertial></link>
  <link name="hr_foot"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.06"/>
      <inertia ixx="1e-05" ixy="0" ixz="0" iyy="1e-05" iyz="0" izz="1e-05"/></inertial></link>
  <joint name="hr_hip_joint" type="revolute"><parent link="trunk"/><child link="hr_hip"/>
    <origin xyz="-0.19 -0.05 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-0.8" upper="0.8" effort="33" velocity="21"/></joint>
  <joint name="hr_thigh_joint" type="revolute"><parent link="hr_hip"/><child link="hr_thigh"/>
    <origin xyz="0 -0.08 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="3" effort="33" velocity="21"/></joint>
  <joint name="hr_calf_joint" type="revolute"><parent link="hr_thigh"/><child link="hr_calf"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2.7" upper="-0.9" effort="33" velocity="21"/></joint>
  <joint name="hr_foot_fixed" type="fixed"><parent link="hr_calf"/><child link="hr_foot"/>
    <origin xyz="0 0 -0.2" rpy="0 0 0"/></joint>
</robot>
