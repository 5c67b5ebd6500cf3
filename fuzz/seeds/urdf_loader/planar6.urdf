<?xml version="1.0"?>
<!-- A six-joint planar arm (m = 6, l = 2) for the four virtual-arm cases of Theorem 1 (the
     paper's Fig. 3): every link 0.25 m long, 1.0 kg, centre of mass at mid-link, 0.02 kg.m2 about
     it. Joints rotate about z in the horizontal x-y plane. Frames: link1..6 at the joints, tip. -->
<robot name="planar6">
  <link name="base"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0.0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265358979" upper="3.14159265358979" effort="200" velocity="10"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0.125 0 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265358979" upper="3.14159265358979" effort="200" velocity="10"/>
  </joint>
  <link name="link2">
    <inertial><origin xyz="0.125 0 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265358979" upper="3.14159265358979" effort="200" velocity="10"/>
  </joint>
  <link name="link3">
    <inertial><origin xyz="0.125 0 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/><child link="link4"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265358979" upper="3.14159265358979" effort="200" velocity="10"/>
  </joint>
  <link name="link4">
    <inertial><origin xyz="0.125 0 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/><child link="link5"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265358979" upper="3.14159265358979" effort="200" velocity="10"/>
  </joint>
  <link name="link5">
    <inertial><origin xyz="0.125 0 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/><child link="link6"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265358979" upper="3.14159265358979" effort="200" velocity="10"/>
  </joint>
  <link name="link6">
    <inertial><origin xyz="0.125 0 0" rpy="0 0 0"/><mass value="1.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="tip_fixed" type="fixed">
    <parent link="link6"/><child link="tip"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
