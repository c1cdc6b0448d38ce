<?xml version="1.0"?>
<!-- Tool and sensor frames written as <inertial> blocks of mass 0 and zero inertia. Written for ARDL's loader tests. -->
<robot name="zero_mass_frames">
  <link name="base"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="upper_arm"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="ft_sensor"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="tool"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <link name="camera"><inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper_arm"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
  <joint name="sensor_mount" type="fixed"><parent link="upper_arm"/><child link="ft_sensor"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/></joint>
  <joint name="tool_roll" type="continuous"><parent link="ft_sensor"/><child link="tool"/>
    <origin xyz="0 0 0.02" rpy="0 0 0"/><axis xyz="0 0 1"/></joint>
  <joint name="camera_mount" type="fixed"><parent link="base"/><child link="camera"/>
    <origin xyz="0.2 0 0.5" rpy="0 0 0"/></joint>
</robot>
