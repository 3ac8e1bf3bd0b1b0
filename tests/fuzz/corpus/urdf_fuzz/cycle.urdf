<robot name="cycle">
  <link name="base"/><link name="a"/><link name="hand"/>
  <joint name="j1" type="revolute"><parent link="hand"/><child link="a"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="continuous"><parent link="a"/><child link="hand"/><axis xyz="0 1 0"/></joint>
</robot>
