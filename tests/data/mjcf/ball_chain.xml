<!-- A fixed-base chain of ball joints (spherical joints without a floating base). -->
<mujoco model="ball_chain">
  <worldbody>
    <body name="a" pos="0 0 0.5">
      <joint name="ja" type="ball" pos="0 0 0.1"/>
      <geom type="box" size="0.05 0.1 0.2" pos="0 0 -0.1"/>
      <body name="b" pos="0.1 0 -0.3" quat="0.7 0.7 0 0">
        <joint name="jb" type="ball"/>
        <geom type="box" size="0.04 0.03 0.15" pos="0.02 0 -0.1"/>
        <body name="c" pos="0 0 -0.3">
          <joint name="jc" axis="0 1 0"/>
          <geom type="sphere" size="0.05" pos="0.03 0.02 -0.05"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
