<robot name="hostile" xmlns:bs="https://boresight.dev/urdf">
<link name="base"/>
<link name="a"><inertial><origin xyz="0 0 0"/><mass value="10"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
<joint name="j" type="continuous"><parent link="base"/><child link="a"/><origin xyz="0 0 1"/><axis xyz="0 0 1"/></joint>
</robot>
trailing text
