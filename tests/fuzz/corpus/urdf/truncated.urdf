<?xml version="1.0"?>
<!-- biped9's robot as URDF (docs/files.md "MJCF and URDF"): joints x, y, psi, q1..q6 in the order of q, SI units -->
<robot name="biped9">
  <biped9 gravity="9.81" torso_length="0.42"/>
  <link name="base"/>
  <link name="x_slider"/>
  <link name="y_slider"/>
  <joint name="x" type="prismatic">
    <parent link="base"/>
    <child link="x_slider"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1e6" upper="1e6" effort="0" velocity="1e6"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="x_slider"/>
    <child link="y_slider"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1e6" upper="1e6" effort="0" velocity="1e6"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0 0.21 0" rpy="0 0 0"/>
      <mass value="53"/>
      <inertia ixx="3.7541" ixy="0" ixz="0" iyy="3.7