<?xml version="1.0"?>
<!-- Cart (prismatic along x, 2 kg) carrying a pendulum (revolute about y, 0.7 kg, centre of mass
     0.5 m below the pivot at θ = 0, 0.03 kg.m2 about it): its M, C q̇ and g have a closed form. -->
<robot name="cartpole">
  <link name="rail"/>
  <joint name="slide" type="prismatic">
    <parent link="rail"/><child link="cart"/>
    <origin xyz="0 0 1.0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="100" velocity="5"/>
  </joint>
  <link name="cart">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="hinge" type="continuous">
    <parent link="cart"/><child link="pole"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <link name="pole">
    <inertial><origin xyz="0 0 -0.5" rpy="0 0 0"/><mass value="0.7"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.001"/></inertial>
  </link>
</robot>
