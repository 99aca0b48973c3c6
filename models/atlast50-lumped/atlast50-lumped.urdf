<?xml version="1.0"?>
<!-- AtLAST-like 50 m reference telescope for boresight. Edit this file by hand for what-if
     studies (docs/model-format.md); scripts/gen_atlast50.py regenerates its geometry, meshes and
     calibrated values. Parameters and their sources: models/atlast50/README.md. Frames: site
     x = azimuth zero, z up; elevation joint angle = elevation (0 horizon, 90 deg zenith). -->
<robot name="atlast50-lumped" xmlns:bs="https://boresight.dev/urdf">
  <material name="steel"><color rgba="0.800 0.810 0.830 1"/></material>
  <material name="steel_dark"><color rgba="0.450 0.470 0.500 1"/></material>
  <material name="paint_white"><color rgba="0.930 0.930 0.910 1"/></material>
  <material name="concrete"><color rgba="0.620 0.600 0.560 1"/></material>
  <material name="panels"><color rgba="0.860 0.880 0.900 1"/></material>
  <material name="mirror"><color rgba="0.700 0.740 0.800 1"/></material>
  <material name="counterweight"><color rgba="0.350 0.360 0.380 1"/></material>
  <material name="cabin"><color rgba="0.880 0.860 0.800 1"/></material>
  <material name="accent"><color rgba="0.800 0.350 0.150 1"/></material>
  <link name="site">
    <visual><geometry><mesh filename="meshes/site.obj"/></geometry><material name="concrete"/></visual>
  </link>
  <link name="az_structure">
    <inertial><origin xyz="0 0 9"/><mass value="1.2e+06"/>
      <inertia ixx="1.348e+08" iyy="1.224e+08" izz="1.924e+08" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/az_structure.obj"/></geometry><material name="paint_white"/></visual>
  </link>
  <link name="el_bearings">
    <inertial><origin xyz="0 0 0"/><mass value="150000"/>
      <inertia ixx="2.7e+07" iyy="6e+06" izz="2.7e+07" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/el_bearings.obj"/></geometry><material name="steel_dark"/></visual>
  </link>
  <link name="el_structure">
    <inertial><origin xyz="-3 0 -1.5"/><mass value="650000"/>
      <inertia ixx="4.78833e+07" iyy="4.78833e+07" izz="5.24333e+07" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/el_structure.obj"/></geometry><material name="paint_white"/></visual>
  </link>
  <link name="counterweight">
    <inertial><origin xyz="0 0 0"/><mass value="381299"/>
      <inertia ixx="1.10894e+07" iyy="1.58875e+06" izz="1.10894e+07" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/counterweight.obj"/></geometry><material name="counterweight"/></visual>
  </link>
  <link name="bus">
    <inertial><origin xyz="2.4642857142857144 0 0"/><mass value="620000"/>
      <inertia ixx="1.74375e+08" iyy="8.96675e+07" izz="8.96675e+07" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/bus.obj"/></geometry><material name="panels"/></visual>
  </link>
  <link name="m2_unit">
    <inertial><origin xyz="0.80000000000000004 0 0"/><mass value="30000"/>
      <inertia ixx="388800" iyy="209400" izz="209400" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/m2_unit.obj"/></geometry><material name="mirror"/></visual>
  </link>
  <link name="nasmyth_cabin_a">
    <inertial><origin xyz="1 0 3"/><mass value="120000"/>
      <inertia ixx="850000" iyy="1e+06" izz="1.13e+06" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/nasmyth_cabin_a.obj"/></geometry><material name="cabin"/></visual>
  </link>
  <link name="nasmyth_cabin_b">
    <inertial><origin xyz="1 0 3"/><mass value="120000"/>
      <inertia ixx="850000" iyy="1e+06" izz="1.13e+06" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/nasmyth_cabin_b.obj"/></geometry><material name="cabin"/></visual>
  </link>
  <joint name="az" type="revolute"><parent link="site"/><child link="az_structure"/>
    <origin xyz="0 0 1.5"/><axis xyz="0 0 1"/>
    <limit lower="-4.71238898" upper="4.71238898" effort="0" velocity="0.07504915784"/></joint>
  <joint name="el_bearing_support" type="fixed"><parent link="az_structure"/><child link="el_bearings"/>
    <origin xyz="0 0 28.5"/></joint>
  <joint name="el" type="revolute"><parent link="el_bearings"/><child link="el_structure"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="0.0872664626" upper="1.579522973" effort="0" velocity="0.06108652382"/></joint>
  <joint name="counterweight_mount" type="fixed"><parent link="el_structure"/><child link="counterweight"/>
    <origin xyz="-11 0 2.55705"/></joint>
  <joint name="bus_mount" type="fixed"><parent link="el_structure"/><child link="bus"/>
    <origin xyz="6 0 0"/></joint>
  <!-- The counterweight's mass is computed when the model is loaded so that the elevation
       assembly's mass centre lies on the elevation axis: edit a mass above and it stays balanced
       (remove this element to set the counterweight's mass by hand). -->
  <bs:balance link="counterweight" axis="el"/>
  <!-- Property cards: named once, used by the beams below (one edit changes every user;
       --set 'bs:section[leg_tube]@iz=...' changes the card). -->
  <bs:material name="structural_steel" young="2.1e+11" shear="8.1e+10" density="7850"/>
  <bs:section name="leg_tube" area="0.0335556" iy="0.00493075" iz="0.000260397" j="0.000854139" shear_y="0.5" shear_z="0.5"/>
  <bs:section name="nasmyth_girder" area="0.189584" iy="0.118259" iz="0.100049" j="0.162688" shear_y="0.4" shear_z="0.4"/>
  <!-- Azimuth-structure towers and elevation bearings, lumped at the elevation axis. -->
  <bs:compliance joint="el_bearing_support" stiffness="3.1399e+08 4.13512e+08 3e+09 6e+11 6e+11 1.5e+12"
                 damping_ratio="0.02" damping_frequency="2"/>
  <!-- Isostatic BUS interface (three bipods), in the BUS frame: x = optical axis. -->
  <bs:compliance joint="bus_mount" stiffness="2e+09 1.2e+09 1.2e+09 4e+11 2.5e+11 2.5e+11"
                 damping_ratio="0.02" damping_frequency="2"/>
  <!-- Quadrupod: four steel tube legs from the BUS to the M2 unit. The first leg is the tree
       parent of the M2 unit; the other three close the loop compliantly. -->
  <bs:beam name="leg_1" parent="bus" child="m2_unit" segments="1" section="leg_tube" material="structural_steel">
    <line start="3 12.020815280171309 12.020815280171307" end="13.375 4.5961940777125596 4.5961940777125587" up="1 0 0"/>
    <added_mass per_length="120"/>
    <damping ratio="0.01" frequency="2"/>
    <child_origin xyz="3.9207732972560603 4.4408920985006262e-16 -5.2799182523523829" rpy="0.78539816339744839 -0.79138611578136175 0"/>
  </bs:beam>
  <bs:beam name="leg_2" parent="bus" child="m2_unit" segments="1" section="leg_tube" material="structural_steel">
    <line start="3 -12.020815280171307 12.020815280171309" end="13.375 -4.5961940777125587 4.5961940777125596" up="1 0 0"/>
    <added_mass per_length="120"/>
    <damping ratio="0.01" frequency="2"/>
  </bs:beam>
  <bs:beam name="leg_3" parent="bus" child="m2_unit" segments="1" section="leg_tube" material="structural_steel">
    <line start="3 -12.020815280171311 -12.020815280171307" end="13.375 -4.5961940777125596 -4.5961940777125587" up="1 0 0"/>
    <added_mass per_length="120"/>
    <damping ratio="0.01" frequency="2"/>
  </bs:beam>
  <bs:beam name="leg_4" parent="bus" child="m2_unit" segments="1" section="leg_tube" material="structural_steel">
    <line start="3 12.020815280171306 -12.020815280171311" end="13.375 4.5961940777125578 -4.5961940777125596" up="1 0 0"/>
    <added_mass per_length="120"/>
    <damping ratio="0.01" frequency="2"/>
  </bs:beam>
  <!-- Nasmyth platforms: box girders cantilevered forward from the towers beside the elevation
       bearings (rooted on the tower tops, el_bearings, so that the cabins and the receiver move
       with the bearings when the towers sway), each carrying an instrument cabin at the Nasmyth focus. -->
  <bs:beam name="nasmyth_platform_a" parent="el_bearings" child="nasmyth_cabin_a" segments="1" section="nasmyth_girder" material="structural_steel">
    <line start="-8 19.5 -3" end="0 19.5 -3" up="0 0 1"/>
    <damping ratio="0.01" frequency="2"/>
    <child_origin xyz="0 0 0" rpy="0 -0 0"/>
  </bs:beam>
  <bs:beam name="nasmyth_platform_b" parent="el_bearings" child="nasmyth_cabin_b" segments="1" section="nasmyth_girder" material="structural_steel">
    <line start="-8 -19.5 -3" end="0 -19.5 -3" up="0 0 1"/>
    <damping ratio="0.01" frequency="2"/>
    <child_origin xyz="0 0 0" rpy="0 -0 0"/>
  </bs:beam>
  <!-- Two-mass drives, load-side units: reflected motor inertia, drive stiffness, damping. -->
  <bs:drive joint="az" axis="az" motor_inertia="1.08225e+08" stiffness="2.44074e+11" damping="4.59694e+08" torque_limit="4.00691e+07"
             acceleration_limit="0.03490658504"/>
  <bs:encoder joint="az" side="load"/>
  <bs:drive joint="el" axis="el" motor_inertia="5.04401e+07" stiffness="6e+11" damping="4.92049e+08" torque_limit="1.32052e+07"
             acceleration_limit="0.02617993878"/>
  <bs:encoder joint="el" side="load"/>
  <!-- Aerodynamic coefficients. Dish: solid paraboloid, coefficients against the angle between the
       wind and the dish axis (0 = wind into the aperture), reference area pi D^2/4, length D, moments
       about the vertex; representative of the wind-tunnel trends for f/D 0.3-0.4 reflectors. -->
  <bs:aero link="bus" model="dish" area="1963.5" length="50"><origin xyz="0 0 0"/>
    <coefficients angle_deg="0 30 60 90 120 150 180" cx="-1.45 -1.30 -0.85 0.10 0.75 1.10 1.20" cn="0 0.25 0.45 0.35 0.30 0.20 0" cm="0 0.06 0.12 0.05 -0.06 -0.05 0"/></bs:aero>
  <bs:aero link="m2_unit" model="dish" area="113.097" length="12"><origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
    <coefficients angle_deg="0 30 60 90 120 150 180" cx="-1.45 -1.30 -0.85 0.10 0.75 1.10 1.20" cn="0 0.25 0.45 0.35 0.30 0.20 0" cm="0 0.06 0.12 0.05 -0.06 -0.05 0"/></bs:aero>
  <!-- Quadrupod legs: cross-flow drag of the blade girders (mean of broadside and edge-on). -->
  <bs:aero beam="leg_1" model="member" width="0.7" cd="1.6"/>
  <bs:aero beam="leg_2" model="member" width="0.7" cd="1.6"/>
  <bs:aero beam="leg_3" model="member" width="0.7" cd="1.6"/>
  <bs:aero beam="leg_4" model="member" width="0.7" cd="1.6"/>
  <!-- Steel structures: isotropic drag on the solid-equivalent area (lattice solidity ~0.35). -->
  <bs:aero link="az_structure" model="drag" area="420" cd="1.6"><origin xyz="0 0 12"/></bs:aero>
  <bs:aero link="el_structure" model="drag" area="250" cd="1.5"><origin xyz="-2 0 0"/></bs:aero>
  <bs:aero link="counterweight" model="drag" area="90" cd="1.1"/>
  <!-- Nasmyth cabins: boxes, body-axis coefficients against the wind direction. -->
  <bs:aero link="nasmyth_cabin_a" model="bluff" area="45" length="8"><origin xyz="1 0 3"/>
    <coefficients angle_deg="0 45 90 135 180 225 270 315 360" cx="-1.1 -0.7778 -6.736e-17 0.7778 1.1 0.7778 2.021e-16 -0.7778 -1.1" cy="-0 -0.7425 -1.05 -0.7425 -1.286e-16 0.7425 1.05 0.7425 2.572e-16" cz="0 0 0 0 0 0 0 0 0" cmx="0 0 0 0 0 0 0 0 0" cmy="0 0 0 0 0 0 0 0 0" cmz="0 0 0 0 0 0 0 0 0"/></bs:aero>
  <bs:aero link="nasmyth_cabin_b" model="bluff" area="45" length="8"><origin xyz="1 0 3"/>
    <coefficients angle_deg="0 45 90 135 180 225 270 315 360" cx="-1.1 -0.7778 -6.736e-17 0.7778 1.1 0.7778 2.021e-16 -0.7778 -1.1" cy="-0 -0.7425 -1.05 -0.7425 -1.286e-16 0.7425 1.05 0.7425 2.572e-16" cz="0 0 0 0 0 0 0 0 0" cmx="0 0 0 0 0 0 0 0 0" cmy="0 0 0 0 0 0 0 0 0" cmz="0 0 0 0 0 0 0 0 0"/></bs:aero>
  <!-- Ritchey-Chretien optics, f1 = 17.5 m, m = 7, spacing 12.375 m, K1 = -1.0169, K2 = -1.86944.
       Vertex frames: +z along the mirror's axis (M1: towards the sky; M2: towards M1). -->
  <bs:optics spacing="12.375">
    <m1 link="bus" focal_length="17.5" conic="-1.0169037" diameter="50"><origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/></m1>
    <m2 link="m2_unit" conic="-1.8694351" diameter="12"><origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/></m2>
    <fold link="el_structure"><origin xyz="0 0 0" rpy="1.5707963267948966 -0 2.3561944901923448"/></fold>
    <receiver link="nasmyth_cabin_a"><origin xyz="0 -2 3"/></receiver>
  </bs:optics>
</robot>
