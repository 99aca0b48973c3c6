<robot name="hostile" xmlns:bs="https://boresight.dev/urdf">
<link name="base"/>
<bs:beam name="b" parent="base" segments="2"><length value="3"/><section area="1e308" iy="1e-4" iz="1e-4" j="2e-4"/><material young="2e11" shear="8e10" density="7850"/></bs:beam>
</robot>
