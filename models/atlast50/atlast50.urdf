<?xml version="1.0"?>
<!-- AtLAST-like 50 m reference telescope for boresight. Edit this file by hand for what-if
     studies (docs/model-format.md); scripts/gen_atlast50.py regenerates its geometry, meshes and
     calibrated values. Parameters and their sources: models/atlast50/README.md. Frames: site
     x = azimuth zero, z up; elevation joint angle = elevation (0 horizon, 90 deg zenith). -->
<robot name="atlast50" xmlns:bs="https://boresight.dev/urdf">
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
    <inertial><origin xyz="0 0 0"/><mass value="448080"/>
      <inertia ixx="1.30317e+07" iyy="1.867e+06" izz="1.30317e+07" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/counterweight.obj"/></geometry><material name="counterweight"/></visual>
  </link>
  <link name="bus">
    <inertial><origin xyz="-1 0 0"/><mass value="60000"/>
      <inertia ixx="270000" iyy="195000" izz="195000" ixy="0" ixz="0" iyz="0"/></inertial>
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
    <origin xyz="-11 0 2.17595"/></joint>
  <joint name="bus_mount" type="fixed"><parent link="el_structure"/><child link="bus"/>
    <origin xyz="6 0 0"/></joint>
  <!-- The counterweight's mass is computed when the model is loaded so that the elevation
       assembly's mass centre lies on the elevation axis: edit a mass above and it stays balanced
       (remove this element to set the counterweight's mass by hand). -->
  <bs:balance link="counterweight" axis="el"/>
  <!-- Property cards: named once, used by the beams below (one edit changes every user;
       --set 'bs:section[leg_tube]@iz=...' changes the card). -->
  <bs:material name="structural_steel" young="2.1e+11" shear="8.1e+10" density="7850"/>
  <bs:section name="leg_tube" area="0.0335555" iy="0.00493074" iz="0.000260395" j="0.000854131" shear_y="0.5" shear_z="0.5"/>
  <bs:section name="nasmyth_girder" area="0.1896" iy="0.118274" iz="0.100088" j="0.162732" shear_y="0.4" shear_z="0.4"/>
  <!-- The backup structure (BUS): radial rib trusses and hoops on the M1 paraboloid, reduced by
       Craig-Bampton when the model is loaded (docs/model-format.md, bs:superelement). Sections are
       truss estimates (models/atlast50/README.md, "The flexible BUS"); the panels, actuators and
       secondary steel (303 t of the BUS's 560 t) are the ribs' and hoops' non-structural mass.
       What-if: --set 'bs:section[bus_rib_outer]@iy=...' changes every outer rib bay. -->
  <bs:section name="bus_rib_inner" area="0.04" iy="0.25" iz="0.045" j="0.28125" shear_y="0.3" shear_z="0.3"/>
  <bs:section name="bus_rib_middle" area="0.04" iy="0.16" iz="0.045" j="0.205714" shear_y="0.3" shear_z="0.3"/>
  <bs:section name="bus_rib_outer" area="0.04" iy="0.0625" iz="0.045" j="0.102273" shear_y="0.3" shear_z="0.3"/>
  <bs:section name="bus_hoop" area="0.016" iy="0.016" iz="0.002" j="0.00533333" shear_y="0.3" shear_z="0.3"/>
  <bs:section name="bus_hub_spoke" area="2" iy="5" iz="5" j="5" shear_y="0" shear_z="0"/>
  <bs:material name="bus_hub_cone" young="2.1e+11" shear="8.1e+10" density="1"/>   <!-- mass: the hub link -->
  <bs:superelement name="bus" link="bus">
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>   <!-- S: z = optical axis, origin at the M1 vertex -->
    <interface node="hub"/>
    <modes count="24" cutoff="25"/>
    <damping ratio="0.01"/>
    <node name="hub" xyz="0 0 -4"/>
    <node name="n0_0" xyz="3 0 0.12857142857142856"/>
    <node name="n0_1" xyz="6.5 0 0.60357142857142854"/>
    <node name="n0_2" xyz="10 0 1.4285714285714286"/>
    <node name="n0_3" xyz="13.5 0 2.6035714285714286"/>
    <node name="n0_4" xyz="17 0 4.128571428571429"/>
    <node name="n0_5" xyz="21 0 6.2999999999999998"/>
    <node name="n0_6" xyz="25 0 8.9285714285714288"/>
    <node name="n1_0" xyz="2.897777478867205 0.77645713530756222 0.12857142857142856"/>
    <node name="n1_1" xyz="6.278517870878944 1.6823237931663848 0.60357142857142854"/>
    <node name="n1_2" xyz="9.6592582628906829 2.5881904510252074 1.4285714285714286"/>
    <node name="n1_3" xyz="13.039998654902423 3.49405710888403 2.6035714285714286"/>
    <node name="n1_4" xyz="16.420739046914161 4.3999237667428526 4.128571428571429"/>
    <node name="n1_5" xyz="20.284442352070435 5.4351999471529355 6.2999999999999998"/>
    <node name="n1_6" xyz="24.148145657226706 6.4704761275630185 8.9285714285714288"/>
    <node name="n2_0" xyz="2.598076211353316 1.4999999999999998 0.12857142857142856"/>
    <node name="n2_1" xyz="5.6291651245988517 3.2499999999999996 0.60357142857142854"/>
    <node name="n2_2" xyz="8.6602540378443873 4.9999999999999991 1.4285714285714286"/>
    <node name="n2_3" xyz="11.691342951089922 6.7499999999999991 2.6035714285714286"/>
    <node name="n2_4" xyz="14.722431864335459 8.4999999999999982 4.128571428571429"/>
    <node name="n2_5" xyz="18.186533479473212 10.499999999999998 6.2999999999999998"/>
    <node name="n2_6" xyz="21.650635094610969 12.499999999999998 8.9285714285714288"/>
    <node name="n3_0" xyz="2.1213203435596428 2.1213203435596424 0.12857142857142856"/>
    <node name="n3_1" xyz="4.5961940777125596 4.5961940777125587 0.60357142857142854"/>
    <node name="n3_2" xyz="7.0710678118654755 7.0710678118654746 1.4285714285714286"/>
    <node name="n3_3" xyz="9.5459415460183923 9.5459415460183905 2.6035714285714286"/>
    <node name="n3_4" xyz="12.020815280171309 12.020815280171307 4.128571428571429"/>
    <node name="n3_5" xyz="14.849242404917499 14.849242404917497 6.2999999999999998"/>
    <node name="n3_6" xyz="17.677669529663689 17.677669529663685 8.9285714285714288"/>
    <node name="n4_0" xyz="1.5000000000000004 2.598076211353316 0.12857142857142856"/>
    <node name="n4_1" xyz="3.2500000000000009 5.6291651245988508 0.60357142857142854"/>
    <node name="n4_2" xyz="5.0000000000000009 8.6602540378443855 1.4285714285714286"/>
    <node name="n4_3" xyz="6.7500000000000018 11.69134295108992 2.6035714285714286"/>
    <node name="n4_4" xyz="8.5000000000000018 14.722431864335457 4.128571428571429"/>
    <node name="n4_5" xyz="10.500000000000002 18.186533479473212 6.2999999999999998"/>
    <node name="n4_6" xyz="12.500000000000004 21.650635094610966 8.9285714285714288"/>
    <node name="n5_0" xyz="0.77645713530756222 2.897777478867205 0.12857142857142856"/>
    <node name="n5_1" xyz="1.6823237931663848 6.278517870878944 0.60357142857142854"/>
    <node name="n5_2" xyz="2.5881904510252074 9.6592582628906829 1.4285714285714286"/>
    <node name="n5_3" xyz="3.49405710888403 13.039998654902423 2.6035714285714286"/>
    <node name="n5_4" xyz="4.3999237667428526 16.420739046914161 4.128571428571429"/>
    <node name="n5_5" xyz="5.4351999471529355 20.284442352070435 6.2999999999999998"/>
    <node name="n5_6" xyz="6.4704761275630185 24.148145657226706 8.9285714285714288"/>
    <node name="n6_0" xyz="1.8369701987210297e-16 3 0.12857142857142856"/>
    <node name="n6_1" xyz="3.9801020972288977e-16 6.5 0.60357142857142854"/>
    <node name="n6_2" xyz="6.1232339957367663e-16 10 1.4285714285714286"/>
    <node name="n6_3" xyz="8.2663658942446343e-16 13.5 2.6035714285714286"/>
    <node name="n6_4" xyz="1.0409497792752501e-15 17 4.128571428571429"/>
    <node name="n6_5" xyz="1.2858791391047208e-15 21 6.2999999999999998"/>
    <node name="n6_6" xyz="1.5308084989341915e-15 25 8.9285714285714288"/>
    <node name="n7_0" xyz="-0.77645713530756189 2.897777478867205 0.12857142857142856"/>
    <node name="n7_1" xyz="-1.6823237931663841 6.278517870878944 0.60357142857142854"/>
    <node name="n7_2" xyz="-2.5881904510252065 9.6592582628906829 1.4285714285714286"/>
    <node name="n7_3" xyz="-3.4940571088840287 13.039998654902423 2.6035714285714286"/>
    <node name="n7_4" xyz="-4.3999237667428508 16.420739046914161 4.128571428571429"/>
    <node name="n7_5" xyz="-5.4351999471529329 20.284442352070435 6.2999999999999998"/>
    <node name="n7_6" xyz="-6.4704761275630158 24.148145657226706 8.9285714285714288"/>
    <node name="n8_0" xyz="-1.4999999999999993 2.598076211353316 0.12857142857142856"/>
    <node name="n8_1" xyz="-3.2499999999999987 5.6291651245988517 0.60357142857142854"/>
    <node name="n8_2" xyz="-4.9999999999999982 8.6602540378443873 1.4285714285714286"/>
    <node name="n8_3" xyz="-6.7499999999999973 11.691342951089922 2.6035714285714286"/>
    <node name="n8_4" xyz="-8.4999999999999964 14.722431864335459 4.128571428571429"/>
    <node name="n8_5" xyz="-10.499999999999995 18.186533479473212 6.2999999999999998"/>
    <node name="n8_6" xyz="-12.499999999999995 21.650635094610969 8.9285714285714288"/>
    <node name="n9_0" xyz="-2.1213203435596424 2.1213203435596428 0.12857142857142856"/>
    <node name="n9_1" xyz="-4.5961940777125587 4.5961940777125596 0.60357142857142854"/>
    <node name="n9_2" xyz="-7.0710678118654746 7.0710678118654755 1.4285714285714286"/>
    <node name="n9_3" xyz="-9.5459415460183905 9.5459415460183923 2.6035714285714286"/>
    <node name="n9_4" xyz="-12.020815280171307 12.020815280171309 4.128571428571429"/>
    <node name="n9_5" xyz="-14.849242404917497 14.849242404917499 6.2999999999999998"/>
    <node name="n9_6" xyz="-17.677669529663685 17.677669529663689 8.9285714285714288"/>
    <node name="n10_0" xyz="-2.598076211353316 1.4999999999999998 0.12857142857142856"/>
    <node name="n10_1" xyz="-5.6291651245988517 3.2499999999999996 0.60357142857142854"/>
    <node name="n10_2" xyz="-8.6602540378443873 4.9999999999999991 1.4285714285714286"/>
    <node name="n10_3" xyz="-11.691342951089922 6.7499999999999991 2.6035714285714286"/>
    <node name="n10_4" xyz="-14.722431864335459 8.4999999999999982 4.128571428571429"/>
    <node name="n10_5" xyz="-18.186533479473212 10.499999999999998 6.2999999999999998"/>
    <node name="n10_6" xyz="-21.650635094610969 12.499999999999998 8.9285714285714288"/>
    <node name="n11_0" xyz="-2.8977774788672046 0.77645713530756311 0.12857142857142856"/>
    <node name="n11_1" xyz="-6.2785178708789431 1.6823237931663866 0.60357142857142854"/>
    <node name="n11_2" xyz="-9.6592582628906811 2.5881904510252101 1.4285714285714286"/>
    <node name="n11_3" xyz="-13.039998654902421 3.4940571088840335 2.6035714285714286"/>
    <node name="n11_4" xyz="-16.420739046914161 4.399923766742857 4.128571428571429"/>
    <node name="n11_5" xyz="-20.284442352070432 5.4351999471529417 6.2999999999999998"/>
    <node name="n11_6" xyz="-24.148145657226706 6.4704761275630256 8.9285714285714288"/>
    <node name="n12_0" xyz="-3 3.6739403974420594e-16 0.12857142857142856"/>
    <node name="n12_1" xyz="-6.5 7.9602041944577955e-16 0.60357142857142854"/>
    <node name="n12_2" xyz="-10 1.2246467991473533e-15 1.4285714285714286"/>
    <node name="n12_3" xyz="-13.5 1.6532731788489269e-15 2.6035714285714286"/>
    <node name="n12_4" xyz="-17 2.0818995585505003e-15 4.128571428571429"/>
    <node name="n12_5" xyz="-21 2.5717582782094417e-15 6.2999999999999998"/>
    <node name="n12_6" xyz="-25 3.061616997868383e-15 8.9285714285714288"/>
    <node name="n13_0" xyz="-2.897777478867205 -0.77645713530756244 0.12857142857142856"/>
    <node name="n13_1" xyz="-6.278517870878944 -1.6823237931663853 0.60357142857142854"/>
    <node name="n13_2" xyz="-9.6592582628906829 -2.5881904510252078 1.4285714285714286"/>
    <node name="n13_3" xyz="-13.039998654902423 -3.4940571088840309 2.6035714285714286"/>
    <node name="n13_4" xyz="-16.420739046914161 -4.3999237667428535 4.128571428571429"/>
    <node name="n13_5" xyz="-20.284442352070435 -5.4351999471529364 6.2999999999999998"/>
    <node name="n13_6" xyz="-24.148145657226706 -6.4704761275630203 8.9285714285714288"/>
    <node name="n14_0" xyz="-2.5980762113533165 -1.4999999999999991 0.12857142857142856"/>
    <node name="n14_1" xyz="-5.6291651245988525 -3.2499999999999982 0.60357142857142854"/>
    <node name="n14_2" xyz="-8.6602540378443891 -4.9999999999999973 1.4285714285714286"/>
    <node name="n14_3" xyz="-11.691342951089924 -6.7499999999999964 2.6035714285714286"/>
    <node name="n14_4" xyz="-14.72243186433546 -8.4999999999999947 4.128571428571429"/>
    <node name="n14_5" xyz="-18.186533479473216 -10.499999999999995 6.2999999999999998"/>
    <node name="n14_6" xyz="-21.650635094610969 -12.499999999999993 8.9285714285714288"/>
    <node name="n15_0" xyz="-2.1213203435596437 -2.1213203435596415 0.12857142857142856"/>
    <node name="n15_1" xyz="-4.5961940777125614 -4.5961940777125561 0.60357142857142854"/>
    <node name="n15_2" xyz="-7.0710678118654791 -7.0710678118654711 1.4285714285714286"/>
    <node name="n15_3" xyz="-9.5459415460183976 -9.545941546018387 2.6035714285714286"/>
    <node name="n15_4" xyz="-12.020815280171314 -12.020815280171302 4.128571428571429"/>
    <node name="n15_5" xyz="-14.849242404917506 -14.84924240491749 6.2999999999999998"/>
    <node name="n15_6" xyz="-17.677669529663696 -17.677669529663678 8.9285714285714288"/>
    <node name="n16_0" xyz="-1.5000000000000013 -2.5980762113533151 0.12857142857142856"/>
    <node name="n16_1" xyz="-3.2500000000000027 -5.629165124598849 0.60357142857142854"/>
    <node name="n16_2" xyz="-5.0000000000000044 -8.6602540378443837 1.4285714285714286"/>
    <node name="n16_3" xyz="-6.7500000000000062 -11.691342951089919 2.6035714285714286"/>
    <node name="n16_4" xyz="-8.5000000000000071 -14.722431864335451 4.128571428571429"/>
    <node name="n16_5" xyz="-10.500000000000009 -18.186533479473205 6.2999999999999998"/>
    <node name="n16_6" xyz="-12.500000000000011 -21.650635094610958 8.9285714285714288"/>
    <node name="n17_0" xyz="-0.77645713530756189 -2.897777478867205 0.12857142857142856"/>
    <node name="n17_1" xyz="-1.6823237931663841 -6.278517870878944 0.60357142857142854"/>
    <node name="n17_2" xyz="-2.5881904510252065 -9.6592582628906829 1.4285714285714286"/>
    <node name="n17_3" xyz="-3.4940571088840287 -13.039998654902423 2.6035714285714286"/>
    <node name="n17_4" xyz="-4.3999237667428508 -16.420739046914161 4.128571428571429"/>
    <node name="n17_5" xyz="-5.4351999471529329 -20.284442352070435 6.2999999999999998"/>
    <node name="n17_6" xyz="-6.4704761275630158 -24.148145657226706 8.9285714285714288"/>
    <node name="n18_0" xyz="-5.5109105961630896e-16 -3 0.12857142857142856"/>
    <node name="n18_1" xyz="-1.1940306291686693e-15 -6.5 0.60357142857142854"/>
    <node name="n18_2" xyz="-1.8369701987210296e-15 -10 1.4285714285714286"/>
    <node name="n18_3" xyz="-2.4799097682733899e-15 -13.5 2.6035714285714286"/>
    <node name="n18_4" xyz="-3.1228493378257506e-15 -17 4.128571428571429"/>
    <node name="n18_5" xyz="-3.8576374173141627e-15 -21 6.2999999999999998"/>
    <node name="n18_6" xyz="-4.5924254968025744e-15 -25 8.9285714285714288"/>
    <node name="n19_0" xyz="0.77645713530756089 -2.897777478867205 0.12857142857142856"/>
    <node name="n19_1" xyz="1.6823237931663819 -6.2785178708789449 0.60357142857142854"/>
    <node name="n19_2" xyz="2.588190451025203 -9.6592582628906847 1.4285714285714286"/>
    <node name="n19_3" xyz="3.4940571088840242 -13.039998654902424 2.6035714285714286"/>
    <node name="n19_4" xyz="4.3999237667428446 -16.420739046914164 4.128571428571429"/>
    <node name="n19_5" xyz="5.4351999471529258 -20.284442352070435 6.2999999999999998"/>
    <node name="n19_6" xyz="6.4704761275630069 -24.14814565722671 8.9285714285714288"/>
    <node name="n20_0" xyz="1.5000000000000004 -2.598076211353316 0.12857142857142856"/>
    <node name="n20_1" xyz="3.2500000000000009 -5.6291651245988508 0.60357142857142854"/>
    <node name="n20_2" xyz="5.0000000000000009 -8.6602540378443855 1.4285714285714286"/>
    <node name="n20_3" xyz="6.7500000000000018 -11.69134295108992 2.6035714285714286"/>
    <node name="n20_4" xyz="8.5000000000000018 -14.722431864335457 4.128571428571429"/>
    <node name="n20_5" xyz="10.500000000000002 -18.186533479473212 6.2999999999999998"/>
    <node name="n20_6" xyz="12.500000000000004 -21.650635094610966 8.9285714285714288"/>
    <node name="n21_0" xyz="2.1213203435596419 -2.1213203435596428 0.12857142857142856"/>
    <node name="n21_1" xyz="4.5961940777125578 -4.5961940777125596 0.60357142857142854"/>
    <node name="n21_2" xyz="7.0710678118654737 -7.0710678118654773 1.4285714285714286"/>
    <node name="n21_3" xyz="9.5459415460183887 -9.5459415460183941 2.6035714285714286"/>
    <node name="n21_4" xyz="12.020815280171306 -12.020815280171311 4.128571428571429"/>
    <node name="n21_5" xyz="14.849242404917494 -14.849242404917501 6.2999999999999998"/>
    <node name="n21_6" xyz="17.677669529663685 -17.677669529663692 8.9285714285714288"/>
    <node name="n22_0" xyz="2.5980762113533151 -1.5000000000000013 0.12857142857142856"/>
    <node name="n22_1" xyz="5.629165124598849 -3.2500000000000027 0.60357142857142854"/>
    <node name="n22_2" xyz="8.6602540378443837 -5.0000000000000044 1.4285714285714286"/>
    <node name="n22_3" xyz="11.691342951089919 -6.7500000000000062 2.6035714285714286"/>
    <node name="n22_4" xyz="14.722431864335451 -8.5000000000000071 4.128571428571429"/>
    <node name="n22_5" xyz="18.186533479473205 -10.500000000000009 6.2999999999999998"/>
    <node name="n22_6" xyz="21.650635094610958 -12.500000000000011 8.9285714285714288"/>
    <node name="n23_0" xyz="2.8977774788672042 -0.77645713530756466 0.12857142857142856"/>
    <node name="n23_1" xyz="6.2785178708789422 -1.6823237931663901 0.60357142857142854"/>
    <node name="n23_2" xyz="9.6592582628906811 -2.5881904510252158 1.4285714285714286"/>
    <node name="n23_3" xyz="13.039998654902419 -3.4940571088840411 2.6035714285714286"/>
    <node name="n23_4" xyz="16.420739046914157 -4.3999237667428668 4.128571428571429"/>
    <node name="n23_5" xyz="20.284442352070428 -5.4351999471529533 6.2999999999999998"/>
    <node name="n23_6" xyz="24.148145657226703 -6.4704761275630389 8.9285714285714288"/>
    <beam name="spoke_0" from="hub" to="n0_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_0_1" from="n0_0" to="n0_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_0_2" from="n0_1" to="n0_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_0_3" from="n0_2" to="n0_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_0_4" from="n0_3" to="n0_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_0_5" from="n0_4" to="n0_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_0_6" from="n0_5" to="n0_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_0_0" from="n0_0" to="n1_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_0_1" from="n0_1" to="n1_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_0_2" from="n0_2" to="n1_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_0_3" from="n0_3" to="n1_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_0_4" from="n0_4" to="n1_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_0_5" from="n0_5" to="n1_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_0_6" from="n0_6" to="n1_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_1" from="hub" to="n1_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_1_1" from="n1_0" to="n1_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_1_2" from="n1_1" to="n1_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_1_3" from="n1_2" to="n1_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_1_4" from="n1_3" to="n1_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_1_5" from="n1_4" to="n1_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_1_6" from="n1_5" to="n1_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_1_0" from="n1_0" to="n2_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_1_1" from="n1_1" to="n2_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_1_2" from="n1_2" to="n2_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_1_3" from="n1_3" to="n2_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_1_4" from="n1_4" to="n2_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_1_5" from="n1_5" to="n2_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_1_6" from="n1_6" to="n2_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_2" from="hub" to="n2_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_2_1" from="n2_0" to="n2_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_2_2" from="n2_1" to="n2_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_2_3" from="n2_2" to="n2_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_2_4" from="n2_3" to="n2_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_2_5" from="n2_4" to="n2_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_2_6" from="n2_5" to="n2_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_2_0" from="n2_0" to="n3_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_2_1" from="n2_1" to="n3_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_2_2" from="n2_2" to="n3_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_2_3" from="n2_3" to="n3_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_2_4" from="n2_4" to="n3_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_2_5" from="n2_5" to="n3_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_2_6" from="n2_6" to="n3_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_3" from="hub" to="n3_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_3_1" from="n3_0" to="n3_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_3_2" from="n3_1" to="n3_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_3_3" from="n3_2" to="n3_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_3_4" from="n3_3" to="n3_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_3_5" from="n3_4" to="n3_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_3_6" from="n3_5" to="n3_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_3_0" from="n3_0" to="n4_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_3_1" from="n3_1" to="n4_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_3_2" from="n3_2" to="n4_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_3_3" from="n3_3" to="n4_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_3_4" from="n3_4" to="n4_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_3_5" from="n3_5" to="n4_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_3_6" from="n3_6" to="n4_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_4" from="hub" to="n4_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_4_1" from="n4_0" to="n4_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_4_2" from="n4_1" to="n4_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_4_3" from="n4_2" to="n4_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_4_4" from="n4_3" to="n4_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_4_5" from="n4_4" to="n4_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_4_6" from="n4_5" to="n4_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_4_0" from="n4_0" to="n5_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_4_1" from="n4_1" to="n5_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_4_2" from="n4_2" to="n5_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_4_3" from="n4_3" to="n5_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_4_4" from="n4_4" to="n5_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_4_5" from="n4_5" to="n5_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_4_6" from="n4_6" to="n5_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_5" from="hub" to="n5_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_5_1" from="n5_0" to="n5_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_5_2" from="n5_1" to="n5_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_5_3" from="n5_2" to="n5_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_5_4" from="n5_3" to="n5_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_5_5" from="n5_4" to="n5_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_5_6" from="n5_5" to="n5_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_5_0" from="n5_0" to="n6_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_5_1" from="n5_1" to="n6_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_5_2" from="n5_2" to="n6_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_5_3" from="n5_3" to="n6_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_5_4" from="n5_4" to="n6_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_5_5" from="n5_5" to="n6_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_5_6" from="n5_6" to="n6_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_6" from="hub" to="n6_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_6_1" from="n6_0" to="n6_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_6_2" from="n6_1" to="n6_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_6_3" from="n6_2" to="n6_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_6_4" from="n6_3" to="n6_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_6_5" from="n6_4" to="n6_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_6_6" from="n6_5" to="n6_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_6_0" from="n6_0" to="n7_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_6_1" from="n6_1" to="n7_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_6_2" from="n6_2" to="n7_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_6_3" from="n6_3" to="n7_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_6_4" from="n6_4" to="n7_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_6_5" from="n6_5" to="n7_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_6_6" from="n6_6" to="n7_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_7" from="hub" to="n7_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_7_1" from="n7_0" to="n7_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_7_2" from="n7_1" to="n7_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_7_3" from="n7_2" to="n7_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_7_4" from="n7_3" to="n7_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_7_5" from="n7_4" to="n7_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_7_6" from="n7_5" to="n7_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_7_0" from="n7_0" to="n8_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_7_1" from="n7_1" to="n8_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_7_2" from="n7_2" to="n8_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_7_3" from="n7_3" to="n8_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_7_4" from="n7_4" to="n8_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_7_5" from="n7_5" to="n8_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_7_6" from="n7_6" to="n8_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_8" from="hub" to="n8_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_8_1" from="n8_0" to="n8_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_8_2" from="n8_1" to="n8_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_8_3" from="n8_2" to="n8_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_8_4" from="n8_3" to="n8_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_8_5" from="n8_4" to="n8_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_8_6" from="n8_5" to="n8_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_8_0" from="n8_0" to="n9_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_8_1" from="n8_1" to="n9_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_8_2" from="n8_2" to="n9_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_8_3" from="n8_3" to="n9_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_8_4" from="n8_4" to="n9_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_8_5" from="n8_5" to="n9_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_8_6" from="n8_6" to="n9_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_9" from="hub" to="n9_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_9_1" from="n9_0" to="n9_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_9_2" from="n9_1" to="n9_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_9_3" from="n9_2" to="n9_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_9_4" from="n9_3" to="n9_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_9_5" from="n9_4" to="n9_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_9_6" from="n9_5" to="n9_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_9_0" from="n9_0" to="n10_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_9_1" from="n9_1" to="n10_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_9_2" from="n9_2" to="n10_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_9_3" from="n9_3" to="n10_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_9_4" from="n9_4" to="n10_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_9_5" from="n9_5" to="n10_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_9_6" from="n9_6" to="n10_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_10" from="hub" to="n10_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_10_1" from="n10_0" to="n10_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_10_2" from="n10_1" to="n10_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_10_3" from="n10_2" to="n10_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_10_4" from="n10_3" to="n10_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_10_5" from="n10_4" to="n10_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_10_6" from="n10_5" to="n10_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_10_0" from="n10_0" to="n11_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_10_1" from="n10_1" to="n11_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_10_2" from="n10_2" to="n11_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_10_3" from="n10_3" to="n11_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_10_4" from="n10_4" to="n11_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_10_5" from="n10_5" to="n11_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_10_6" from="n10_6" to="n11_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_11" from="hub" to="n11_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_11_1" from="n11_0" to="n11_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_11_2" from="n11_1" to="n11_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_11_3" from="n11_2" to="n11_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_11_4" from="n11_3" to="n11_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_11_5" from="n11_4" to="n11_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_11_6" from="n11_5" to="n11_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_11_0" from="n11_0" to="n12_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_11_1" from="n11_1" to="n12_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_11_2" from="n11_2" to="n12_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_11_3" from="n11_3" to="n12_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_11_4" from="n11_4" to="n12_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_11_5" from="n11_5" to="n12_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_11_6" from="n11_6" to="n12_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_12" from="hub" to="n12_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_12_1" from="n12_0" to="n12_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_12_2" from="n12_1" to="n12_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_12_3" from="n12_2" to="n12_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_12_4" from="n12_3" to="n12_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_12_5" from="n12_4" to="n12_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_12_6" from="n12_5" to="n12_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_12_0" from="n12_0" to="n13_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_12_1" from="n12_1" to="n13_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_12_2" from="n12_2" to="n13_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_12_3" from="n12_3" to="n13_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_12_4" from="n12_4" to="n13_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_12_5" from="n12_5" to="n13_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_12_6" from="n12_6" to="n13_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_13" from="hub" to="n13_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_13_1" from="n13_0" to="n13_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_13_2" from="n13_1" to="n13_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_13_3" from="n13_2" to="n13_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_13_4" from="n13_3" to="n13_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_13_5" from="n13_4" to="n13_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_13_6" from="n13_5" to="n13_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_13_0" from="n13_0" to="n14_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_13_1" from="n13_1" to="n14_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_13_2" from="n13_2" to="n14_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_13_3" from="n13_3" to="n14_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_13_4" from="n13_4" to="n14_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_13_5" from="n13_5" to="n14_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_13_6" from="n13_6" to="n14_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_14" from="hub" to="n14_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_14_1" from="n14_0" to="n14_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_14_2" from="n14_1" to="n14_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_14_3" from="n14_2" to="n14_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_14_4" from="n14_3" to="n14_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_14_5" from="n14_4" to="n14_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_14_6" from="n14_5" to="n14_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_14_0" from="n14_0" to="n15_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_14_1" from="n14_1" to="n15_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_14_2" from="n14_2" to="n15_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_14_3" from="n14_3" to="n15_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_14_4" from="n14_4" to="n15_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_14_5" from="n14_5" to="n15_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_14_6" from="n14_6" to="n15_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_15" from="hub" to="n15_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_15_1" from="n15_0" to="n15_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_15_2" from="n15_1" to="n15_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_15_3" from="n15_2" to="n15_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_15_4" from="n15_3" to="n15_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_15_5" from="n15_4" to="n15_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_15_6" from="n15_5" to="n15_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_15_0" from="n15_0" to="n16_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_15_1" from="n15_1" to="n16_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_15_2" from="n15_2" to="n16_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_15_3" from="n15_3" to="n16_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_15_4" from="n15_4" to="n16_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_15_5" from="n15_5" to="n16_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_15_6" from="n15_6" to="n16_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_16" from="hub" to="n16_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_16_1" from="n16_0" to="n16_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_16_2" from="n16_1" to="n16_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_16_3" from="n16_2" to="n16_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_16_4" from="n16_3" to="n16_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_16_5" from="n16_4" to="n16_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_16_6" from="n16_5" to="n16_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_16_0" from="n16_0" to="n17_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_16_1" from="n16_1" to="n17_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_16_2" from="n16_2" to="n17_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_16_3" from="n16_3" to="n17_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_16_4" from="n16_4" to="n17_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_16_5" from="n16_5" to="n17_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_16_6" from="n16_6" to="n17_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_17" from="hub" to="n17_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_17_1" from="n17_0" to="n17_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_17_2" from="n17_1" to="n17_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_17_3" from="n17_2" to="n17_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_17_4" from="n17_3" to="n17_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_17_5" from="n17_4" to="n17_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_17_6" from="n17_5" to="n17_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_17_0" from="n17_0" to="n18_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_17_1" from="n17_1" to="n18_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_17_2" from="n17_2" to="n18_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_17_3" from="n17_3" to="n18_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_17_4" from="n17_4" to="n18_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_17_5" from="n17_5" to="n18_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_17_6" from="n17_6" to="n18_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_18" from="hub" to="n18_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_18_1" from="n18_0" to="n18_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_18_2" from="n18_1" to="n18_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_18_3" from="n18_2" to="n18_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_18_4" from="n18_3" to="n18_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_18_5" from="n18_4" to="n18_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_18_6" from="n18_5" to="n18_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_18_0" from="n18_0" to="n19_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_18_1" from="n18_1" to="n19_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_18_2" from="n18_2" to="n19_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_18_3" from="n18_3" to="n19_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_18_4" from="n18_4" to="n19_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_18_5" from="n18_5" to="n19_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_18_6" from="n18_6" to="n19_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_19" from="hub" to="n19_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_19_1" from="n19_0" to="n19_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_19_2" from="n19_1" to="n19_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_19_3" from="n19_2" to="n19_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_19_4" from="n19_3" to="n19_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_19_5" from="n19_4" to="n19_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_19_6" from="n19_5" to="n19_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_19_0" from="n19_0" to="n20_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_19_1" from="n19_1" to="n20_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_19_2" from="n19_2" to="n20_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_19_3" from="n19_3" to="n20_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_19_4" from="n19_4" to="n20_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_19_5" from="n19_5" to="n20_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_19_6" from="n19_6" to="n20_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_20" from="hub" to="n20_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_20_1" from="n20_0" to="n20_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_20_2" from="n20_1" to="n20_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_20_3" from="n20_2" to="n20_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_20_4" from="n20_3" to="n20_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_20_5" from="n20_4" to="n20_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_20_6" from="n20_5" to="n20_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_20_0" from="n20_0" to="n21_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_20_1" from="n20_1" to="n21_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_20_2" from="n20_2" to="n21_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_20_3" from="n20_3" to="n21_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_20_4" from="n20_4" to="n21_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_20_5" from="n20_5" to="n21_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_20_6" from="n20_6" to="n21_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_21" from="hub" to="n21_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_21_1" from="n21_0" to="n21_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_21_2" from="n21_1" to="n21_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_21_3" from="n21_2" to="n21_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_21_4" from="n21_3" to="n21_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_21_5" from="n21_4" to="n21_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_21_6" from="n21_5" to="n21_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_21_0" from="n21_0" to="n22_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_21_1" from="n21_1" to="n22_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_21_2" from="n21_2" to="n22_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_21_3" from="n21_3" to="n22_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_21_4" from="n21_4" to="n22_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_21_5" from="n21_5" to="n22_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_21_6" from="n21_6" to="n22_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_22" from="hub" to="n22_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_22_1" from="n22_0" to="n22_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_22_2" from="n22_1" to="n22_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_22_3" from="n22_2" to="n22_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_22_4" from="n22_3" to="n22_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_22_5" from="n22_4" to="n22_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_22_6" from="n22_5" to="n22_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_22_0" from="n22_0" to="n23_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_22_1" from="n22_1" to="n23_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_22_2" from="n22_2" to="n23_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_22_3" from="n22_3" to="n23_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_22_4" from="n22_4" to="n23_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_22_5" from="n22_5" to="n23_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_22_6" from="n22_6" to="n23_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="spoke_23" from="hub" to="n23_2" up="0 0 1" section="bus_hub_spoke" material="bus_hub_cone"></beam>
    <beam name="rib_23_1" from="n23_0" to="n23_1" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_23_2" from="n23_1" to="n23_2" up="0 0 1" section="bus_rib_inner" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_23_3" from="n23_2" to="n23_3" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_23_4" from="n23_3" to="n23_4" up="0 0 1" section="bus_rib_middle" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_23_5" from="n23_4" to="n23_5" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="rib_23_6" from="n23_5" to="n23_6" up="0 0 1" section="bus_rib_outer" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_23_0" from="n23_0" to="n0_0" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_23_1" from="n23_1" to="n0_1" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_23_2" from="n23_2" to="n0_2" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_23_3" from="n23_3" to="n0_3" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_23_4" from="n23_4" to="n0_4" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_23_5" from="n23_5" to="n0_5" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <beam name="hoop_23_6" from="n23_6" to="n0_6" up="0 0 1" section="bus_hoop" material="structural_steel"><added_mass per_length="257.657"/></beam>
    <output name="m1_0_0" node="n0_0"/>
    <output name="m1_0_1" node="n0_1"/>
    <output name="m1_0_2" node="n0_2"/>
    <output name="m1_0_3" node="n0_3"/>
    <output name="m1_0_4" node="n0_4"/>
    <output name="m1_0_5" node="n0_5"/>
    <output name="m1_0_6" node="n0_6"/>
    <output name="m1_1_0" node="n1_0"/>
    <output name="m1_1_1" node="n1_1"/>
    <output name="m1_1_2" node="n1_2"/>
    <output name="m1_1_3" node="n1_3"/>
    <output name="m1_1_4" node="n1_4"/>
    <output name="m1_1_5" node="n1_5"/>
    <output name="m1_1_6" node="n1_6"/>
    <output name="m1_2_0" node="n2_0"/>
    <output name="m1_2_1" node="n2_1"/>
    <output name="m1_2_2" node="n2_2"/>
    <output name="m1_2_3" node="n2_3"/>
    <output name="m1_2_4" node="n2_4"/>
    <output name="m1_2_5" node="n2_5"/>
    <output name="m1_2_6" node="n2_6"/>
    <output name="m1_3_0" node="n3_0"/>
    <output name="m1_3_1" node="n3_1"/>
    <output name="m1_3_2" node="n3_2"/>
    <output name="m1_3_3" node="n3_3"/>
    <output name="m1_3_4" node="n3_4"/>
    <output name="m1_3_5" node="n3_5"/>
    <output name="m1_3_6" node="n3_6"/>
    <output name="m1_4_0" node="n4_0"/>
    <output name="m1_4_1" node="n4_1"/>
    <output name="m1_4_2" node="n4_2"/>
    <output name="m1_4_3" node="n4_3"/>
    <output name="m1_4_4" node="n4_4"/>
    <output name="m1_4_5" node="n4_5"/>
    <output name="m1_4_6" node="n4_6"/>
    <output name="m1_5_0" node="n5_0"/>
    <output name="m1_5_1" node="n5_1"/>
    <output name="m1_5_2" node="n5_2"/>
    <output name="m1_5_3" node="n5_3"/>
    <output name="m1_5_4" node="n5_4"/>
    <output name="m1_5_5" node="n5_5"/>
    <output name="m1_5_6" node="n5_6"/>
    <output name="m1_6_0" node="n6_0"/>
    <output name="m1_6_1" node="n6_1"/>
    <output name="m1_6_2" node="n6_2"/>
    <output name="m1_6_3" node="n6_3"/>
    <output name="m1_6_4" node="n6_4"/>
    <output name="m1_6_5" node="n6_5"/>
    <output name="m1_6_6" node="n6_6"/>
    <output name="m1_7_0" node="n7_0"/>
    <output name="m1_7_1" node="n7_1"/>
    <output name="m1_7_2" node="n7_2"/>
    <output name="m1_7_3" node="n7_3"/>
    <output name="m1_7_4" node="n7_4"/>
    <output name="m1_7_5" node="n7_5"/>
    <output name="m1_7_6" node="n7_6"/>
    <output name="m1_8_0" node="n8_0"/>
    <output name="m1_8_1" node="n8_1"/>
    <output name="m1_8_2" node="n8_2"/>
    <output name="m1_8_3" node="n8_3"/>
    <output name="m1_8_4" node="n8_4"/>
    <output name="m1_8_5" node="n8_5"/>
    <output name="m1_8_6" node="n8_6"/>
    <output name="m1_9_0" node="n9_0"/>
    <output name="m1_9_1" node="n9_1"/>
    <output name="m1_9_2" node="n9_2"/>
    <output name="m1_9_3" node="n9_3"/>
    <output name="m1_9_4" node="n9_4"/>
    <output name="m1_9_5" node="n9_5"/>
    <output name="m1_9_6" node="n9_6"/>
    <output name="m1_10_0" node="n10_0"/>
    <output name="m1_10_1" node="n10_1"/>
    <output name="m1_10_2" node="n10_2"/>
    <output name="m1_10_3" node="n10_3"/>
    <output name="m1_10_4" node="n10_4"/>
    <output name="m1_10_5" node="n10_5"/>
    <output name="m1_10_6" node="n10_6"/>
    <output name="m1_11_0" node="n11_0"/>
    <output name="m1_11_1" node="n11_1"/>
    <output name="m1_11_2" node="n11_2"/>
    <output name="m1_11_3" node="n11_3"/>
    <output name="m1_11_4" node="n11_4"/>
    <output name="m1_11_5" node="n11_5"/>
    <output name="m1_11_6" node="n11_6"/>
    <output name="m1_12_0" node="n12_0"/>
    <output name="m1_12_1" node="n12_1"/>
    <output name="m1_12_2" node="n12_2"/>
    <output name="m1_12_3" node="n12_3"/>
    <output name="m1_12_4" node="n12_4"/>
    <output name="m1_12_5" node="n12_5"/>
    <output name="m1_12_6" node="n12_6"/>
    <output name="m1_13_0" node="n13_0"/>
    <output name="m1_13_1" node="n13_1"/>
    <output name="m1_13_2" node="n13_2"/>
    <output name="m1_13_3" node="n13_3"/>
    <output name="m1_13_4" node="n13_4"/>
    <output name="m1_13_5" node="n13_5"/>
    <output name="m1_13_6" node="n13_6"/>
    <output name="m1_14_0" node="n14_0"/>
    <output name="m1_14_1" node="n14_1"/>
    <output name="m1_14_2" node="n14_2"/>
    <output name="m1_14_3" node="n14_3"/>
    <output name="m1_14_4" node="n14_4"/>
    <output name="m1_14_5" node="n14_5"/>
    <output name="m1_14_6" node="n14_6"/>
    <output name="m1_15_0" node="n15_0"/>
    <output name="m1_15_1" node="n15_1"/>
    <output name="m1_15_2" node="n15_2"/>
    <output name="m1_15_3" node="n15_3"/>
    <output name="m1_15_4" node="n15_4"/>
    <output name="m1_15_5" node="n15_5"/>
    <output name="m1_15_6" node="n15_6"/>
    <output name="m1_16_0" node="n16_0"/>
    <output name="m1_16_1" node="n16_1"/>
    <output name="m1_16_2" node="n16_2"/>
    <output name="m1_16_3" node="n16_3"/>
    <output name="m1_16_4" node="n16_4"/>
    <output name="m1_16_5" node="n16_5"/>
    <output name="m1_16_6" node="n16_6"/>
    <output name="m1_17_0" node="n17_0"/>
    <output name="m1_17_1" node="n17_1"/>
    <output name="m1_17_2" node="n17_2"/>
    <output name="m1_17_3" node="n17_3"/>
    <output name="m1_17_4" node="n17_4"/>
    <output name="m1_17_5" node="n17_5"/>
    <output name="m1_17_6" node="n17_6"/>
    <output name="m1_18_0" node="n18_0"/>
    <output name="m1_18_1" node="n18_1"/>
    <output name="m1_18_2" node="n18_2"/>
    <output name="m1_18_3" node="n18_3"/>
    <output name="m1_18_4" node="n18_4"/>
    <output name="m1_18_5" node="n18_5"/>
    <output name="m1_18_6" node="n18_6"/>
    <output name="m1_19_0" node="n19_0"/>
    <output name="m1_19_1" node="n19_1"/>
    <output name="m1_19_2" node="n19_2"/>
    <output name="m1_19_3" node="n19_3"/>
    <output name="m1_19_4" node="n19_4"/>
    <output name="m1_19_5" node="n19_5"/>
    <output name="m1_19_6" node="n19_6"/>
    <output name="m1_20_0" node="n20_0"/>
    <output name="m1_20_1" node="n20_1"/>
    <output name="m1_20_2" node="n20_2"/>
    <output name="m1_20_3" node="n20_3"/>
    <output name="m1_20_4" node="n20_4"/>
    <output name="m1_20_5" node="n20_5"/>
    <output name="m1_20_6" node="n20_6"/>
    <output name="m1_21_0" node="n21_0"/>
    <output name="m1_21_1" node="n21_1"/>
    <output name="m1_21_2" node="n21_2"/>
    <output name="m1_21_3" node="n21_3"/>
    <output name="m1_21_4" node="n21_4"/>
    <output name="m1_21_5" node="n21_5"/>
    <output name="m1_21_6" node="n21_6"/>
    <output name="m1_22_0" node="n22_0"/>
    <output name="m1_22_1" node="n22_1"/>
    <output name="m1_22_2" node="n22_2"/>
    <output name="m1_22_3" node="n22_3"/>
    <output name="m1_22_4" node="n22_4"/>
    <output name="m1_22_5" node="n22_5"/>
    <output name="m1_22_6" node="n22_6"/>
    <output name="m1_23_0" node="n23_0"/>
    <output name="m1_23_1" node="n23_1"/>
    <output name="m1_23_2" node="n23_2"/>
    <output name="m1_23_3" node="n23_3"/>
    <output name="m1_23_4" node="n23_4"/>
    <output name="m1_23_5" node="n23_5"/>
    <output name="m1_23_6" node="n23_6"/>
    <output name="quadrupod_foot_1" node="n9_4"/>
    <output name="quadrupod_foot_2" node="n15_4"/>
    <output name="quadrupod_foot_3" node="n21_4"/>
    <output name="quadrupod_foot_4" node="n3_4"/>
  </bs:superelement>
  <!-- Azimuth-structure towers and elevation bearings, lumped at the elevation axis. -->
  <bs:compliance joint="el_bearing_support" stiffness="3.25275e+08 4.29598e+08 3e+09 6e+11 6e+11 1.5e+12"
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
  <bs:drive joint="az" axis="az" motor_inertia="1.05598e+08" stiffness="2.66388e+11" damping="4.74384e+08" torque_limit="3.90967e+07"
             acceleration_limit="0.03490658504"/>
  <bs:encoder joint="az" side="load"/>
  <bs:drive joint="el" axis="el" motor_inertia="5.41216e+07" stiffness="6e+11" damping="5.0969e+08" torque_limit="1.4169e+07"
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
    <m1 link="bus" focal_length="17.5" conic="-1.0169037" diameter="50"><origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
      <!-- M1 follows the BUS's surface points: best-fit paraboloid (docs/pointing.md, "Deformed M1"). -->
      <surface superelement="bus" outputs="m1_*" weighting="area"/></m1>
    <m2 link="m2_unit" conic="-1.8694351" diameter="12"><origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/></m2>
    <fold link="el_structure"><origin xyz="0 0 0" rpy="1.5707963267948966 -0 2.3561944901923448"/></fold>
    <receiver link="nasmyth_cabin_a"><origin xyz="0 -2 3"/></receiver>
  </bs:optics>
</robot>
