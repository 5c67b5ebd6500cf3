<?xml version="1.0"?>
<!-- 12-joint spatial chain for the scaling benchmarks: joints alternate about z and y,
     0.12 m apart, masses 3.0 kg down to 0.8 kg; frame "tool" 0.05 m beyond the last joint -->
<robot name="chain12">
  <link name="base"/>
  <link name="link1">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="3.000"/>
      <inertia ixx="0.004275" ixy="0" ixz="0" iyy="0.004275" iyz="0" izz="0.001350"/>
    </inertial>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/>
    <child link="link1"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link2">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="2.800"/>
      <inertia ixx="0.003990" ixy="0" ixz="0" iyy="0.003990" iyz="0" izz="0.001260"/>
    </inertial>
  </link>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="2.600"/>
      <inertia ixx="0.003705" ixy="0" ixz="0" iyy="0.003705" iyz="0" izz="0.001170"/>
    </inertial>
  </link>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link4">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="2.400"/>
      <inertia ixx="0.003420" ixy="0" ixz="0" iyy="0.003420" iyz="0" izz="0.001080"/>
    </inertial>
  </link>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link5">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="2.200"/>
      <inertia ixx="0.003135" ixy="0" ixz="0" iyy="0.003135" iyz="0" izz="0.000990"/>
    </inertial>
  </link>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link6">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="2.000"/>
      <inertia ixx="0.002850" ixy="0" ixz="0" iyy="0.002850" iyz="0" izz="0.000900"/>
    </inertial>
  </link>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link7">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="1.800"/>
      <inertia ixx="0.002565" ixy="0" ixz="0" iyy="0.002565" iyz="0" izz="0.000810"/>
    </inertial>
  </link>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link8">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="1.600"/>
      <inertia ixx="0.002280" ixy="0" ixz="0" iyy="0.002280" iyz="0" izz="0.000720"/>
    </inertial>
  </link>
  <joint name="joint8" type="revolute">
    <parent link="link7"/>
    <child link="link8"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link9">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="1.400"/>
      <inertia ixx="0.001995" ixy="0" ixz="0" iyy="0.001995" iyz="0" izz="0.000630"/>
    </inertial>
  </link>
  <joint name="joint9" type="revolute">
    <parent link="link8"/>
    <child link="link9"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link10">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="1.200"/>
      <inertia ixx="0.001710" ixy="0" ixz="0" iyy="0.001710" iyz="0" izz="0.000540"/>
    </inertial>
  </link>
  <joint name="joint10" type="revolute">
    <parent link="link9"/>
    <child link="link10"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link11">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="1.000"/>
      <inertia ixx="0.001425" ixy="0" ixz="0" iyy="0.001425" iyz="0" izz="0.000450"/>
    </inertial>
  </link>
  <joint name="joint11" type="revolute">
    <parent link="link10"/>
    <child link="link11"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="link12">
    <inertial>
      <origin xyz="0.002 -0.001 0.06" rpy="0 0 0"/>
      <mass value="0.800"/>
      <inertia ixx="0.001140" ixy="0" ixz="0" iyy="0.001140" iyz="0" izz="0.000360"/>
    </inertial>
  </link>
  <joint name="joint12" type="revolute">
    <parent link="link11"/>
    <child link="link12"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="200" velocity="2.0"/>
  </joint>
  <link name="tool"/>
  <joint name="tool_joint" type="fixed">
    <parent link="link12"/>
    <child link="tool"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
</robot>
