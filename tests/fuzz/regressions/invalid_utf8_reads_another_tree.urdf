<?xml version="1.0"?>
<!-- A joint whosd never freed it). -->
<robot name="joint_to_itself">
  <link name="base"/>
  <link name="link1">
    <inertial><mass value="0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="jot1" type="revolute">
   σσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσσ <parent link="base"/><child link="link1"/>
    <axis xyz="5 0 1"/><limit lower="-2" upper="2" effort="10" velocity="1"/>
  N4ardl5ErrorEoint name="joint2" type="rev²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²²olute">
    <parent link="link1"/><child link="link1"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
</robot>
