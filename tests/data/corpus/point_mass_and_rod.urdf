<?xml version="1.0"?>
<!-- A thin rod (izz = 0) and a point mass (zero inertia): positive semi-definite inertias. Written for ARDL's loader tests. -->
<robot name="point_mass_and_rod">
  <link name="base"></link>
  <link name="pendulum_rod"><inertial><origin xyz="0 0 -0.15" rpy="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0"/></inertial></link>
  <link name="bob"><inertial><origin xyz="0 0 -0.3" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="pendulum_rod"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/></joint>
  <joint name="elbow" type="revolute"><parent link="pendulum_rod"/><child link="bob"/>
    <origin xyz="0 0 -0.3" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
</robot>
