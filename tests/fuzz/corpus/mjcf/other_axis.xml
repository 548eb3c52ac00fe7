<!-- biped9's robot as MJCF (docs/files.md "MJCF and URDF"): qpos = q = (x, y, psi, q1..q6), SI units -->
<mujoco model="biped9">
  <compiler angle="radian" inertiafromgeom="false"/>
  <option gravity="0 -9.81 0"/>
  <custom>
    <numeric name="torso_length" data="0.42"/>
  </custom>
  <default>
    <geom type="capsule" size="0.02" contype="0" conaffinity="0"/>
  </default>
  <worldbody>
    <body name="torso" pos="0 0 0">
      <joint name="x" type="slide" axis="1 0 0"/>
      <joint name="y" type="slide" axis="0 1 0"/>
      <joint name="psi" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0.21 0" mass="53" diaginertia="3.7541 3.7541 3.7541"/>
      <geom name="torso" fromto="0 0 0 0 0.42 0"/>
      <body name="thigh1" pos="0 0 0">
        <joint name="q1" type="hinge" axis="0 0 1"/>
        <inertial pos="0 -0.29 0" mass="9.5" diaginertia="0.29196 0.29196 0.29196"/>
        <geom name="thigh1" fromto="0 0 0 0 -0.58 0"/>
        <body name="shank1" pos="0 -0.58 0">
          <joint name="q2" type="hinge" axis="1 0 0"/>
          <inertial pos="0 -0.29 0" mass="7.5" diaginertia="0.2225 0.2225 0.2225"/>
          <geom name="shank1" fromto="0 0 0 0 -0.58 0"/>
          <body name="foot1" pos="0 -0.58 0">
            <joint name="q3" type="hinge" axis="0 0 1"/>
            <inertial pos="0.15 0 0" mass="1.5" diaginertia="0.01186 0.01186 0.01186"/>
            <geom name="foot1" fromto="0 0 0 0.3 0 0"/>
            <site name="toe1" pos="0.3 0 0"/>
          </body>
        </body>
      </body>
      <body name="thigh2" pos="0 0 0">
        <joint name="q4" type="hinge" axis="0 0 1"/>
        <inertial pos="0 -0.29 0" mass="9.5" diaginertia="0.29196 0.29196 0.29196"/>
        <geom name="thigh2" fromto="0 0 0 0 -0.58 0"/>
        <body name="shank2" pos="0 -0.58 0">
          <joint name="q5" type="hinge" axis="0 0 1"/>
          <inertial pos="0 -0.29 0" mass="7.5" diaginertia="0.2225 0.2225 0.2225"/>
          <geom name="shank2" fromto="0 0 0 0 -0.58 0"/>
          <body name="foot2" pos="0 -0.58 0">
            <joint name="q6" type="hinge" axis="0 0 1"/>
            <inertial pos="0.15 0 0" mass="1.5" diaginertia="0.01186 0.01186 0.01186"/>
            <geom name="foot2" fromto="0 0 0 0.3 0 0"/>
            <site name="toe2" pos="0.3 0 0"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
