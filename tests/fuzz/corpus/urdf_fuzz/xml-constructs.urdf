<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE robot>
<!-- Every XML construct the scan knows, around a two-joint arm: comments, CDATA, a processing
     instruction, single quotes, '>' in a value, entities, a tag over several lines. -->
<robot name='two &amp; more'>
  <?pi data?>
  <link name="base"/>
  <link
      name="upper">
    <inertial><origin xyz="0 0 -0.1" rpy="0 0 0"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.1 0.1 0.3"/></geometry></visual>
  </link>
  <link name="h&#97;nd"><inertial><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/><origin xyz="0 0 0" rpy="0.1 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1.5" upper="1.5" effort="20" velocity="2"/>
  </joint>
  <joint name="elbow" type="revolute">
    <parent link='upper'/><child link="hand"/><origin xyz="0 0 -0.3"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="2.5" effort="10" velocity="3"/>
  </joint>
  <gazebo reference="a > b"><plugin><![CDATA[ </robot> <link name="x"/> ]]></plugin></gazebo>
</robot>
