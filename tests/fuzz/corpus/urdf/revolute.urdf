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
      <inertia ixx="3.7541" ixy="0" ixz="0" iyy="3.7541" iyz="0" izz="3.7541"/>
    </inertial>
  </link>
  <joint name="psi" type="continuous">
    <parent link="y_slider"/>
    <child link="torso"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="thigh1">
    <inertial>
      <origin xyz="0 -0.29 0" rpy="0 0 0"/>
      <mass value="9.5"/>
      <inertia ixx="0.29196" ixy="0" ixz="0" iyy="0.29196" iyz="0" izz="0.29196"/>
    </inertial>
  </link>
  <joint name="q1" type="continuous">
    <parent link="torso"/>
    <child link="thigh1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="shank1">
    <inertial>
      <origin xyz="0 -0.29 0" rpy="0 0 0"/>
      <mass value="7.5"/>
      <inertia ixx="0.2225" ixy="0" ixz="0" iyy="0.2225" iyz="0" izz="0.2225"/>
    </inertial>
  </link>
  <joint name="q2" type="revolute">
    <parent link="thigh1"/>
    <child link="shank1"/>
    <origin xyz="0 -0.58 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="foot1">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.01186" ixy="0" ixz="0" iyy="0.01186" iyz="0" izz="0.01186"/>
    </inertial>
  </link>
  <joint name="q3" type="continuous">
    <parent link="shank1"/>
    <child link="foot1"/>
    <origin xyz="0 -0.58 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="thigh2">
    <inertial>
      <origin xyz="0 -0.29 0" rpy="0 0 0"/>
      <mass value="9.5"/>
      <inertia ixx="0.29196" ixy="0" ixz="0" iyy="0.29196" iyz="0" izz="0.29196"/>
    </inertial>
  </link>
  <joint name="q4" type="continuous">
    <parent link="torso"/>
    <child link="thigh2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="shank2">
    <inertial>
      <origin xyz="0 -0.29 0" rpy="0 0 0"/>
      <mass value="7.5"/>
      <inertia ixx="0.2225" ixy="0" ixz="0" iyy="0.2225" iyz="0" izz="0.2225"/>
    </inertial>
  </link>
  <joint name="q5" type="continuous">
    <parent link="thigh2"/>
    <child link="shank2"/>
    <origin xyz="0 -0.58 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="foot2">
    <inertial>
      <origin xyz="0.15 0 0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.01186" ixy="0" ixz="0" iyy="0.01186" iyz="0" izz="0.01186"/>
    </inertial>
  </link>
  <joint name="q6" type="continuous">
    <parent link="shank2"/>
    <child link="foot2"/>
    <origin xyz="0 -0.58 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="toe1"/>
  <joint name="toe1_fixed" type="fixed">
    <parent link="foot1"/>
    <child link="toe1"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="toe2"/>
  <joint name="toe2_fixed" type="fixed">
    <parent link="foot2"/>
    <child link="toe2"/>
    <origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
</robot>
