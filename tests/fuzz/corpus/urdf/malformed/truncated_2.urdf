<?xml version="1.0"?>
<!-- A planar two-link arm (l1 = 0.5 m, l2 = 0.4 m, z axes) for tests: closed-form FK and Jacobians. -->
<robot name="two_link">
  <link name="base"/>
  <link name="upper">
    <inertial><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="fore">
    <inertial><origin xyz="0.2 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="hand"/>