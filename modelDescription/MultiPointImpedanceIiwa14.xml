<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="MultiPointImpedanceIiwa14"
  guid="{3997bcd3-8215-521b-42f2-bcbf10b53aef}"
  description="Multi-point impedance control (Tsuji et al.) of the 7-joint arm &apos;iiwa14&apos;: end-effector impedance in pose coordinates, 1 virtual point(s)"
  author="tandem contributors"
  version="0.1.0"
  license="Apache-2.0"
  generationTool="tandem 0.1.0 (Rust FMI 2.0 layer)"
  generationDateAndTime="2026-12-22T14:39:28Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="MultiPointImpedanceIiwa14"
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
    <ScalarVariable name="q[1]" valueReference="0" description="measured angle of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="measured angle of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="measured angle of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="measured angle of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-1.2"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="measured angle of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="measured angle of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="q[7]" valueReference="6" description="measured angle of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[1]" valueReference="7" description="measured velocity of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[2]" valueReference="8" description="measured velocity of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[3]" valueReference="9" description="measured velocity of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[4]" valueReference="10" description="measured velocity of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[5]" valueReference="11" description="measured velocity of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[6]" valueReference="12" description="measured velocity of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq[7]" valueReference="13" description="measured velocity of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq[1]" valueReference="14" description="measured acceleration (read only when acceleration_source = 1, input; e.g. the plant&apos;s last q̈) of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq[2]" valueReference="15" description="measured acceleration (read only when acceleration_source = 1, input; e.g. the plant&apos;s last q̈) of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq[3]" valueReference="16" description="measured acceleration (read only when acceleration_source = 1, input; e.g. the plant&apos;s last q̈) of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq[4]" valueReference="17" description="measured acceleration (read only when acceleration_source = 1, input; e.g. the plant&apos;s last q̈) of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq[5]" valueReference="18" description="measured acceleration (read only when acceleration_source = 1, input; e.g. the plant&apos;s last q̈) of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq[6]" valueReference="19" description="measured acceleration (read only when acceleration_source = 1, input; e.g. the plant&apos;s last q̈) of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq[7]" valueReference="20" description="measured acceleration (read only when acceleration_source = 1, input; e.g. the plant&apos;s last q̈) of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.force[1]" valueReference="21" description="force at the end-effector point, world axes. Convention: the external force F_e the environment applies to the robot (eq. 2); ee.sensor.negate = true flips it to the force the robot applies to the environment [1]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.force[2]" valueReference="22" description="force at the end-effector point, world axes. Convention: the external force F_e the environment applies to the robot (eq. 2); ee.sensor.negate = true flips it to the force the robot applies to the environment [2]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.force[3]" valueReference="23" description="force at the end-effector point, world axes. Convention: the external force F_e the environment applies to the robot (eq. 2); ee.sensor.negate = true flips it to the force the robot applies to the environment [3]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.moment[1]" valueReference="24" description="moment on the end-effector frame, world axes (part of F_e in the pose task; with other tasks its effect on the end effector is cancelled in multi-point mode, eq. 13). Convention: the external moment the environment applies to the robot; ee.sensor.negate = true flips it to the moment the robot applies to the environment [1]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.moment[2]" valueReference="25" description="moment on the end-effector frame, world axes (part of F_e in the pose task; with other tasks its effect on the end effector is cancelled in multi-point mode, eq. 13). Convention: the external moment the environment applies to the robot; ee.sensor.negate = true flips it to the moment the robot applies to the environment [2]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.moment[3]" valueReference="26" description="moment on the end-effector frame, world axes (part of F_e in the pose task; with other tasks its effect on the end effector is cancelled in multi-point mode, eq. 13). Convention: the external moment the environment applies to the robot; ee.sensor.negate = true flips it to the moment the robot applies to the environment [3]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint_torque[1]" valueReference="27" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1 of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint_torque[2]" valueReference="28" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1 of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint_torque[3]" valueReference="29" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1 of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint_torque[4]" valueReference="30" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1 of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint_torque[5]" valueReference="31" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1 of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint_torque[6]" valueReference="32" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1 of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="joint_torque[7]" valueReference="33" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with ee.sensing.source = 1 of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x_d[1]" valueReference="34" description="desired end-effector coordinate X_d, position x (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x_d[2]" valueReference="35" description="desired end-effector coordinate X_d, position y (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x_d[3]" valueReference="36" description="desired end-effector coordinate X_d, position z (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x_d[4]" valueReference="37" description="desired end-effector coordinate X_d, rotation vector x (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x_d[5]" valueReference="38" description="desired end-effector coordinate X_d, rotation vector y (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x_d[6]" valueReference="39" description="desired end-effector coordinate X_d, rotation vector z (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx_d[1]" valueReference="40" description="desired end-effector rate Ẋ_d, position x (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx_d[2]" valueReference="41" description="desired end-effector rate Ẋ_d, position y (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx_d[3]" valueReference="42" description="desired end-effector rate Ẋ_d, position z (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx_d[4]" valueReference="43" description="desired end-effector rate Ẋ_d, rotation vector x (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx_d[5]" valueReference="44" description="desired end-effector rate Ẋ_d, rotation vector y (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx_d[6]" valueReference="45" description="desired end-effector rate Ẋ_d, rotation vector z (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.ddx_d[1]" valueReference="46" description="desired end-effector acceleration Ẍ_d, position x (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.ddx_d[2]" valueReference="47" description="desired end-effector acceleration Ẍ_d, position y (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.ddx_d[3]" valueReference="48" description="desired end-effector acceleration Ẍ_d, position z (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.ddx_d[4]" valueReference="49" description="desired end-effector acceleration Ẍ_d, rotation vector x (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.ddx_d[5]" valueReference="50" description="desired end-effector acceleration Ẍ_d, rotation vector y (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.ddx_d[6]" valueReference="51" description="desired end-effector acceleration Ẍ_d, rotation vector z (read when ee_trajectory = 0, inputs)" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.force[1]" valueReference="52" description="force at virtual point &apos;elbow&apos; (frame iiwa_link_4, offset [0.0, 0.0, 0.0]), world axes (eqs. 12-13). Convention: the external force the environment applies to the robot; vp.elbow.sensor.negate = true flips it to the force the robot applies to the environment [1]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.force[2]" valueReference="53" description="force at virtual point &apos;elbow&apos; (frame iiwa_link_4, offset [0.0, 0.0, 0.0]), world axes (eqs. 12-13). Convention: the external force the environment applies to the robot; vp.elbow.sensor.negate = true flips it to the force the robot applies to the environment [2]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.force[3]" valueReference="54" description="force at virtual point &apos;elbow&apos; (frame iiwa_link_4, offset [0.0, 0.0, 0.0]), world axes (eqs. 12-13). Convention: the external force the environment applies to the robot; vp.elbow.sensor.negate = true flips it to the force the robot applies to the environment [3]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.x_d[1]" valueReference="55" description="desired position X_v^d along (0.0000, 1.0000, 0.0000), virtual point &apos;elbow&apos; (frame iiwa_link_4, offset [0.0, 0.0, 0.0]) (read when vp_trajectory = 1, inputs)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.dx_d[1]" valueReference="56" description="desired velocity along (0.0000, 1.0000, 0.0000), virtual point &apos;elbow&apos; (frame iiwa_link_4, offset [0.0, 0.0, 0.0]) (read when vp_trajectory = 1, inputs)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.ddx_d[1]" valueReference="57" description="desired acceleration along (0.0000, 1.0000, 0.0000), virtual point &apos;elbow&apos; (frame iiwa_link_4, offset [0.0, 0.0, 0.0]) (read when vp_trajectory = 1, inputs)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.x[1]" valueReference="58" description="world coordinate X_v along (0.0000, 1.0000, 0.0000), virtual point &apos;elbow&apos; (frame iiwa_link_4, offset [0.0, 0.0, 0.0])" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.dx[1]" valueReference="59" description="deviation dX_v = X_v − X_v^d along (0.0000, 1.0000, 0.0000), virtual point &apos;elbow&apos; (frame iiwa_link_4, offset [0.0, 0.0, 0.0])" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.inertia[1,1]" valueReference="60" description="target inertia M_v of virtual point &apos;elbow&apos; (eq. 14), row along (0.0000, 1.0000, 0.0000), column along (0.0000, 1.0000, 0.0000) (kg); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.damping[1,1]" valueReference="61" description="target damping B_v of virtual point &apos;elbow&apos; (eq. 14), row along (0.0000, 1.0000, 0.0000), column along (0.0000, 1.0000, 0.0000) (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.stiffness[1,1]" valueReference="62" description="target stiffness K_v of virtual point &apos;elbow&apos; (eq. 14), row along (0.0000, 1.0000, 0.0000), column along (0.0000, 1.0000, 0.0000) (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="63" description="commanded torque τ (eq. 13; 0 before the first step) of joint iiwa_joint_1" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="64" description="commanded torque τ (eq. 13; 0 before the first step) of joint iiwa_joint_2" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="65" description="commanded torque τ (eq. 13; 0 before the first step) of joint iiwa_joint_3" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="66" description="commanded torque τ (eq. 13; 0 before the first step) of joint iiwa_joint_4" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="67" description="commanded torque τ (eq. 13; 0 before the first step) of joint iiwa_joint_5" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="68" description="commanded torque τ (eq. 13; 0 before the first step) of joint iiwa_joint_6" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[7]" valueReference="69" description="commanded torque τ (eq. 13; 0 before the first step) of joint iiwa_joint_7" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x[1]" valueReference="70" description="end-effector task coordinate X (φ unwrapped), position x" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x[2]" valueReference="71" description="end-effector task coordinate X (φ unwrapped), position y" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x[3]" valueReference="72" description="end-effector task coordinate X (φ unwrapped), position z" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x[4]" valueReference="73" description="end-effector task coordinate X (φ unwrapped), rotation vector x" causality="output" variability="discrete" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x[5]" valueReference="74" description="end-effector task coordinate X (φ unwrapped), rotation vector y" causality="output" variability="discrete" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.x[6]" valueReference="75" description="end-effector task coordinate X (φ unwrapped), rotation vector z" causality="output" variability="discrete" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx[1]" valueReference="76" description="end-effector deviation dX = X − X_d, position x" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx[2]" valueReference="77" description="end-effector deviation dX = X − X_d, position y" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx[3]" valueReference="78" description="end-effector deviation dX = X − X_d, position z" causality="output" variability="discrete" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx[4]" valueReference="79" description="end-effector deviation dX = X − X_d, rotation vector x" causality="output" variability="discrete" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx[5]" valueReference="80" description="end-effector deviation dX = X − X_d, rotation vector y" causality="output" variability="discrete" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.dx[6]" valueReference="81" description="end-effector deviation dX = X − X_d, rotation vector z" causality="output" variability="discrete" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rank_class" valueReference="82" description="Theorem 1 class of J_c = [J_v; J]: 0 no sub-task, 1 redundant, 2 non-singular, 3 over-constrained, 4 singular" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="jc_rank" valueReference="83" description="numerical rank of the row-normalised J_c (active virtual rows and the task rows)" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="near_singular" valueReference="84" description="Λ is damped along at least one direction (end-effector impedance relaxed there)" causality="output" variability="discrete" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="singularity_measure" valueReference="85" description="smallest eigenvalue of M_e^½ J M⁻¹ Jᵀ M_e^½ (target over apparent inertia; 0 at a singularity)" causality="output" variability="discrete" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault" valueReference="86" description="active fault: 0 none, 1 non-finite input, 2 joint position out of range, 3 joint velocity out of range, 4 numerical failure, 5 input size, 6 input beyond its physical bound" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="87" description="some |τ_i| reached tau_max[i]" causality="output" variability="discrete" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[1]" valueReference="88" description="estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0) of joint iiwa_joint_1" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[2]" valueReference="89" description="estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0) of joint iiwa_joint_2" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[3]" valueReference="90" description="estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0) of joint iiwa_joint_3" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[4]" valueReference="91" description="estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0) of joint iiwa_joint_4" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[5]" valueReference="92" description="estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0) of joint iiwa_joint_5" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[6]" valueReference="93" description="estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0) of joint iiwa_joint_6" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance[7]" valueReference="94" description="estimated model-missing torque d̂ (eq. 8, added to τ; model error and friction, not the measured forces; 0 with observer.bandwidth = 0) of joint iiwa_joint_7" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="subtask_scale" valueReference="95" description="factor s·w in [0, 1] on the sub-task torque τ_add: w fades it out as σ_min(J_c) falls below jc_sigma_threshold, s is the largest factor that keeps every |τ_i| within tau_max[i]" causality="output" variability="discrete" initial="exact">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="96" description="bits: 1 Λ damped near a singularity of J (near_singular), 2 some |τ_i| at tau_max[i], 4 sub-task torque scaled down or given up (subtask_scale &lt; 1) so that the end-effector impedance keeps its torque, 8 the end-effector impedance cannot be met within tau_max (sub-task given up and τ still clamped), 16 J_c approaching rank loss (σ_min below jc_sigma_threshold: the sub-task fades out), 32 fault active; bits 4, 8 and 16 are set on entry and cleared 50 clear periods after, each with one log line" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[1,1]" valueReference="97" description="target inertia M_e of the end effector (eq. 2), row position x, column position x (kg); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[1,2]" valueReference="98" description="target inertia M_e of the end effector (eq. 2), row position x, column position y (kg); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[1,3]" valueReference="99" description="target inertia M_e of the end effector (eq. 2), row position x, column position z (kg); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[1,4]" valueReference="100" description="target inertia M_e of the end effector (eq. 2), row position x, column rotation vector x (N.s2/rad); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[1,5]" valueReference="101" description="target inertia M_e of the end effector (eq. 2), row position x, column rotation vector y (N.s2/rad); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[1,6]" valueReference="102" description="target inertia M_e of the end effector (eq. 2), row position x, column rotation vector z (N.s2/rad); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[2,1]" valueReference="103" description="target inertia M_e of the end effector (eq. 2), row position y, column position x (kg); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[2,2]" valueReference="104" description="target inertia M_e of the end effector (eq. 2), row position y, column position y (kg); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[2,3]" valueReference="105" description="target inertia M_e of the end effector (eq. 2), row position y, column position z (kg); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[2,4]" valueReference="106" description="target inertia M_e of the end effector (eq. 2), row position y, column rotation vector x (N.s2/rad); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[2,5]" valueReference="107" description="target inertia M_e of the end effector (eq. 2), row position y, column rotation vector y (N.s2/rad); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[2,6]" valueReference="108" description="target inertia M_e of the end effector (eq. 2), row position y, column rotation vector z (N.s2/rad); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[3,1]" valueReference="109" description="target inertia M_e of the end effector (eq. 2), row position z, column position x (kg); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[3,2]" valueReference="110" description="target inertia M_e of the end effector (eq. 2), row position z, column position y (kg); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[3,3]" valueReference="111" description="target inertia M_e of the end effector (eq. 2), row position z, column position z (kg); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[3,4]" valueReference="112" description="target inertia M_e of the end effector (eq. 2), row position z, column rotation vector x (N.s2/rad); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[3,5]" valueReference="113" description="target inertia M_e of the end effector (eq. 2), row position z, column rotation vector y (N.s2/rad); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[3,6]" valueReference="114" description="target inertia M_e of the end effector (eq. 2), row position z, column rotation vector z (N.s2/rad); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[4,1]" valueReference="115" description="target inertia M_e of the end effector (eq. 2), row rotation vector x, column position x (kg.m); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[4,2]" valueReference="116" description="target inertia M_e of the end effector (eq. 2), row rotation vector x, column position y (kg.m); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[4,3]" valueReference="117" description="target inertia M_e of the end effector (eq. 2), row rotation vector x, column position z (kg.m); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[4,4]" valueReference="118" description="target inertia M_e of the end effector (eq. 2), row rotation vector x, column rotation vector x (kg.m2); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[4,5]" valueReference="119" description="target inertia M_e of the end effector (eq. 2), row rotation vector x, column rotation vector y (kg.m2); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[4,6]" valueReference="120" description="target inertia M_e of the end effector (eq. 2), row rotation vector x, column rotation vector z (kg.m2); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[5,1]" valueReference="121" description="target inertia M_e of the end effector (eq. 2), row rotation vector y, column position x (kg.m); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[5,2]" valueReference="122" description="target inertia M_e of the end effector (eq. 2), row rotation vector y, column position y (kg.m); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[5,3]" valueReference="123" description="target inertia M_e of the end effector (eq. 2), row rotation vector y, column position z (kg.m); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[5,4]" valueReference="124" description="target inertia M_e of the end effector (eq. 2), row rotation vector y, column rotation vector x (kg.m2); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[5,5]" valueReference="125" description="target inertia M_e of the end effector (eq. 2), row rotation vector y, column rotation vector y (kg.m2); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[5,6]" valueReference="126" description="target inertia M_e of the end effector (eq. 2), row rotation vector y, column rotation vector z (kg.m2); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[6,1]" valueReference="127" description="target inertia M_e of the end effector (eq. 2), row rotation vector z, column position x (kg.m); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[6,2]" valueReference="128" description="target inertia M_e of the end effector (eq. 2), row rotation vector z, column position y (kg.m); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[6,3]" valueReference="129" description="target inertia M_e of the end effector (eq. 2), row rotation vector z, column position z (kg.m); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[6,4]" valueReference="130" description="target inertia M_e of the end effector (eq. 2), row rotation vector z, column rotation vector x (kg.m2); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[6,5]" valueReference="131" description="target inertia M_e of the end effector (eq. 2), row rotation vector z, column rotation vector y (kg.m2); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.inertia[6,6]" valueReference="132" description="target inertia M_e of the end effector (eq. 2), row rotation vector z, column rotation vector z (kg.m2); symmetric, positive definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[1,1]" valueReference="133" description="target damping B_e of the end effector (eq. 2), row position x, column position x (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[1,2]" valueReference="134" description="target damping B_e of the end effector (eq. 2), row position x, column position y (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[1,3]" valueReference="135" description="target damping B_e of the end effector (eq. 2), row position x, column position z (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[1,4]" valueReference="136" description="target damping B_e of the end effector (eq. 2), row position x, column rotation vector x (N.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[1,5]" valueReference="137" description="target damping B_e of the end effector (eq. 2), row position x, column rotation vector y (N.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[1,6]" valueReference="138" description="target damping B_e of the end effector (eq. 2), row position x, column rotation vector z (N.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[2,1]" valueReference="139" description="target damping B_e of the end effector (eq. 2), row position y, column position x (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[2,2]" valueReference="140" description="target damping B_e of the end effector (eq. 2), row position y, column position y (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[2,3]" valueReference="141" description="target damping B_e of the end effector (eq. 2), row position y, column position z (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[2,4]" valueReference="142" description="target damping B_e of the end effector (eq. 2), row position y, column rotation vector x (N.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[2,5]" valueReference="143" description="target damping B_e of the end effector (eq. 2), row position y, column rotation vector y (N.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[2,6]" valueReference="144" description="target damping B_e of the end effector (eq. 2), row position y, column rotation vector z (N.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[3,1]" valueReference="145" description="target damping B_e of the end effector (eq. 2), row position z, column position x (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[3,2]" valueReference="146" description="target damping B_e of the end effector (eq. 2), row position z, column position y (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[3,3]" valueReference="147" description="target damping B_e of the end effector (eq. 2), row position z, column position z (N.s/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[3,4]" valueReference="148" description="target damping B_e of the end effector (eq. 2), row position z, column rotation vector x (N.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[3,5]" valueReference="149" description="target damping B_e of the end effector (eq. 2), row position z, column rotation vector y (N.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[3,6]" valueReference="150" description="target damping B_e of the end effector (eq. 2), row position z, column rotation vector z (N.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[4,1]" valueReference="151" description="target damping B_e of the end effector (eq. 2), row rotation vector x, column position x (N.s); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[4,2]" valueReference="152" description="target damping B_e of the end effector (eq. 2), row rotation vector x, column position y (N.s); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[4,3]" valueReference="153" description="target damping B_e of the end effector (eq. 2), row rotation vector x, column position z (N.s); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[4,4]" valueReference="154" description="target damping B_e of the end effector (eq. 2), row rotation vector x, column rotation vector x (N.m.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[4,5]" valueReference="155" description="target damping B_e of the end effector (eq. 2), row rotation vector x, column rotation vector y (N.m.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[4,6]" valueReference="156" description="target damping B_e of the end effector (eq. 2), row rotation vector x, column rotation vector z (N.m.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[5,1]" valueReference="157" description="target damping B_e of the end effector (eq. 2), row rotation vector y, column position x (N.s); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[5,2]" valueReference="158" description="target damping B_e of the end effector (eq. 2), row rotation vector y, column position y (N.s); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[5,3]" valueReference="159" description="target damping B_e of the end effector (eq. 2), row rotation vector y, column position z (N.s); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[5,4]" valueReference="160" description="target damping B_e of the end effector (eq. 2), row rotation vector y, column rotation vector x (N.m.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[5,5]" valueReference="161" description="target damping B_e of the end effector (eq. 2), row rotation vector y, column rotation vector y (N.m.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[5,6]" valueReference="162" description="target damping B_e of the end effector (eq. 2), row rotation vector y, column rotation vector z (N.m.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[6,1]" valueReference="163" description="target damping B_e of the end effector (eq. 2), row rotation vector z, column position x (N.s); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[6,2]" valueReference="164" description="target damping B_e of the end effector (eq. 2), row rotation vector z, column position y (N.s); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[6,3]" valueReference="165" description="target damping B_e of the end effector (eq. 2), row rotation vector z, column position z (N.s); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[6,4]" valueReference="166" description="target damping B_e of the end effector (eq. 2), row rotation vector z, column rotation vector x (N.m.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[6,5]" valueReference="167" description="target damping B_e of the end effector (eq. 2), row rotation vector z, column rotation vector y (N.m.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.damping[6,6]" valueReference="168" description="target damping B_e of the end effector (eq. 2), row rotation vector z, column rotation vector z (N.m.s/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[1,1]" valueReference="169" description="target stiffness K_e of the end effector (eq. 2), row position x, column position x (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[1,2]" valueReference="170" description="target stiffness K_e of the end effector (eq. 2), row position x, column position y (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[1,3]" valueReference="171" description="target stiffness K_e of the end effector (eq. 2), row position x, column position z (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[1,4]" valueReference="172" description="target stiffness K_e of the end effector (eq. 2), row position x, column rotation vector x (N/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[1,5]" valueReference="173" description="target stiffness K_e of the end effector (eq. 2), row position x, column rotation vector y (N/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[1,6]" valueReference="174" description="target stiffness K_e of the end effector (eq. 2), row position x, column rotation vector z (N/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[2,1]" valueReference="175" description="target stiffness K_e of the end effector (eq. 2), row position y, column position x (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[2,2]" valueReference="176" description="target stiffness K_e of the end effector (eq. 2), row position y, column position y (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[2,3]" valueReference="177" description="target stiffness K_e of the end effector (eq. 2), row position y, column position z (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[2,4]" valueReference="178" description="target stiffness K_e of the end effector (eq. 2), row position y, column rotation vector x (N/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[2,5]" valueReference="179" description="target stiffness K_e of the end effector (eq. 2), row position y, column rotation vector y (N/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[2,6]" valueReference="180" description="target stiffness K_e of the end effector (eq. 2), row position y, column rotation vector z (N/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[3,1]" valueReference="181" description="target stiffness K_e of the end effector (eq. 2), row position z, column position x (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[3,2]" valueReference="182" description="target stiffness K_e of the end effector (eq. 2), row position z, column position y (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[3,3]" valueReference="183" description="target stiffness K_e of the end effector (eq. 2), row position z, column position z (N/m); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[3,4]" valueReference="184" description="target stiffness K_e of the end effector (eq. 2), row position z, column rotation vector x (N/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[3,5]" valueReference="185" description="target stiffness K_e of the end effector (eq. 2), row position z, column rotation vector y (N/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[3,6]" valueReference="186" description="target stiffness K_e of the end effector (eq. 2), row position z, column rotation vector z (N/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[4,1]" valueReference="187" description="target stiffness K_e of the end effector (eq. 2), row rotation vector x, column position x (N); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[4,2]" valueReference="188" description="target stiffness K_e of the end effector (eq. 2), row rotation vector x, column position y (N); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[4,3]" valueReference="189" description="target stiffness K_e of the end effector (eq. 2), row rotation vector x, column position z (N); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[4,4]" valueReference="190" description="target stiffness K_e of the end effector (eq. 2), row rotation vector x, column rotation vector x (N.m/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[4,5]" valueReference="191" description="target stiffness K_e of the end effector (eq. 2), row rotation vector x, column rotation vector y (N.m/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[4,6]" valueReference="192" description="target stiffness K_e of the end effector (eq. 2), row rotation vector x, column rotation vector z (N.m/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[5,1]" valueReference="193" description="target stiffness K_e of the end effector (eq. 2), row rotation vector y, column position x (N); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[5,2]" valueReference="194" description="target stiffness K_e of the end effector (eq. 2), row rotation vector y, column position y (N); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[5,3]" valueReference="195" description="target stiffness K_e of the end effector (eq. 2), row rotation vector y, column position z (N); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[5,4]" valueReference="196" description="target stiffness K_e of the end effector (eq. 2), row rotation vector y, column rotation vector x (N.m/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[5,5]" valueReference="197" description="target stiffness K_e of the end effector (eq. 2), row rotation vector y, column rotation vector y (N.m/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[5,6]" valueReference="198" description="target stiffness K_e of the end effector (eq. 2), row rotation vector y, column rotation vector z (N.m/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[6,1]" valueReference="199" description="target stiffness K_e of the end effector (eq. 2), row rotation vector z, column position x (N); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[6,2]" valueReference="200" description="target stiffness K_e of the end effector (eq. 2), row rotation vector z, column position y (N); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[6,3]" valueReference="201" description="target stiffness K_e of the end effector (eq. 2), row rotation vector z, column position z (N); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[6,4]" valueReference="202" description="target stiffness K_e of the end effector (eq. 2), row rotation vector z, column rotation vector x (N.m/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[6,5]" valueReference="203" description="target stiffness K_e of the end effector (eq. 2), row rotation vector z, column rotation vector y (N.m/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.stiffness[6,6]" valueReference="204" description="target stiffness K_e of the end effector (eq. 2), row rotation vector z, column rotation vector z (N.m/rad); symmetric, positive semi-definite: set (i,j) and (j,i) in one call" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="205" description="0 conventional impedance control (τ_add = 0), 1 multi-point impedance control; fixed (to switch the sub-task off at run time, set the virtual impedances to zero: rank_class becomes 0)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="ee_trajectory" valueReference="206" description="desired end-effector trajectory: 0 the inputs ee.x_d, ee.dx_d, ee.ddx_d, 1 hold X(t0)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="vp_trajectory" valueReference="207" description="desired virtual-point trajectories: 0 hold X_v(t0) (the paper&apos;s choice), 1 the inputs vp.&lt;name&gt;.x_d, dx_d, ddx_d" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_source" valueReference="208" description="q̈ of eq. 16: 0 model (solves the algebraic loop, eq. 18 exact), 1 the ddq input, 2 filtered differentiation of dq (acceleration_cutoff)" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="acceleration_cutoff" valueReference="209" description="cutoff of the acceleration filter (acceleration_source = 2), below 1/(2 control_period)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0.0" max="100000.0" start="250.0"/>
    </ScalarVariable>
    <ScalarVariable name="control_period" valueReference="210" description="control period Δt (≥ 1 µs): the law runs at t0 + k Δt" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="211" description="torque limit (&gt; 0) of joint iiwa_joint_1" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="212" description="torque limit (&gt; 0) of joint iiwa_joint_2" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="213" description="torque limit (&gt; 0) of joint iiwa_joint_3" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[4]" valueReference="214" description="torque limit (&gt; 0) of joint iiwa_joint_4" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[5]" valueReference="215" description="torque limit (&gt; 0) of joint iiwa_joint_5" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="110.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[6]" valueReference="216" description="torque limit (&gt; 0) of joint iiwa_joint_6" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[7]" valueReference="217" description="torque limit (&gt; 0) of joint iiwa_joint_7" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.hold_periods" valueReference="218" description="fault policy: control periods the last valid torque is held" causality="parameter" variability="fixed">
      <Integer min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="fault.ramp_periods" valueReference="219" description="fault policy: control periods of the ramp to the safe torque g(q) − D q̇" causality="parameter" variability="fixed">
      <Integer min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="fault.joint_damping" valueReference="220" description="fault policy: joint damping D of the safe torque (stable while D Δt / I &lt; 2)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="null_space_damping" valueReference="221" description="joint damping applied through the projector to null-space motion no virtual row covers (0 in the paper)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="observer.bandwidth" valueReference="222" description="bandwidth K_O of the disturbance observer whose estimate d̂ (output disturbance) is added to τ (eq. 8): a generalized-momentum observer on the model&apos;s M, C, g minus the measured forces, so it takes up link mass and inertia errors and friction; 0 = off" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="10000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="jc_sigma_threshold" valueReference="223" description="smallest singular value of the row-normalised J_c = [J_v; J] below which the sub-task torque fades out smoothly (w = x²(3 − 2x), x = σ_min / threshold; status bit 16); in [0, 1), 0 = no fade" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="jc_fade_damping" valueReference="224" description="joint damping D that replaces the faded sub-task near a rank loss of J_c: the sub-task sent is w τ_add − (1 − w) N D q̇ (≥ 0)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="ee.sensing.source" valueReference="225" description="where F_e comes from: 0 the inputs ee.force and ee.moment, 1 the joint torque sensors (input joint_torque, through an external-torque observer and J_e^T&apos;s damped least-squares inverse; ee.force and ee.moment are then ignored, the vp forces still read)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensing.joint_torque_bandwidth" valueReference="226" description="bandwidth K_W of the external-torque observer of ee.sensing.source = 1" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="0.001" max="10000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensing.joint_torque_tare" valueReference="227" description="with ee.sensing.source = 1 the first 10/K_W are taken as contact-free: the link-model error is tared then" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="ee.sensor.negate" valueReference="228" description="flips the sign of ee.force and ee.moment: true reads them as the wrench the robot applies to the environment, false (default) as the external wrench the environment applies to the robot" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="vp.elbow.sensor.negate" valueReference="229" description="flips the sign of vp.elbow.force: true reads it as the force the robot applies to the environment, false (default) as the external force the environment applies to the robot" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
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
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
