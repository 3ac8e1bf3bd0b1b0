<robot name="tree">
  <link name="base"/><link name="a"/><link name="b"/><link name="hand"/>
  <joint name="j0" type="fixed"><parent link="base"/><child link="a"/></joint>
  <joint name="j1" type="fixed"><parent link="base"/><child link="b"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="hand"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="b"/><child link="hand"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
