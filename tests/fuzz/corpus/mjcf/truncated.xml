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
      <geom name="torso" fromto="0 0 0 0 0.