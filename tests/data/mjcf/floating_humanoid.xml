<!-- A floating humanoid for the floating-base tests and benchmarks: a free root, two ball
     shoulders with anchors off the body origin, hinges, a slide, a geom-inferred inertia and
     tilted gravity (the textbook passes over multi-coordinate joints). -->
<mujoco model="floating_humanoid">
  <option gravity="0.3 -0.2 -9.81"/>
  <worldbody>
    <body name="torso" pos="0.1 0.2 1.0" quat="0.9 0.1 -0.2 0.3">
      <freejoint name="root"/>
      <inertial pos="0.02 -0.01 0.1" mass="8" fullinertia="0.3 0.25 0.12 0.01 -0.02 0.005"/>
      <body name="upper_l" pos="0 0.2 0.3" quat="0.95 0.1 0.2 0.1">
        <joint name="shoulder_l" type="ball" pos="0 -0.03 0.01"/>
        <inertial pos="0 0.1 -0.02" quat="0.9 0 0.3 0.1" mass="1.5" diaginertia="0.02 0.005 0.018"/>
        <body name="lower_l" pos="0 0.25 0">
          <joint name="elbow_l" axis="1 0 0" range="-2 2" limited="true"/>
          <geom type="capsule" size="0.03" fromto="0 0 0 0 0.2 0.02" density="1100"/>
        </body>
      </body>
      <body name="upper_r" pos="0 -0.2 0.3">
        <joint name="shoulder_r" type="ball"/>
        <inertial pos="0 -0.1 0.01" mass="1.4" diaginertia="0.02 0.006 0.021"/>
        <body name="lower_r" pos="0 -0.25 0" quat="0.8 0 0.6 0">
          <joint name="elbow_r" axis="0.6 0 0.8"/>
          <inertial pos="0 -0.11 0.02" mass="0.9" diaginertia="0.012 0.003 0.013"/>
        </body>
      </body>
      <body name="thigh" pos="0 0 -0.1">
        <joint name="hip" axis="0 1 0" pos="0 0 0.05"/>
        <inertial pos="0 0 -0.2" mass="2" diaginertia="0.04 0.04 0.01"/>
        <body name="shin" pos="0 0 -0.4">
          <joint name="knee" type="slide" axis="0 0 1"/>
          <inertial pos="0.01 0 -0.15" mass="1.2" diaginertia="0.03 0.03 0.008"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
