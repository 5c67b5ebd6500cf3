<?xml version="1.0"?>
<!-- A branched test tree exercising what the shipped arms do not: a revolute joint about a skewed
     axis, prismatic joints (one of them carrying a revolute), a continuous joint, joint origins
     with rpy, inertials with off-diagonal terms and a rotated (rpy) origin, fixed links with mass
     that must be merged into their parent body, a massless fixed frame and a non-unit axis.

     base ─ j_root (revolute, axis 0.3 -0.5 0.8) ─ trunk ┬ j_slide (prismatic 1 1 0) ─ slider ─ j_spin (continuous) ─ spinner ─ tool_fixed ─ tool (2nd mass)
                                                         └ j_elbow (revolute, axis 0 2 0) ─ forearm ─ j_poke (prismatic) ─ poker ─ sensor_fixed ─ sensor (no mass) -->
<robot name="tree">
  <link name="base"/>
  <joint name="j_root" type="revolute">
    <parent link="base"/><child link="trunk"/>
    <origin xyz="0.05 -0.02 0.3" rpy="0.1 -0.2 0.3"/><axis xyz="0.3 -0.5 0.8"/>
    <limit lower="-2.5" upper="2.5" effort="150" velocity="3"/>
  </joint>
  <link name="trunk">
    <inertial><origin xyz="0.02 0.01 0.15" rpy="0.4 -0.3 0.7"/><mass value="4.0"/>
      <inertia ixx="0.06" ixy="0.004" ixz="-0.003" iyy="0.05" iyz="0.002" izz="0.02"/></inertial>
  </link>
  <joint name="j_slide" type="prismatic">
    <parent link="trunk"/><child link="slider"/>
    <origin xyz="0.1 0.0 0.3" rpy="0 0.5 0"/><axis xyz="1 1 0"/>
    <limit lower="-0.3" upper="0.4" effort="500" velocity="0.5"/>
  </joint>
  <link name="slider">
    <inertial><origin xyz="0.0 0.03 -0.02" rpy="-0.6 0.2 1.1"/><mass value="1.5"/>
      <inertia ixx="0.004" ixy="-0.0005" ixz="0.0003" iyy="0.005" iyz="-0.0004" izz="0.003"/></inertial>
  </link>
  <joint name="j_spin" type="continuous">
    <parent link="slider"/><child link="spinner"/>
    <origin xyz="0.0 0.0 0.12" rpy="1.2 0 -0.4"/><axis xyz="0 0 1"/>
  </joint>
  <link name="spinner">
    <inertial><origin xyz="0.05 0.0 0.01" rpy="0 0 0"/><mass value="0.8"/>
      <inertia ixx="0.001" ixy="0.0001" ixz="0" iyy="0.002" iyz="0" izz="0.0015"/></inertial>
  </link>
  <joint name="tool_fixed" type="fixed">
    <parent link="spinner"/><child link="tool"/>
    <origin xyz="0.1 0.02 0.0" rpy="0.3 0.2 0.1"/>
  </joint>
  <link name="tool">
    <inertial><origin xyz="0.03 0.0 0.0" rpy="0 0.3 0"/><mass value="0.5"/>
      <inertia ixx="0.0008" ixy="0" ixz="0.0001" iyy="0.0009" iyz="0" izz="0.0006"/></inertial>
  </link>
  <joint name="j_elbow" type="revolute">
    <parent link="trunk"/><child link="forearm"/>
    <origin xyz="-0.05 0.0 0.35" rpy="0 0 1.5707963267948966"/><axis xyz="0 2 0"/>
    <limit lower="-2.0" upper="2.0" effort="80" velocity="2.5"/>
  </joint>
  <link name="forearm">
    <inertial><origin xyz="0.0 0.0 0.2" rpy="0.2 0.1 0"/><mass value="2.2"/>
      <inertia ixx="0.03" ixy="0.001" ixz="0.002" iyy="0.028" iyz="-0.001" izz="0.006"/></inertial>
  </link>
  <joint name="j_poke" type="prismatic">
    <parent link="forearm"/><child link="poker"/>
    <origin xyz="0.0 0.0 0.4" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.2" effort="200" velocity="0.3"/>
  </joint>
  <link name="poker">
    <inertial><origin xyz="0.0 0.0 0.05" rpy="0 0 0"/><mass value="0.6"/>
      <inertia ixx="0.0007" ixy="0" ixz="0" iyy="0.0007" iyz="0" izz="0.0002"/></inertial>
  </link>
  <joint name="sensor_fixed" type="fixed">
    <parent link="poker"/><child link="sensor"/>
    <origin xyz="0.01 0.0 0.1" rpy="0 -0.7 0.2"/>
  </joint>
  <link name="sensor"/>
</robot>
