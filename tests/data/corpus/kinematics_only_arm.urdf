<?xml version="1.0"?>
<!-- A 6R industrial arm described for kinematics only: no <inertial> anywhere. Written for ARDL's loader tests. -->
<robot name="kinematics_only_arm">
  <link name="base_link"></link>
  <link name="link_1"></link>
  <link name="link_2"></link>
  <link name="link_3"></link>
  <link name="link_4"></link>
  <link name="link_5"></link>
  <link name="link_6"></link>
  <link name="tool0"></link>
  <joint name="joint_1" type="revolute"><parent link="base_link"/><child link="link_1"/>
    <origin xyz="0 0 0.33" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
  <joint name="joint_2" type="revolute"><parent link="link_1"/><child link="link_2"/>
    <origin xyz="0.05 0 0.0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
  <joint name="joint_3" type="revolute"><parent link="link_2"/><child link="link_3"/>
    <origin xyz="0 0 0.33" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
  <joint name="joint_4" type="revolute"><parent link="link_3"/><child link="link_4"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
  <joint name="joint_5" type="revolute"><parent link="link_4"/><child link="link_5"/>
    <origin xyz="0.335 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
  <joint name="joint_6" type="revolute"><parent link="link_5"/><child link="link_6"/>
    <origin xyz="0.08 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="100" velocity="3"/></joint>
  <joint name="joint_tool" type="fixed"><parent link="link_6"/><child link="tool0"/>
    <origin xyz="0.01 0 0" rpy="0 0 0"/></joint>
</robot>
