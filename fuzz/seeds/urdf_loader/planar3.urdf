<?xml version="1.0"?>
<!-- The three-joint planar arm of Tsuji, Jazidie, Kaneko and Nagamachi (ICARCV '94), Table I:
     every link 0.4 m long, 3.0 kg, centre of mass 0.2 m from its proximal joint, moment of inertia
     0.32 kg.m2. The table does not say about which point; tandem reads it as the moment about the
     link's centre of mass and about the joint axis direction (izz). ixx = iyy = 0.32 as well, which
     keeps the inertia physically consistent (triangle inequality) and does not enter the planar
     dynamics. Joints rotate about z; the arm moves in the horizontal x-y plane, so gravity (along
     -z) produces no joint torque. Frames: link1..3 at the joints, tip at the end effector. -->
<robot name="planar3">
  <link name="base"/>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0.0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265358979" upper="3.14159265358979" effort="200" velocity="10"/>
  </joint>
  <link name="link1">
    <inertial><origin xyz="0.2 0 0" rpy="0 0 0"/><mass value="3.0"/>
      <inertia ixx="0.32" ixy="0" ixz="0" iyy="0.32" iyz="0" izz="0.32"/></inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265358979" upper="3.14159265358979" effort="200" velocity="10"/>
  </joint>
  <link name="link2">
    <inertial><origin xyz="0.2 0 0" rpy="0 0 0"/><mass value="3.0"/>
      <inertia ixx="0.32" ixy="0" ixz="0" iyy="0.32" iyz="0" izz="0.32"/></inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14159265358979" upper="3.14159265358979" effort="200" velocity="10"/>
  </joint>
  <link name="link3">
    <inertial><origin xyz="0.2 0 0" rpy="0 0 0"/><mass value="3.0"/>
      <inertia ixx="0.32" ixy="0" ixz="0" iyy="0.32" iyz="0" izz="0.32"/></inertial>
  </link>
  <joint name="tip_fixed" type="fixed">
    <parent link="link3"/><child link="tip"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
</robot>
