<!-- A free-flying satellite (free joint) with a two-hinge arm and a spherical wrist (ball
     joint), in zero gravity: the floating-base closed loops of tests/sim/test_floating_base_control.cpp. -->
<mujoco model="space_robot">
  <option gravity="0 0 0" timestep="0.0005"/>
  <worldbody>
    <body name="satellite" pos="0.2 -0.1 0.5" quat="0.9 0.1 -0.2 0.3">
      <freejoint name="base"/>
      <inertial pos="0.02 -0.01 0.03" mass="12" fullinertia="0.8 0.7 0.6 0.02 -0.01 0.03"/>
      <body name="link1" pos="0.3 0 0.1">
        <joint name="j1" axis="0 0 1"/>
        <inertial pos="0.1 0 0" mass="2.5" diaginertia="0.05 0.12 0.12"/>
        <body name="link2" pos="0.3 0 0" quat="0.8 0.6 0 0">
          <joint name="j2" axis="0 1 0"/>
          <inertial pos="0.15 0.01 0" mass="2" diaginertia="0.04 0.1 0.1"/>
          <body name="hand" pos="0.35 0 0">
            <joint name="wrist" type="ball" pos="0.02 0 0"/>
            <inertial pos="0.06 0.01 -0.02" mass="1.5" diaginertia="0.04 0.05 0.06"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
