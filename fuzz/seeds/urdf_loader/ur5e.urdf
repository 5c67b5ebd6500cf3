<?xml version="1.0"?>
<!-- Universal Robots UR5e, tandem's own model.
     Figures: MuJoCo Menagerie's universal_robots_ur5e (BSD-3-Clause; itself derived from
     ROS-Industrial's ur_e_description), as kept in ../shared/robots/ur5e_mjcf_reference.xml of the
     development tree (copy: tests/python/reference/): link placements and
     orientations (MJCF body pos/quat), joint axes, masses, centres of mass, principal inertias and
     their orientation (diaginertia with the inertial quat), joint ranges. Effort limits are UR's
     maximum joint torques (150 N m on the size-3 joints, 28 N m on the size-1 wrist joints), the
     velocity limit 3.14 rad/s the data-sheet 180 deg/s. Every frame below is the MJCF body of the
     same name; quats (w, x, y, z) are written as rpy: (1 0 1 0) = (0, pi/2, 0), (1 0 0 1) = (0, 0, pi/2).
     The link lengths are Menagerie's (from ur_e_description: 0.163, 0.138, 0.131, 0.425, 0.392,
     0.127, 0.1 m; the offsets along y sum to d4 = 0.134 m), within 1 mm of UR's calibrated DH
     figures (d1 0.1625, a2 0.425, a3 0.3922, d4 0.1333, d5 0.0997 m); the ranges are the MJCF's
     (+-6.28319 rad, the elbow +-3.1415 rad), within 0.1 mrad of UR's +-2 pi and +-pi.
     base_link, the root, is the mounting frame (MuJoCo's world); link "base" (4 kg, welded to it)
     carries no joint-space inertia.
     Differences from the Menagerie model, on purpose:
     - no joint armature, damping or friction: Menagerie's armature (0.1 kg m2) and damping (200 and
       15 N m s/rad) belong to its position servos, and tandem's loader reads no <dynamics>
       (a rigid-body model has none; a plant may add them);
     - the flange tool0 is 0.0996 m along wrist_3_link's +y (UR's DH d6), z axis along that +y;
       Menagerie's attachment_site (not in the reference copy) has the same orientation
       (quat -1 1 0 0) but sits at 0.1 m.
     Total mass 20.9949 kg (UR's data sheet: 20.6 kg).
     The mesh references, <transmission> and <ros2_control> blocks are what a ROS user's URDF has;
     tandem ignores them (mesh names are never opened; visual origins not checked against
     ur_description's meshes). Checked against MuJoCo on the MJCF and against Pinocchio on this
     file by tests/python/test_dynamics_crosscheck.py. -->
<robot name="ur5e">
  <link name="base_link"/>
  <joint name="base_link-base_fixed_joint" type="fixed">
    <parent link="base_link"/><child link="base"/>
    <origin xyz="0 0 0" rpy="0 0 1.5707963267948966"/>
  </joint>
  <link name="base">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="4.0"/>
      <inertia ixx="0.00443333156" ixy="0" ixz="0" iyy="0.00443333156" iyz="0" izz="0.0072"/></inertial>
    <visual><geometry><mesh filename="package://ur_description/meshes/ur5e/visual/base.dae"/></geometry></visual>
  </link>

  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.163" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="150" velocity="3.14"/>
  </joint>
  <link name="shoulder_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="3.7"/>
      <inertia ixx="0.0102675" ixy="0" ixz="0" iyy="0.0102675" iyz="0" izz="0.00666"/></inertial>
    <visual><geometry><mesh filename="package://ur_description/meshes/ur5e/visual/shoulder.dae"/></geometry></visual>
  </link>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0.138 0" rpy="0 1.5707963267948966 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.28319" upper="6.28319" effort="150" velocity="3.14"/>
  </joint>
  <link name="upper_arm_link">
    <inertial><origin xyz="0 0 0.2125" rpy="0 0 0"/><mass value="8.393"/>
      <inertia ixx="0.133886" ixy="0" ixz="0" iyy="0.133886" iyz="0" izz="0.0151074"/></inertial>
    <visual><geometry><mesh filename="package://ur_description/meshes/ur5e/visual/upperarm.dae"/></geometry></visual>
  </link>

  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 -0.131 0.425" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.1415" upper="3.1415" effort="150" velocity="3.14"/>
  </joint>
  <link name="forearm_link">
    <inertial><origin xyz="0 0 0.196" rpy="0 0 0"/><mass value="2.275"/>
      <inertia ixx="0.0311796" ixy="0" ixz="0" iyy="0.0311796" iyz="0" izz="0.004095"/></inertial>
    <visual><geometry><mesh filename="package://ur_description/meshes/ur5e/visual/forearm.dae"/></geometry></visual>
  </link>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="0 0 0.392" rpy="0 1.5707963267948966 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.28319" upper="6.28319" effort="28" velocity="3.14"/>
  </joint>
  <link name="wrist_1_link">
    <inertial><origin xyz="0 0.127 0" rpy="0 0 0"/><mass value="1.219"/>
      <inertia ixx="0.0025599" ixy="0" ixz="0" iyy="0.0025599" iyz="0" izz="0.0021942"/></inertial>
    <visual><geometry><mesh filename="package://ur_description/meshes/ur5e/visual/wrist1.dae"/></geometry></visual>
  </link>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 0.127 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-6.28319" upper="6.28319" effort="28" velocity="3.14"/>
  </joint>
  <link name="wrist_2_link">
    <inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="1.219"/>
      <inertia ixx="0.0025599" ixy="0" ixz="0" iyy="0.0025599" iyz="0" izz="0.0021942"/></inertial>
    <visual><geometry><mesh filename="package://ur_description/meshes/ur5e/visual/wrist2.dae"/></geometry></visual>
  </link>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-6.28319" upper="6.28319" effort="28" velocity="3.14"/>
  </joint>
  <link name="wrist_3_link">
    <!-- MJCF inertial quat (1 0 0 1): principal axes turned pi/2 about z -->
    <inertial><origin xyz="0 0.0771683 0" rpy="0 0 1.5707963267948966"/><mass value="0.1889"/>
      <inertia ixx="0.000132134" ixy="0" ixz="0" iyy="9.90863e-05" iyz="0" izz="9.90863e-05"/></inertial>
    <visual><geometry><mesh filename="package://ur_description/meshes/ur5e/visual/wrist3.dae"/></geometry></visual>
  </link>

  <joint name="wrist_3_link-tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/><child link="tool0"/>
    <origin xyz="0 0.0996 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <link name="tool0"/>

  <!-- ROS 1 transmissions (ros_control), one per joint -->
  <transmission name="shoulder_pan_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_pan_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="shoulder_pan_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="shoulder_lift_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="shoulder_lift_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="shoulder_lift_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="elbow_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="elbow_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="elbow_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wrist_1_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="wrist_1_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wrist_1_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wrist_2_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="wrist_2_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wrist_2_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>
  <transmission name="wrist_3_trans">
    <type>transmission_interface/SimpleTransmission</type>
    <joint name="wrist_3_joint"><hardwareInterface>hardware_interface/EffortJointInterface</hardwareInterface></joint>
    <actuator name="wrist_3_motor"><mechanicalReduction>1</mechanicalReduction></actuator>
  </transmission>

  <!-- ROS 2 control: torque command, joint state feedback (mock hardware) -->
  <ros2_control name="ur5e" type="system">
    <hardware><plugin>mock_components/GenericSystem</plugin></hardware>
    <joint name="shoulder_pan_joint">
      <command_interface name="effort"><param name="min">-150</param><param name="max">150</param></command_interface>
      <state_interface name="position"/><state_interface name="velocity"/><state_interface name="effort"/>
    </joint>
    <joint name="shoulder_lift_joint">
      <command_interface name="effort"><param name="min">-150</param><param name="max">150</param></command_interface>
      <state_interface name="position"/><state_interface name="velocity"/><state_interface name="effort"/>
    </joint>
    <joint name="elbow_joint">
      <command_interface name="effort"><param name="min">-150</param><param name="max">150</param></command_interface>
      <state_interface name="position"/><state_interface name="velocity"/><state_interface name="effort"/>
    </joint>
    <joint name="wrist_1_joint">
      <command_interface name="effort"><param name="min">-28</param><param name="max">28</param></command_interface>
      <state_interface name="position"/><state_interface name="velocity"/><state_interface name="effort"/>
    </joint>
    <joint name="wrist_2_joint">
      <command_interface name="effort"><param name="min">-28</param><param name="max">28</param></command_interface>
      <state_interface name="position"/><state_interface name="velocity"/><state_interface name="effort"/>
    </joint>
    <joint name="wrist_3_joint">
      <command_interface name="effort"><param name="min">-28</param><param name="max">28</param></command_interface>
      <state_interface name="position"/><state_interface name="velocity"/><state_interface name="effort"/>
    </joint>
  </ros2_control>
</robot>
