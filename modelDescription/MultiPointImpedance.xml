<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="MultiPointImpedance"
  guid="{b21c589e-7ff7-b747-7151-d82bdf4753b3}"
  description="Multi-point impedance control (Tsuji et al.) of the 3-joint arm &apos;planar3&apos;: end-effector impedance in polar coordinates, 1 virtual point(s)"
  author="tandem contributors"
  version="0.1.0"
  license="Apache-2.0"
  generationTool="tandem 0.1.0 (Rust FMI 2.0 layer)"
  generationDateAndTime="2026-12-22T14:39:28Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="MultiPointImpedance"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Instantiation, initialization, parameter changes, FMU state handling and model events"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Calls that return fmi2Discard"/>
    <Category name="logStatusError" description="Calls that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (always logged)"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="3.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="0" description="measured angle of joint joint1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="1.170471408746546"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="measured angle of joint joint2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-1.3422493741328319"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="measured angle of joint joint3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.17177796538628587"/>
    </ScalarVariable>
    <ScalarVariable name="dq[1]" valueReference="3" description="measured velocity of joint joint1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="4" description="measured velocity of joint joint2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="5" description="measured velocity of joint joint3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq[1]" valueReference="6" description="measured acceleration (read only when acceleration_source = 1, input; e.g. the plant&apos;s last q̈) of joint joint1" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq[2]" valueReference="7" description="measured acceleration (read only when acceleration_source = 1, input; e.g. the plant&apos;s last q̈) of joint joint2" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq[3]" valueReference="8" description="measured acceleration (read only when acceleration_source = 1, input; e.g. the plant&apos;s last q̈) of joint joint3" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.force[1]" valueReference="9" description="force at the end-effector point, world axes. Convention: the external force F_e the environment applies to the robot (eq. 2); ee.sensor.negate = true flips it to the force the robot applies to the environment [1]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.force[2]" valueReference="10" description="force at the end-effector point, world axes. Convention: the external force F_e the environment applies to the robot (eq. 2); ee.sensor.negate = true flips it to the force the robot applies to the environment [2]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.force[3]" valueReference="11" description="force at the end-effector point, world axes. Convention: the external force F_e the environment applies to the robot (eq. 2); ee.sensor.negate = true flips it to the force the robot applies to the environment [3]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.moment[1]" valueReference="12" description="moment on the end-effector frame, world axes (part of F_e in the pose task; with other tasks its effect on the end effector is cancelled in multi-point mode, eq. 13). Convention: the external moment the environment applies to the robot; ee.sensor.negate = true flips it to the moment the robot applies to the environment [1]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.moment[2]" valueReference="13" description="moment on the end-effector frame, world axes (part of F_e in the pose task; with other tasks its effect on the end effector is cancelled in multi-point mode, eq. 13). Convention: the external moment the environment applies to the robot; ee.sensor.negate = true flips it to the moment the robot applies to the environment [2]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.moment[3]" valueReference="14" description="moment on the end-effector frame, world axes (part of F_e in the pose task; with other tasks its effect on the end effector is cancelled in multi-point mode, eq. 13). Convention: the external moment the environment applies to the robot; ee.sensor.negate = true flips it to the moment the robot applies to the environment [3]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint_torque[1]" valueReference="15" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1 of joint joint1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint_torque[2]" valueReference="16" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1 of joint joint2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint_torque[3]" valueReference="17" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1 of joint joint3" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x_d[1]" valueReference="18" description="desired end-effector coordinate X_d, φ (angle about the centre) (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x_d[2]" valueReference="19" description="desired end-effector coordinate X_d, r (distance from the centre) (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx_d[1]" valueReference="20" description="desired end-effector rate Ẋ_d, φ (angle about the centre) (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx_d[2]" valueReference="21" description="desired end-effector rate Ẋ_d, r (distance from the centre) (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.ddx_d[1]" valueReference="22" description="desired end-effector acceleration Ẍ_d, φ (angle about the centre) (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.ddx_d[2]" valueReference="23" description="desired end-effector acceleration Ẍ_d, r (distance from the centre) (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.force[1]" valueReference="24" description="force at virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0]), world axes (eqs. 12-13). Convention: the external force the environment applies to the robot; vp.joint3.sensor.negate = true flips it to the force the robot applies to the environment [1]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.force[2]" valueReference="25" description="force at virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0]), world axes (eqs. 12-13). Convention: the external force the environment applies to the robot; vp.joint3.sensor.negate = true flips it to the force the robot applies to the environment [2]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.force[3]" valueReference="26" description="force at virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0]), world axes (eqs. 12-13). Convention: the external force the environment applies to the robot; vp.joint3.sensor.negate = true flips it to the force the robot applies to the environment [3]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.x_d[1]" valueReference="27" description="desired position X_v^d along (1.0000, 0.0000, 0.0000), virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0]) (read when vp_trajectory = 1, inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.x_d[2]" valueReference="28" description="desired position X_v^d along (0.0000, 1.0000, 0.0000), virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0]) (read when vp_trajectory = 1, inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.dx_d[1]" valueReference="29" description="desired velocity along (1.0000, 0.0000, 0.0000), virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0]) (read when vp_trajectory = 1, inputs)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.dx_d[2]" valueReference="30" description="desired velocity along (0.0000, 1.0000, 0.0000), virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0]) (read when vp_trajectory = 1, inputs)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.ddx_d[1]" valueReference="31" description="desired acceleration along (1.0000, 0.0000, 0.0000), virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0]) (read when vp_trajectory = 1, inputs)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.ddx_d[2]" valueReference="32" description="desired acceleration along (0.0000, 1.0000, 0.0000), virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0]) (read when vp_trajectory = 1, inputs)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.x[1]" valueReference="33" description="world coordinate X_v along (1.0000, 0.0000, 0.0000), virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0])" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.x[2]" valueReference="34" description="world coordinate X_v along (0.0000, 1.0000, 0.0000), virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0])" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.dx[1]" valueReference="35" description="deviation dX_v = X_v − X_v^d along (1.0000, 0.0000, 0.0000), virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0])" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.dx[2]" valueReference="36" description="deviation dX_v = X_v − X_v^d along (0.0000, 1.0000, 0.0000), virtual point &apos;joint3&apos; (frame link3, offset [0.0, 0.0, 0.0])" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.inertia[1,1]" valueReference="37" description="target inertia M_v of virtual point &apos;joint3&apos; (eq. 14), row along (1.0000, 0.0000, 0.0000), column along (1.0000, 0.0000, 0.0000) (kg); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.inertia[1,2]" valueReference="38" description="target inertia M_v of virtual point &apos;joint3&apos; (eq. 14), row along (1.0000, 0.0000, 0.0000), column along (0.0000, 1.0000, 0.0000) (kg); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.inertia[2,1]" valueReference="39" description="target inertia M_v of virtual point &apos;joint3&apos; (eq. 14), row along (0.0000, 1.0000, 0.0000), column along (1.0000, 0.0000, 0.0000) (kg); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.inertia[2,2]" valueReference="40" description="target inertia M_v of virtual point &apos;joint3&apos; (eq. 14), row along (0.0000, 1.0000, 0.0000), column along (0.0000, 1.0000, 0.0000) (kg); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.damping[1,1]" valueReference="41" description="target damping B_v of virtual point &apos;joint3&apos; (eq. 14), row along (1.0000, 0.0000, 0.0000), column along (1.0000, 0.0000, 0.0000) (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.damping[1,2]" valueReference="42" description="target damping B_v of virtual point &apos;joint3&apos; (eq. 14), row along (1.0000, 0.0000, 0.0000), column along (0.0000, 1.0000, 0.0000) (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.damping[2,1]" valueReference="43" description="target damping B_v of virtual point &apos;joint3&apos; (eq. 14), row along (0.0000, 1.0000, 0.0000), column along (1.0000, 0.0000, 0.0000) (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.damping[2,2]" valueReference="44" description="target damping B_v of virtual point &apos;joint3&apos; (eq. 14), row along (0.0000, 1.0000, 0.0000), column along (0.0000, 1.0000, 0.0000) (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.stiffness[1,1]" valueReference="45" description="target stiffness K_v of virtual point &apos;joint3&apos; (eq. 14), row along (1.0000, 0.0000, 0.0000), column along (1.0000, 0.0000, 0.0000) (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.stiffness[1,2]" valueReference="46" description="target stiffness K_v of virtual point &apos;joint3&apos; (eq. 14), row along (1.0000, 0.0000, 0.0000), column along (0.0000, 1.0000, 0.0000) (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.stiffness[2,1]" valueReference="47" description="target stiffness K_v of virtual point &apos;joint3&apos; (eq. 14), row along (0.0000, 1.0000, 0.0000), column along (1.0000, 0.0000, 0.0000) (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.stiffness[2,2]" valueReference="48" description="target stiffness K_v of virtual point &apos;joint3&apos; (eq. 14), row along (0.0000, 1.0000, 0.0000), column along (0.0000, 1.0000, 0.0000) (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="49" description="commanded torque τ (eq. 13; 0 before the first step) of joint joint1" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="50" description="commanded torque τ (eq. 13; 0 before the first step) of joint joint2" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="51" description="commanded torque τ (eq. 13; 0 before the first step) of joint joint3" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x[1]" valueReference="52" description="end-effector task coordinate X (φ unwrapped), φ (angle about the centre)" causality="output" variability="discrete" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x[2]" valueReference="53" description="end-effector task coordinate X (φ unwrapped), r (distance from the centre)" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx[1]" valueReference="54" description="end-effector deviation dX = X − X_d, φ (angle about the centre)" causality="output" variability="discrete" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx[2]" valueReference="55" description="end-effector deviation dX = X − X_d, r (distance from the centre)" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rank_class" valueReference="56" description="Theorem 1 class of J_c = [J_v; J]: 0 no sub-task, 1 redundant, 2 non-singular, 3 over-constrained, 4 singular" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="jc_rank" valueReference="57" description="numerical rank of the row-normalised J_c (active virtual rows and the task rows)" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="near_singular" valueReference="58" description="Λ is damped along at least one direction (end-effector impedance relaxed there)" causality="output" variability="discrete" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="singularity_measure" valueReference="59" description="smallest eigenvalue of M_e^½ J M⁻¹ Jᵀ M_e^½ (target over apparent inertia; 0 at a singularity)" causality="output" variability="discrete" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault" valueReference="60" description="active fault: 0 none, 1 non-finite input, 2 joint position out of range, 3 joint velocity out of range, 4 numerical failure, 5 input size, 6 input beyond its physical bound" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="61" description="some |τ_i| reached tau_max[i]" causality="output" variability="discrete" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[1]" valueReference="62" description="estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0) of joint joint1" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[2]" valueReference="63" description="estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0) of joint joint2" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[3]" valueReference="64" description="estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0) of joint joint3" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="subtask_scale" valueReference="65" description="factor s·w in [0, 1] on the sub-task torque τ_add: w fades it out as σ_min(J_c) falls below jc_sigma_threshold, s is the largest factor that keeps every |τ_i| within tau_max[i]" causality="output" variability="discrete" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="66" description="bits: 1 Λ damped near a singularity of J (near_singular), 2 some |τ_i| at tau_max[i], 4 sub-task torque scaled down or given up (subtask_scale &lt; 1) so that the end-effector impedance keeps its torque, 8 the end-effector impedance cannot be met within tau_max (sub-task given up and τ still clamped), 16 J_c approaching rank loss (σ_min below jc_sigma_threshold: the sub-task fades out), 32 fault active; bits 4, 8 and 16 are set on entry and cleared 50 clear periods after, each with one log line" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[1,1]" valueReference="67" description="target inertia M_e of the end effector (eq. 2), row φ (angle about the centre), column φ (angle about the centre) (kg.m2); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0135"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[1,2]" valueReference="68" description="target inertia M_e of the end effector (eq. 2), row φ (angle about the centre), column r (distance from the centre) (kg.m); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[2,1]" valueReference="69" description="target inertia M_e of the end effector (eq. 2), row r (distance from the centre), column φ (angle about the centre) (N.s2/rad); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[2,2]" valueReference="70" description="target inertia M_e of the end effector (eq. 2), row r (distance from the centre), column r (distance from the centre) (kg); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[1,1]" valueReference="71" description="target damping B_e of the end effector (eq. 2), row φ (angle about the centre), column φ (angle about the centre) (N.m.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[1,2]" valueReference="72" description="target damping B_e of the end effector (eq. 2), row φ (angle about the centre), column r (distance from the centre) (N.s); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[2,1]" valueReference="73" description="target damping B_e of the end effector (eq. 2), row r (distance from the centre), column φ (angle about the centre) (N.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[2,2]" valueReference="74" description="target damping B_e of the end effector (eq. 2), row r (distance from the centre), column r (distance from the centre) (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[1,1]" valueReference="75" description="target stiffness K_e of the end effector (eq. 2), row φ (angle about the centre), column φ (angle about the centre) (N.m/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="32.25"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[1,2]" valueReference="76" description="target stiffness K_e of the end effector (eq. 2), row φ (angle about the centre), column r (distance from the centre) (N); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[2,1]" valueReference="77" description="target stiffness K_e of the end effector (eq. 2), row r (distance from the centre), column φ (angle about the centre) (N/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[2,2]" valueReference="78" description="target stiffness K_e of the end effector (eq. 2), row r (distance from the centre), column r (distance from the centre) (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="79" description="0 conventional impedance control (τ_add = 0), 1 multi-point impedance control; fixed (to switch the sub-task off at run time, set the virtual impedances to zero: rank_class becomes 0)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee_trajectory" valueReference="80" description="desired end-effector trajectory: 0 the inputs ee.x_d, ee.dx_d, ee.ddx_d, 1 hold X(t0), 2 the paper&apos;s built-in circle (circle.*)" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="circle.radius" valueReference="81" description="built-in circle: r_d (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="circle.duration" valueReference="82" description="built-in circle: t_f, duration of the quintic (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="circle.start_angle" valueReference="83" description="built-in circle: φ₀" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="circle.start_time" valueReference="84" description="built-in circle: t₀, time the quintic starts" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.centre[1]" valueReference="85" description="centre c of the polar task coordinates (φ, r), world x and y [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="ee.centre[2]" valueReference="86" description="centre c of the polar task coordinates (φ, r), world x and y [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="vp_trajectory" valueReference="87" description="desired virtual-point trajectories: 0 hold X_v(t0) (the paper&apos;s choice), 1 the inputs vp.&lt;name&gt;.x_d, dx_d, ddx_d" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_source" valueReference="88" description="q̈ of eq. 16: 0 model (solves the algebraic loop, eq. 18 exact), 1 the ddq input, 2 filtered differentiation of dq (acceleration_cutoff)" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_cutoff" valueReference="89" description="cutoff of the acceleration filter (acceleration_source = 2), below 1/(2 control_period)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0.0" max="100000.0" start="250.0"/>
    </ScalarVariable>
    <ScalarVariable name="control_period" valueReference="90" description="control period Δt (≥ 1 µs): the law runs at t0 + k Δt" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="91" description="torque limit (&gt; 0) of joint joint1" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="92" description="torque limit (&gt; 0) of joint joint2" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="93" description="torque limit (&gt; 0) of joint joint3" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.hold_periods" valueReference="94" description="fault policy: control periods the last valid torque is held" causality="parameter" variability="fixed">
      <Integer min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="fault.ramp_periods" valueReference="95" description="fault policy: control periods of the ramp to the safe torque g(q) − D q̇" causality="parameter" variability="fixed">
      <Integer min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="fault.joint_damping" valueReference="96" description="fault policy: joint damping D of the safe torque (stable while D Δt / I &lt; 2)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="null_space_damping" valueReference="97" description="joint damping applied through the projector to null-space motion no virtual row covers (0 in the paper)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer.bandwidth" valueReference="98" description="bandwidth K_O of the disturbance observer whose estimate d̂ (output disturbance) is added to τ (eq. 8): a generalized-momentum observer on the model&apos;s M, C, g minus the measured forces, so it takes up link mass and inertia errors and friction; 0 = off" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="10000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="jc_sigma_threshold" valueReference="99" description="smallest singular value of the row-normalised J_c = [J_v; J] below which the sub-task torque fades out smoothly (w = x²(3 − 2x), x = σ_min / threshold; status bit 16); in [0, 1), 0 = no fade" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="jc_fade_damping" valueReference="100" description="joint damping D that replaces the faded sub-task near a rank loss of J_c: the sub-task sent is w τ_add − (1 − w) N D q̇ (≥ 0)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.sensing.source" valueReference="101" description="where F_e comes from: 0 the inputs ee.force and ee.moment, 1 the joint torque sensors (input joint_torque, through an external-torque observer and J_e^T&apos;s damped least-squares inverse; ee.force and ee.moment are then ignored, the vp forces still read)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensing.joint_torque_bandwidth" valueReference="102" description="bandwidth K_W of the external-torque observer of ee.sensing.source = 1" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="0.001" max="10000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensing.joint_torque_tare" valueReference="103" description="with ee.sensing.source = 1 the first 10/K_W are taken as contact-free: the link-model error is tared then" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="ee.sensor.negate" valueReference="104" description="flips the sign of ee.force and ee.moment: true reads them as the wrench the robot applies to the environment, false (default) as the external wrench the environment applies to the robot" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="vp.joint3.sensor.negate" valueReference="105" description="flips the sign of vp.joint3.force: true reads it as the force the robot applies to the environment, false (default) as the external force the environment applies to the robot" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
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
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
