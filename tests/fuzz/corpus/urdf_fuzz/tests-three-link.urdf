<?xml version="1.0"?>
<!-- A spatial 3-DOF test arm written for tests/models/urdf_import_test.cc; its YAML twin is
     three-link.yaml. Joint origins carry rotations (rpy) and a fixed joint sits mid-chain, so the
     import has to compose them exactly as the model file does. Inertial origins are translations
     only (rpy 0) so that the twin can give the same tensors. -->
<robot name="three_link">
  <link name="base"/>
  <link name="upper">
    <inertial>
      <origin xyz="0.01 -0.02 -0.12" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.011" ixy="0.001" ixz="-0.0005" iyy="0.012" iyz="0.0007" izz="0.004"/>
    </inertial>
  </link>
  <link name="upper_tip"/>
  <link name="fore">
    <inertial>
      <origin xyz="0.0 0.03 -0.1" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.007" ixy="0.0" ixz="0.0002" iyy="0.0065" iyz="-0.0003" izz="0.0021"/>
    </inertial>
  </link>
  <link name="hand">
    <inertial>
      <origin xyz="0.02 0 -0.04" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0.05 0" rpy="0.3 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="2.5" effort="40" velocity="3"/>
  </joint>
  <joint name="j1_fixed" type="fixed">
    <parent link="upper"/><child link="upper_tip"/>
    <origin xyz="0 0 -0.28" rpy="0 0.2 0.1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="upper_tip"/><child link="fore"/>
    <origin xyz="0.01 0 0" rpy="0 0 0.4"/>
    <axis xyz="1 0 1"/>
    <limit lower="-2" upper="2" effort="30" velocity="3"/>
  </joint>
  <joint name="j3" type="continuous">
    <parent link="fore"/><child link="hand"/>
    <origin xyz="0 0 -0.26" rpy="-0.1 0.2 0.3"/>
    <axis xyz="0 0 1"/>
  </joint>
</robot>
