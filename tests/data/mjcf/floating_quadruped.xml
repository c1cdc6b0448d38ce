<!-- A free torso with hinge and slide joints only: the single-coordinate passes on the subtree
     below the root (Model::floating_base_subtree()). -->
<mujoco model="floating_quadruped">
  <worldbody>
    <body name="trunk" pos="0 0 0.5" quat="0.95 0.05 0.1 -0.2">
      <freejoint name="root"/>
      <inertial pos="0.03 0.01 -0.02" mass="12" fullinertia="0.2 0.5 0.6 0.01 0.02 -0.01"/>
      <body name="fl_hip" pos="0.3 0.15 0"><joint name="fl_abd" axis="1 0 0"/>
        <inertial pos="0 0.05 0" mass="1" diaginertia="0.002 0.003 0.002"/>
        <body name="fl_thigh" pos="0 0.08 0"><joint name="fl_flex" axis="0 1 0"/>
          <geom type="capsule" size="0.025" fromto="0 0 0 0 0 -0.2"/>
          <body name="fl_shin" pos="0 0 -0.2"><joint name="fl_knee" axis="0 1 0" range="-2.5 0" limited="true"/>
            <geom type="capsule" size="0.02" fromto="0 0 0 0.02 0 -0.2"/></body></body></body>
      <body name="fr_hip" pos="0.3 -0.15 0"><joint name="fr_abd" axis="1 0 0"/>
        <inertial pos="0 -0.05 0" mass="1" diaginertia="0.002 0.003 0.002"/>
        <body name="fr_thigh" pos="0 -0.08 0"><joint name="fr_flex" axis="0 1 0"/>
          <geom type="capsule" size="0.025" fromto="0 0 0 0 0 -0.2"/></body></body>
      <body name="tail" pos="-0.35 0 0.05"><joint name="tail_slide" type="slide" axis="1 0 0.2"/>
        <geom type="sphere" size="0.04"/></body>
    </body>
  </worldbody>
</mujoco>
