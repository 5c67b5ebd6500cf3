<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="MultiArmImpedance"
  guid="{56d50260-64a7-cf4b-846d-b802becc47a7}"
  description="Cooperative impedance control of 2 arms rigidly holding one object (Caccavale &amp; Villani): object impedance, internal-force impedance and an inverse-dynamics inner loop per arm"
  author="tandem contributors"
  version="0.1.0"
  license="Apache-2.0"
  generationTool="tandem 0.1.0 (Rust FMI 2.0 layer)"
  generationDateAndTime="2026-12-22T14:14:52Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="MultiArmImpedance"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="false"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instantiation, initialization, parameter changes, FMU state handling and model events"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (always logged)"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="8.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="arm1.q[1]" valueReference="0" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[2]" valueReference="1" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.5885166316724085"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[3]" valueReference="2" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[4]" valueReference="3" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-1.533061181517803"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[5]" valueReference="4" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[6]" valueReference="5" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-0.5507814863952746"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[7]" valueReference="6" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[1]" valueReference="7" description="measured velocity of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[2]" valueReference="8" description="measured velocity of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[3]" valueReference="9" description="measured velocity of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[4]" valueReference="10" description="measured velocity of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[5]" valueReference="11" description="measured velocity of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[6]" valueReference="12" description="measured velocity of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[7]" valueReference="13" description="measured velocity of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.force[1]" valueReference="14" description="wrist sensor force, sensor frame. Convention: the force the robot (flange) applies to the environment (object), as MultiArmPlant and MuJoCo report it; arm1.sensor.negate = true flips it to the external force the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [1]" causality="input" variability="continuous">
      <Real unit="N" start="-14.715"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.force[2]" valueReference="15" description="wrist sensor force, sensor frame. Convention: the force the robot (flange) applies to the environment (object), as MultiArmPlant and MuJoCo report it; arm1.sensor.negate = true flips it to the external force the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [2]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.force[3]" valueReference="16" description="wrist sensor force, sensor frame. Convention: the force the robot (flange) applies to the environment (object), as MultiArmPlant and MuJoCo report it; arm1.sensor.negate = true flips it to the external force the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [3]" causality="input" variability="continuous">
      <Real unit="N" start="-5.938474711975062e-13"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.torque[1]" valueReference="17" description="wrist sensor moment about the sensor origin, sensor frame. Convention: the moment the robot (flange) applies to the environment (object); arm1.sensor.negate = true flips it to the external moment the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [1]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.torque[2]" valueReference="18" description="wrist sensor moment about the sensor origin, sensor frame. Convention: the moment the robot (flange) applies to the environment (object); arm1.sensor.negate = true flips it to the external moment the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [2]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.torque[3]" valueReference="19" description="wrist sensor moment about the sensor origin, sensor frame. Convention: the moment the robot (flange) applies to the environment (object); arm1.sensor.negate = true flips it to the external moment the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [3]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[1]" valueReference="20" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[2]" valueReference="21" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[3]" valueReference="22" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_3" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[4]" valueReference="23" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_4" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[5]" valueReference="24" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_5" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[6]" valueReference="25" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_6" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[7]" valueReference="26" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_7" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position[1]" valueReference="27" description="control frame origin (flange) as measured, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position[2]" valueReference="28" description="control frame origin (flange) as measured, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position[3]" valueReference="29" description="control frame origin (flange) as measured, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.quaternion[1]" valueReference="30" description="control frame orientation as measured (w, x, y, z), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.quaternion[2]" valueReference="31" description="control frame orientation as measured (w, x, y, z), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.quaternion[3]" valueReference="32" description="control frame orientation as measured (w, x, y, z), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.quaternion[4]" valueReference="33" description="control frame orientation as measured (w, x, y, z), world [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.position[1]" valueReference="34" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.position[2]" valueReference="35" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.position[3]" valueReference="36" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.quaternion[1]" valueReference="37" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.quaternion[2]" valueReference="38" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.quaternion[3]" valueReference="39" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.quaternion[4]" valueReference="40" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.force[1]" valueReference="41" description="h_k: filtered, bias-corrected force at the end-effector point, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.force[2]" valueReference="42" description="h_k: filtered, bias-corrected force at the end-effector point, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.force[3]" valueReference="43" description="h_k: filtered, bias-corrected force at the end-effector point, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.torque[1]" valueReference="44" description="h_k: moment about the end-effector point, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.torque[2]" valueReference="45" description="h_k: moment about the end-effector point, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.torque[3]" valueReference="46" description="h_k: moment about the end-effector point, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.force[1]" valueReference="47" description="f_Ik: internal part of h_k (eq. 6), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.force[2]" valueReference="48" description="f_Ik: internal part of h_k (eq. 6), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.force[3]" valueReference="49" description="f_Ik: internal part of h_k (eq. 6), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.torque[1]" valueReference="50" description="mu_Ik: internal part of h_k (eq. 6), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.torque[2]" valueReference="51" description="mu_Ik: internal part of h_k (eq. 6), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.torque[3]" valueReference="52" description="mu_Ik: internal part of h_k (eq. 6), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.force_norm" valueReference="53" description="|f_Ik|" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.torque_norm" valueReference="54" description="|mu_Ik|" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position_error[1]" valueReference="55" description="p_kr - p_k, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position_error[2]" valueReference="56" description="p_kr - p_k, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position_error[3]" valueReference="57" description="p_kr - p_k, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.orientation_error[1]" valueReference="58" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.orientation_error[2]" valueReference="59" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.orientation_error[3]" valueReference="60" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.manipulability" valueReference="61" description="sqrt(det(J J^T)) of the control frame Jacobian" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sigma_min" valueReference="62" description="smallest singular value of the control frame Jacobian (estimate)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[1]" valueReference="63" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[2]" valueReference="64" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[3]" valueReference="65" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_3" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[4]" valueReference="66" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_4" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[5]" valueReference="67" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_5" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[6]" valueReference="68" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_6" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[7]" valueReference="69" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_7" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.near_singular" valueReference="70" description="sigma_min below singularity.sigma_threshold: damped least squares active" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm1.saturated" valueReference="71" description="a torque limit clipped the command at the last tick" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm1.rate_limited" valueReference="72" description="the torque-rate limit clipped the command at the last tick" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor_frozen" valueReference="73" description="the wrist wrench has been bit-identical for fault.frozen_periods ticks" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_xyz[1]" valueReference="74" description="base position in the world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="-0.85"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_xyz[2]" valueReference="75" description="base position in the world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_xyz[3]" valueReference="76" description="base position in the world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_rpy[1]" valueReference="77" description="base orientation in the world, roll-pitch-yaw (URDF convention) [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_rpy[2]" valueReference="78" description="base orientation in the world, roll-pitch-yaw (URDF convention) [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_rpy[3]" valueReference="79" description="base orientation in the world, roll-pitch-yaw (URDF convention) [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.grasp_rpy[1]" valueReference="80" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.grasp_rpy[2]" valueReference="81" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.grasp_rpy[3]" valueReference="82" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.stick[1]" valueReference="83" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.stick[2]" valueReference="84" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.stick[3]" valueReference="85" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.load_share" valueReference="86" description="share lambda_k of the object wrench this arm carries in W-dagger (eq. 5; shares are normalised, &gt; 0)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture_from_initial" valueReference="87" description="null-space rest posture = the joint angles at the first valid step (else the posture parameter)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[1]" valueReference="88" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_1" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[2]" valueReference="89" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_2" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[3]" valueReference="90" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_3" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[4]" valueReference="91" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_4" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[5]" valueReference="92" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_5" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[6]" valueReference="93" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_6" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[7]" valueReference="94" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_7" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.negate" valueReference="95" description="flips the sign of arm1.ft.force and arm1.ft.torque: true reads them as the external wrench the environment applies to the robot, false (default) as the wrench the robot applies to the environment" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[1]" valueReference="96" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[2]" valueReference="97" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[3]" valueReference="98" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[4]" valueReference="99" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[5]" valueReference="100" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="110.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[6]" valueReference="101" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[7]" valueReference="102" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[1]" valueReference="103" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[2]" valueReference="104" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[3]" valueReference="105" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[4]" valueReference="106" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[5]" valueReference="107" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[6]" valueReference="108" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[7]" valueReference="109" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[1]" valueReference="110" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[2]" valueReference="111" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[3]" valueReference="112" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[4]" valueReference="113" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[5]" valueReference="114" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[6]" valueReference="115" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[7]" valueReference="116" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_force[1]" valueReference="117" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_force[2]" valueReference="118" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_force[3]" valueReference="119" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_torque[1]" valueReference="120" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_torque[2]" valueReference="121" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_torque[3]" valueReference="122" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.cutoff_hz" valueReference="123" description="first-order low-pass cutoff of the wrist wrench (&lt;= 0: no filter) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="Hz" min="-100000.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[1]" valueReference="124" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[2]" valueReference="125" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.588516631672409"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[3]" valueReference="126" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[4]" valueReference="127" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-1.533061181517803"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[5]" valueReference="128" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[6]" valueReference="129" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-0.5507814863952751"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[7]" valueReference="130" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[1]" valueReference="131" description="measured velocity of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[2]" valueReference="132" description="measured velocity of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[3]" valueReference="133" description="measured velocity of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[4]" valueReference="134" description="measured velocity of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[5]" valueReference="135" description="measured velocity of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[6]" valueReference="136" description="measured velocity of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[7]" valueReference="137" description="measured velocity of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.force[1]" valueReference="138" description="wrist sensor force, sensor frame. Convention: the force the robot (flange) applies to the environment (object), as MultiArmPlant and MuJoCo report it; arm2.sensor.negate = true flips it to the external force the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [1]" causality="input" variability="continuous">
      <Real unit="N" start="-14.715"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.force[2]" valueReference="139" description="wrist sensor force, sensor frame. Convention: the force the robot (flange) applies to the environment (object), as MultiArmPlant and MuJoCo report it; arm2.sensor.negate = true flips it to the external force the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [2]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.force[3]" valueReference="140" description="wrist sensor force, sensor frame. Convention: the force the robot (flange) applies to the environment (object), as MultiArmPlant and MuJoCo report it; arm2.sensor.negate = true flips it to the external force the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [3]" causality="input" variability="continuous">
      <Real unit="N" start="-5.913969314264023e-13"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.torque[1]" valueReference="141" description="wrist sensor moment about the sensor origin, sensor frame. Convention: the moment the robot (flange) applies to the environment (object); arm2.sensor.negate = true flips it to the external moment the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [1]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.torque[2]" valueReference="142" description="wrist sensor moment about the sensor origin, sensor frame. Convention: the moment the robot (flange) applies to the environment (object); arm2.sensor.negate = true flips it to the external moment the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [2]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.torque[3]" valueReference="143" description="wrist sensor moment about the sensor origin, sensor frame. Convention: the moment the robot (flange) applies to the environment (object); arm2.sensor.negate = true flips it to the external moment the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [3]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[1]" valueReference="144" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[2]" valueReference="145" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[3]" valueReference="146" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_3" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[4]" valueReference="147" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_4" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[5]" valueReference="148" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_5" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[6]" valueReference="149" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_6" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[7]" valueReference="150" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_7" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position[1]" valueReference="151" description="control frame origin (flange) as measured, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position[2]" valueReference="152" description="control frame origin (flange) as measured, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position[3]" valueReference="153" description="control frame origin (flange) as measured, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.quaternion[1]" valueReference="154" description="control frame orientation as measured (w, x, y, z), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.quaternion[2]" valueReference="155" description="control frame orientation as measured (w, x, y, z), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.quaternion[3]" valueReference="156" description="control frame orientation as measured (w, x, y, z), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.quaternion[4]" valueReference="157" description="control frame orientation as measured (w, x, y, z), world [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.position[1]" valueReference="158" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.position[2]" valueReference="159" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.position[3]" valueReference="160" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.quaternion[1]" valueReference="161" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.quaternion[2]" valueReference="162" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.quaternion[3]" valueReference="163" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.quaternion[4]" valueReference="164" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.force[1]" valueReference="165" description="h_k: filtered, bias-corrected force at the end-effector point, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.force[2]" valueReference="166" description="h_k: filtered, bias-corrected force at the end-effector point, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.force[3]" valueReference="167" description="h_k: filtered, bias-corrected force at the end-effector point, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.torque[1]" valueReference="168" description="h_k: moment about the end-effector point, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.torque[2]" valueReference="169" description="h_k: moment about the end-effector point, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.torque[3]" valueReference="170" description="h_k: moment about the end-effector point, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.force[1]" valueReference="171" description="f_Ik: internal part of h_k (eq. 6), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.force[2]" valueReference="172" description="f_Ik: internal part of h_k (eq. 6), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.force[3]" valueReference="173" description="f_Ik: internal part of h_k (eq. 6), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.torque[1]" valueReference="174" description="mu_Ik: internal part of h_k (eq. 6), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.torque[2]" valueReference="175" description="mu_Ik: internal part of h_k (eq. 6), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.torque[3]" valueReference="176" description="mu_Ik: internal part of h_k (eq. 6), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.force_norm" valueReference="177" description="|f_Ik|" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.torque_norm" valueReference="178" description="|mu_Ik|" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position_error[1]" valueReference="179" description="p_kr - p_k, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position_error[2]" valueReference="180" description="p_kr - p_k, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position_error[3]" valueReference="181" description="p_kr - p_k, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.orientation_error[1]" valueReference="182" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.orientation_error[2]" valueReference="183" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.orientation_error[3]" valueReference="184" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.manipulability" valueReference="185" description="sqrt(det(J J^T)) of the control frame Jacobian" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sigma_min" valueReference="186" description="smallest singular value of the control frame Jacobian (estimate)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[1]" valueReference="187" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[2]" valueReference="188" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[3]" valueReference="189" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_3" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[4]" valueReference="190" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_4" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[5]" valueReference="191" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_5" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[6]" valueReference="192" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_6" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[7]" valueReference="193" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_7" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.near_singular" valueReference="194" description="sigma_min below singularity.sigma_threshold: damped least squares active" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm2.saturated" valueReference="195" description="a torque limit clipped the command at the last tick" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm2.rate_limited" valueReference="196" description="the torque-rate limit clipped the command at the last tick" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor_frozen" valueReference="197" description="the wrist wrench has been bit-identical for fault.frozen_periods ticks" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_xyz[1]" valueReference="198" description="base position in the world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_xyz[2]" valueReference="199" description="base position in the world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_xyz[3]" valueReference="200" description="base position in the world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_rpy[1]" valueReference="201" description="base orientation in the world, roll-pitch-yaw (URDF convention) [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_rpy[2]" valueReference="202" description="base orientation in the world, roll-pitch-yaw (URDF convention) [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_rpy[3]" valueReference="203" description="base orientation in the world, roll-pitch-yaw (URDF convention) [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.grasp_rpy[1]" valueReference="204" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.grasp_rpy[2]" valueReference="205" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.grasp_rpy[3]" valueReference="206" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.stick[1]" valueReference="207" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.stick[2]" valueReference="208" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.stick[3]" valueReference="209" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.load_share" valueReference="210" description="share lambda_k of the object wrench this arm carries in W-dagger (eq. 5; shares are normalised, &gt; 0)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture_from_initial" valueReference="211" description="null-space rest posture = the joint angles at the first valid step (else the posture parameter)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[1]" valueReference="212" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_1" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[2]" valueReference="213" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_2" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[3]" valueReference="214" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_3" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[4]" valueReference="215" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_4" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[5]" valueReference="216" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_5" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[6]" valueReference="217" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_6" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[7]" valueReference="218" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_7" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.negate" valueReference="219" description="flips the sign of arm2.ft.force and arm2.ft.torque: true reads them as the external wrench the environment applies to the robot, false (default) as the wrench the robot applies to the environment" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[1]" valueReference="220" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[2]" valueReference="221" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[3]" valueReference="222" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[4]" valueReference="223" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[5]" valueReference="224" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="110.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[6]" valueReference="225" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[7]" valueReference="226" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[1]" valueReference="227" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[2]" valueReference="228" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[3]" valueReference="229" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[4]" valueReference="230" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[5]" valueReference="231" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[6]" valueReference="232" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[7]" valueReference="233" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[1]" valueReference="234" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[2]" valueReference="235" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[3]" valueReference="236" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[4]" valueReference="237" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[5]" valueReference="238" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[6]" valueReference="239" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[7]" valueReference="240" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_force[1]" valueReference="241" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_force[2]" valueReference="242" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_force[3]" valueReference="243" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_torque[1]" valueReference="244" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_torque[2]" valueReference="245" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_torque[3]" valueReference="246" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.cutoff_hz" valueReference="247" description="first-order low-pass cutoff of the wrist wrench (&lt;= 0: no filter) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="Hz" min="-100000.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.position[1]" valueReference="248" description="desired object position p_ed, world (used unless trajectory.use_builtin); starts at the object&apos;s home position [1]" causality="input" variability="continuous">
      <Real unit="m" start="-5.551115123125783e-17"/>
    </ScalarVariable>
    <ScalarVariable name="desired.position[2]" valueReference="249" description="desired object position p_ed, world (used unless trajectory.use_builtin); starts at the object&apos;s home position [2]" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.position[3]" valueReference="250" description="desired object position p_ed, world (used unless trajectory.use_builtin); starts at the object&apos;s home position [3]" causality="input" variability="continuous">
      <Real unit="m" start="0.5000000000000762"/>
    </ScalarVariable>
    <ScalarVariable name="desired.quaternion[1]" valueReference="251" description="desired object orientation Q_ed (w, x, y, z), world; normalised by the controller, either sign (norm must be in [0.5, 2]); starts at the object&apos;s home orientation [1]" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.quaternion[2]" valueReference="252" description="desired object orientation Q_ed (w, x, y, z), world; normalised by the controller, either sign (norm must be in [0.5, 2]); starts at the object&apos;s home orientation [2]" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.quaternion[3]" valueReference="253" description="desired object orientation Q_ed (w, x, y, z), world; normalised by the controller, either sign (norm must be in [0.5, 2]); starts at the object&apos;s home orientation [3]" causality="input" variability="continuous">
      <Real unit="1" start="2.017830347256222e-14"/>
    </ScalarVariable>
    <ScalarVariable name="desired.quaternion[4]" valueReference="254" description="desired object orientation Q_ed (w, x, y, z), world; normalised by the controller, either sign (norm must be in [0.5, 2]); starts at the object&apos;s home orientation [4]" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.velocity[1]" valueReference="255" description="desired object linear velocity, world [1]" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.velocity[2]" valueReference="256" description="desired object linear velocity, world [2]" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.velocity[3]" valueReference="257" description="desired object linear velocity, world [3]" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.omega[1]" valueReference="258" description="desired object angular velocity, world [1]" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.omega[2]" valueReference="259" description="desired object angular velocity, world [2]" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.omega[3]" valueReference="260" description="desired object angular velocity, world [3]" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.acceleration[1]" valueReference="261" description="desired object linear acceleration, world [1]" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.acceleration[2]" valueReference="262" description="desired object linear acceleration, world [2]" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.acceleration[3]" valueReference="263" description="desired object linear acceleration, world [3]" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.angular_acceleration[1]" valueReference="264" description="desired object angular acceleration, world [1]" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.angular_acceleration[2]" valueReference="265" description="desired object angular acceleration, world [2]" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.angular_acceleration[3]" valueReference="266" description="desired object angular acceleration, world [3]" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.position[1]" valueReference="267" description="object origin from the arms&apos; kinematics (average over the arms of p_k + R_k s_k), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position[2]" valueReference="268" description="object origin from the arms&apos; kinematics (average over the arms of p_k + R_k s_k), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position[3]" valueReference="269" description="object origin from the arms&apos; kinematics (average over the arms of p_k + R_k s_k), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[1]" valueReference="270" description="object orientation from the arms&apos; kinematics (w, x, y, z), world, sign-continuous [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[2]" valueReference="271" description="object orientation from the arms&apos; kinematics (w, x, y, z), world, sign-continuous [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[3]" valueReference="272" description="object orientation from the arms&apos; kinematics (w, x, y, z), world, sign-continuous [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[4]" valueReference="273" description="object orientation from the arms&apos; kinematics (w, x, y, z), world, sign-continuous [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.velocity[1]" valueReference="274" description="object linear velocity from the arms&apos; kinematics, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.velocity[2]" valueReference="275" description="object linear velocity from the arms&apos; kinematics, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.velocity[3]" valueReference="276" description="object linear velocity from the arms&apos; kinematics, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.omega[1]" valueReference="277" description="object angular velocity from the arms&apos; kinematics, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.omega[2]" valueReference="278" description="object angular velocity from the arms&apos; kinematics, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.omega[3]" valueReference="279" description="object angular velocity from the arms&apos; kinematics, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.position[1]" valueReference="280" description="desired object position in use (input or built-in trajectory), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.position[2]" valueReference="281" description="desired object position in use (input or built-in trajectory), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.position[3]" valueReference="282" description="desired object position in use (input or built-in trajectory), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.quaternion[1]" valueReference="283" description="desired object orientation in use (w, x, y, z), world, sign-continuous [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.quaternion[2]" valueReference="284" description="desired object orientation in use (w, x, y, z), world, sign-continuous [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.quaternion[3]" valueReference="285" description="desired object orientation in use (w, x, y, z), world, sign-continuous [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.quaternion[4]" valueReference="286" description="desired object orientation in use (w, x, y, z), world, sign-continuous [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.position[1]" valueReference="287" description="object reference p_er after the object impedance (eq. 24; = desired without it), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.position[2]" valueReference="288" description="object reference p_er after the object impedance (eq. 24; = desired without it), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.position[3]" valueReference="289" description="object reference p_er after the object impedance (eq. 24; = desired without it), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.quaternion[1]" valueReference="290" description="object reference Q_er after the object impedance (w, x, y, z), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.quaternion[2]" valueReference="291" description="object reference Q_er after the object impedance (w, x, y, z), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.quaternion[3]" valueReference="292" description="object reference Q_er after the object impedance (w, x, y, z), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.quaternion[4]" valueReference="293" description="object reference Q_er after the object impedance (w, x, y, z), world [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.force[1]" valueReference="294" description="h_e = W h: force the arms apply to the object (eq. 4), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.force[2]" valueReference="295" description="h_e = W h: force the arms apply to the object (eq. 4), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.force[3]" valueReference="296" description="h_e = W h: force the arms apply to the object (eq. 4), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.torque[1]" valueReference="297" description="h_e = W h: moment the arms apply to the object about its origin, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.torque[2]" valueReference="298" description="h_e = W h: moment the arms apply to the object about its origin, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.torque[3]" valueReference="299" description="h_e = W h: moment the arms apply to the object about its origin, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position_error[1]" valueReference="300" description="p_ed - p_e (desired minus measured), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position_error[2]" valueReference="301" description="p_ed - p_e (desired minus measured), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position_error[3]" valueReference="302" description="p_ed - p_e (desired minus measured), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.orientation_error[1]" valueReference="303" description="R_e eps_{ed,e}, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.orientation_error[2]" valueReference="304" description="R_e eps_{ed,e}, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.orientation_error[3]" valueReference="305" description="R_e eps_{ed,e}, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.angle_error" valueReference="306" description="rotation angle between the desired and the measured object frames" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="307" description="status bits: 1 fault active, 2 non-finite joint state, 4 joint state out of range, 8 invalid wrench, 16 invalid trajectory, 32 near singular, 64 torque saturated, 128 rate limited, 256 sensor frozen, 512 numerical failure, 1024 recovering, 2048 bad input shape, 4096 an impedance displacement at impedance_limits, 8192 a numerical failure recurred on resuming: safe torque latched until reset" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="fault_phase" valueReference="308" description="fault policy phase: 0 normal, 1 hold the last torque, 2 ramp to the safe torque, 3 safe torque (gravity compensation and damping), 4 recovering" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="309" description="0 positional (eq. 12), 1 object impedance (eqs. 20-25), 2 internal-force impedance (eqs. 26-28), 3 both" causality="parameter" variability="fixed">
      <Integer min="0" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="control_period" valueReference="310" description="control period h: the control law runs at t0 + k h" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="311" description="gravity acceleration in the world [1]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="312" description="gravity acceleration in the world [2]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="313" description="gravity acceleration in the world [3]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.use_builtin" valueReference="314" description="follow the built-in quintic waypoint trajectory instead of the desired.* inputs (tunable)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start_time" valueReference="315" description="time at which the first waypoint segment starts" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start_measured" valueReference="316" description="start at the object pose the arms&apos; kinematics give at the first control step (else trajectory.start.xyz/rpy)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.xyz[1]" valueReference="317" description="start position of the trajectory, world (unless start_measured) [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.xyz[2]" valueReference="318" description="start position of the trajectory, world (unless start_measured) [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.xyz[3]" valueReference="319" description="start position of the trajectory, world (unless start_measured) [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.rpy[1]" valueReference="320" description="start orientation of the trajectory, roll-pitch-yaw, world (unless start_measured) [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.rpy[2]" valueReference="321" description="start orientation of the trajectory, roll-pitch-yaw, world (unless start_measured) [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.rpy[3]" valueReference="322" description="start orientation of the trajectory, roll-pitch-yaw, world (unless start_measured) [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.relative" valueReference="323" description="waypoints are offsets from the start pose (position added, rotation applied in the world frame)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.xyz[1]" valueReference="324" description="goal position of segment 1 (offset from the start if relative), world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.xyz[2]" valueReference="325" description="goal position of segment 1 (offset from the start if relative), world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="-0.05"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.xyz[3]" valueReference="326" description="goal position of segment 1 (offset from the start if relative), world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.rpy[1]" valueReference="327" description="goal orientation of segment 1 (rotation of the start if relative), roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.rpy[2]" valueReference="328" description="goal orientation of segment 1 (rotation of the start if relative), roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.rpy[3]" valueReference="329" description="goal orientation of segment 1 (rotation of the start if relative), roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.duration" valueReference="330" description="duration of quintic segment 1 (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.xyz[1]" valueReference="331" description="goal position of segment 2 (offset from the start if relative), world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.xyz[2]" valueReference="332" description="goal position of segment 2 (offset from the start if relative), world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.xyz[3]" valueReference="333" description="goal position of segment 2 (offset from the start if relative), world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.rpy[1]" valueReference="334" description="goal orientation of segment 2 (rotation of the start if relative), roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.rpy[2]" valueReference="335" description="goal orientation of segment 2 (rotation of the start if relative), roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.rpy[3]" valueReference="336" description="goal orientation of segment 2 (rotation of the start if relative), roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.duration" valueReference="337" description="duration of quintic segment 2 (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.xyz[1]" valueReference="338" description="goal position of segment 3 (offset from the start if relative), world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.xyz[2]" valueReference="339" description="goal position of segment 3 (offset from the start if relative), world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.xyz[3]" valueReference="340" description="goal position of segment 3 (offset from the start if relative), world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.rpy[1]" valueReference="341" description="goal orientation of segment 3 (rotation of the start if relative), roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.rpy[2]" valueReference="342" description="goal orientation of segment 3 (rotation of the start if relative), roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.rpy[3]" valueReference="343" description="goal orientation of segment 3 (rotation of the start if relative), roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.duration" valueReference="344" description="duration of quintic segment 3 (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.xyz[1]" valueReference="345" description="goal position of segment 4 (offset from the start if relative), world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.xyz[2]" valueReference="346" description="goal position of segment 4 (offset from the start if relative), world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.xyz[3]" valueReference="347" description="goal position of segment 4 (offset from the start if relative), world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.rpy[1]" valueReference="348" description="goal orientation of segment 4 (rotation of the start if relative), roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.rpy[2]" valueReference="349" description="goal orientation of segment 4 (rotation of the start if relative), roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.rpy[3]" valueReference="350" description="goal orientation of segment 4 (rotation of the start if relative), roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.duration" valueReference="351" description="duration of quintic segment 4 (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.hold_periods" valueReference="352" description="invalid inputs: periods the last torque is held" causality="parameter" variability="fixed">
      <Integer min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="fault.ramp_time" valueReference="353" description="duration of the ramp to the safe torque and of the blend back on recovery (&gt;= 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fault.recovery_periods" valueReference="354" description="consecutive valid periods before control resumes (&gt;= 1)" causality="parameter" variability="fixed">
      <Integer min="0" max="1000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="fault.safe_damping" valueReference="355" description="joint damping of the safe torque (&gt;= 0)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.position_margin" valueReference="356" description="a joint angle this far outside its limits is absurd (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fault.velocity_factor" valueReference="357" description="a joint speed above this multiple of the URDF limit is absurd (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.max_force" valueReference="358" description="a measured force above this norm is absurd (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.max_moment" valueReference="359" description="a measured moment above this norm is absurd (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.frozen_periods" valueReference="360" description="bit-identical wrench readings before a sensor counts as frozen (0: off)" causality="parameter" variability="fixed">
      <Integer min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="object.mass" valueReference="361" description="object mass m_e (&gt; 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[1,1]" valueReference="362" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.01125"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[1,2]" valueReference="363" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[1,3]" valueReference="364" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[2,1]" valueReference="365" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[2,2]" valueReference="366" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.028125"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[2,3]" valueReference="367" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[3,1]" valueReference="368" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[3,2]" valueReference="369" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[3,3]" valueReference="370" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.028125"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[1,1]" valueReference="371" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="900.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[1,2]" valueReference="372" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[1,3]" valueReference="373" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[2,1]" valueReference="374" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[2,2]" valueReference="375" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="900.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[2,3]" valueReference="376" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[3,1]" valueReference="377" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[3,2]" valueReference="378" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[3,3]" valueReference="379" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="900.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[1,1]" valueReference="380" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[1,2]" valueReference="381" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[1,3]" valueReference="382" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[2,1]" valueReference="383" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[2,2]" valueReference="384" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[2,3]" valueReference="385" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[3,1]" valueReference="386" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[3,2]" valueReference="387" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[3,3]" valueReference="388" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[1,1]" valueReference="389" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="1800.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[1,2]" valueReference="390" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[1,3]" valueReference="391" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[2,1]" valueReference="392" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[2,2]" valueReference="393" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="1800.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[2,3]" valueReference="394" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[3,1]" valueReference="395" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[3,2]" valueReference="396" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[3,3]" valueReference="397" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="1800.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[1,1]" valueReference="398" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[1,2]" valueReference="399" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[1,3]" valueReference="400" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[2,1]" valueReference="401" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[2,2]" valueReference="402" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[2,3]" valueReference="403" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[3,1]" valueReference="404" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[3,2]" valueReference="405" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[3,3]" valueReference="406" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.sigma_threshold" valueReference="407" description="smallest singular value of J below which damped least squares starts (&gt; 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.max_damping" valueReference="408" description="damped-least-squares lambda^2 at sigma_min = 0, units of J M^-1 J^T (&gt; 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.alpha_p" valueReference="409" description="impedance mass alpha_p m_e (eq. 22); alpha_p &gt; 1 - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.alpha_eps" valueReference="410" description="impedance inertia alpha_eps J_e (eq. 23); alpha_eps &gt; 1 - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[1,1]" valueReference="411" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[1,2]" valueReference="412" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[1,3]" valueReference="413" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[2,1]" valueReference="414" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[2,2]" valueReference="415" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[2,3]" valueReference="416" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[3,1]" valueReference="417" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[3,2]" valueReference="418" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[3,3]" valueReference="419" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.principal[1]" valueReference="420" description="object impedance stiffness K_pe (eq. 22): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.principal[2]" valueReference="421" description="object impedance stiffness K_pe (eq. 22): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.principal[3]" valueReference="422" description="object impedance stiffness K_pe (eq. 22): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[1,1]" valueReference="423" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[1,2]" valueReference="424" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[1,3]" valueReference="425" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[2,1]" valueReference="426" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[2,2]" valueReference="427" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[2,3]" valueReference="428" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[3,1]" valueReference="429" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[3,2]" valueReference="430" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[3,3]" valueReference="431" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[1,1]" valueReference="432" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="7.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[1,2]" valueReference="433" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[1,3]" valueReference="434" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[2,1]" valueReference="435" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[2,2]" valueReference="436" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="7.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[2,3]" valueReference="437" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[3,1]" valueReference="438" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[3,2]" valueReference="439" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[3,3]" valueReference="440" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="7.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.principal[1]" valueReference="441" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.principal[2]" valueReference="442" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.principal[3]" valueReference="443" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[1,1]" valueReference="444" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[1,2]" valueReference="445" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[1,3]" valueReference="446" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[2,1]" valueReference="447" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[2,2]" valueReference="448" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[2,3]" valueReference="449" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[3,1]" valueReference="450" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[3,2]" valueReference="451" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[3,3]" valueReference="452" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[1,1]" valueReference="453" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[1,2]" valueReference="454" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[1,3]" valueReference="455" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[2,1]" valueReference="456" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[2,2]" valueReference="457" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[2,3]" valueReference="458" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[3,1]" valueReference="459" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[3,2]" valueReference="460" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[3,3]" valueReference="461" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[1,1]" valueReference="462" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[1,2]" valueReference="463" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[1,3]" valueReference="464" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[2,1]" valueReference="465" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[2,2]" valueReference="466" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[2,3]" valueReference="467" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[3,1]" valueReference="468" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[3,2]" valueReference="469" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[3,3]" valueReference="470" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.principal[1]" valueReference="471" description="internal impedance stiffness K_pI (eq. 26): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.principal[2]" valueReference="472" description="internal impedance stiffness K_pI (eq. 26): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.principal[3]" valueReference="473" description="internal impedance stiffness K_pI (eq. 26): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[1,1]" valueReference="474" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[1,2]" valueReference="475" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[1,3]" valueReference="476" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[2,1]" valueReference="477" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[2,2]" valueReference="478" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[2,3]" valueReference="479" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[3,1]" valueReference="480" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[3,2]" valueReference="481" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[3,3]" valueReference="482" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[1,1]" valueReference="483" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[1,2]" valueReference="484" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[1,3]" valueReference="485" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[2,1]" valueReference="486" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[2,2]" valueReference="487" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[2,3]" valueReference="488" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[3,1]" valueReference="489" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[3,2]" valueReference="490" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[3,3]" valueReference="491" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[1,1]" valueReference="492" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[1,2]" valueReference="493" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[1,3]" valueReference="494" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[2,1]" valueReference="495" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[2,2]" valueReference="496" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[2,3]" valueReference="497" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[3,1]" valueReference="498" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[3,2]" valueReference="499" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[3,3]" valueReference="500" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.principal[1]" valueReference="501" description="internal impedance rotational stiffness K_epsI (eq. 27): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.principal[2]" valueReference="502" description="internal impedance rotational stiffness K_epsI (eq. 27): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.principal[3]" valueReference="503" description="internal impedance rotational stiffness K_epsI (eq. 27): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[1,1]" valueReference="504" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[1,2]" valueReference="505" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[1,3]" valueReference="506" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[2,1]" valueReference="507" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[2,2]" valueReference="508" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[2,3]" valueReference="509" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[3,1]" valueReference="510" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[3,2]" valueReference="511" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[3,3]" valueReference="512" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="limits.torque_rate" valueReference="513" description="torque-rate limit per joint (&gt; 0; inf = off) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="N.m/s" min="-1000000000.0" max="1000000000.0" start="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="limits.parameter_time_constant" valueReference="514" description="time constant of the first-order filter through which the gains and impedances (inner loop, object and internal impedance, null-space stiffness and damping) move to a value set while stepping, so that the torque does not jump; limits, switches, bias and posture take effect at once; 0 = immediate - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="s" min="0.0" max="60.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="observer.bandwidth" valueReference="515" description="bandwidth K_O of the disturbance observer that estimates eq. 8&apos;s d-hat (model error and joint friction; the measured wrench is excluded); 0 = off - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="1000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance_limits.position" valueReference="516" description="largest |delta p| of the object and internal impedances&apos; displacement from the desired frame (&gt; 0, inf = no bound; status bit 4096 when it acts) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" max="1000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="impedance_limits.velocity" valueReference="517" description="largest |d/dt delta p| of the object and internal impedances&apos; displacement from the desired frame (&gt; 0, inf = no bound; status bit 4096 when it acts) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="m/s" min="0.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="impedance_limits.angle" valueReference="518" description="largest rotation angle of the object and internal impedances&apos; displacement from the desired frame (&gt; 0, inf = no bound; status bit 4096 when it acts) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1000.0" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="impedance_limits.angular_velocity" valueReference="519" description="largest |delta omega| of the object and internal impedances&apos; displacement from the desired frame (&gt; 0, inf = no bound; status bit 4096 when it acts) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensing.wrench_compensation" valueReference="520" description="add J^T h (the measured wrench) in eq. 8 - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="sensing.internal_compensation" valueReference="521" description="part of h_k compensated in eq. 8: 0 always the whole wrench, 1 never the internal part h_Ik (only h_Mk = h_k - h_Ik), 2 the whole wrench only with the internal-force impedance (modes 2, 3); compensating h_Ik without the internal impedance leaves the internal force unbounded" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
