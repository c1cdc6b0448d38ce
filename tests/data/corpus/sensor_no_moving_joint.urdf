<?xml version="1.0"?>
<!-- A sensor head: fixed joints only, a 0-DOF model. Written for ARDL's loader tests. -->
<robot name="sensor_no_moving_joint">
  <link name="sensor_base"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="0.2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="sensor_head"><inertial><origin xyz="0 0 0.05" rpy="0 0 0"/><mass value="0.1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="optical_frame"></link>
  <joint name="head_mount" type="fixed"><parent link="sensor_base"/><child link="sensor_head"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/></joint>
  <joint name="optical" type="fixed"><parent link="sensor_head"/><child link="optical_frame"/>
    <origin xyz="0.01 0 0" rpy="-1.5707963 0 -1.5707963"/></joint>
</robot>
