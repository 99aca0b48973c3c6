<robot name="hostile" xmlns:bs="https://boresight.dev/urdf">
<link name="base"/>
<link name="a"><inertial><mass value="10"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
<joint name="j" type="fixed"><parent link="base"/><child link="a"/></joint>
</robot>
