<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="GravityPD"
  guid="{37369601-467f-7689-2f3d-f41a8ec9e307}"
  description="Gravity compensation plus joint PD control of the 7-joint arm &apos;iiwa14&apos;"
  author="tandem contributors"
  version="0.1.0"
  license="Apache-2.0"
  generationTool="tandem 0.1.0 (Rust FMI 2.0 layer)"
  generationDateAndTime="2026-12-22T13:42:23Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="GravityPD"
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
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="q[1]" valueReference="0" description="measured angle of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="1" description="measured angle of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="2" description="measured angle of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="3" description="measured angle of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[5]" valueReference="4" description="measured angle of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q[6]" valueReference="5" description="measured angle of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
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
    <ScalarVariable name="q_d[1]" valueReference="14" description="desired angle of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[2]" valueReference="15" description="desired angle of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[3]" valueReference="16" description="desired angle of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[4]" valueReference="17" description="desired angle of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[5]" valueReference="18" description="desired angle of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[6]" valueReference="19" description="desired angle of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_d[7]" valueReference="20" description="desired angle of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_d[1]" valueReference="21" description="desired velocity of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_d[2]" valueReference="22" description="desired velocity of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_d[3]" valueReference="23" description="desired velocity of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_d[4]" valueReference="24" description="desired velocity of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_d[5]" valueReference="25" description="desired velocity of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_d[6]" valueReference="26" description="desired velocity of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dq_d[7]" valueReference="27" description="desired velocity of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[1]" valueReference="28" description="commanded torque (0 before the first step) of joint iiwa_joint_1" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[2]" valueReference="29" description="commanded torque (0 before the first step) of joint iiwa_joint_2" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[3]" valueReference="30" description="commanded torque (0 before the first step) of joint iiwa_joint_3" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[4]" valueReference="31" description="commanded torque (0 before the first step) of joint iiwa_joint_4" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[5]" valueReference="32" description="commanded torque (0 before the first step) of joint iiwa_joint_5" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[6]" valueReference="33" description="commanded torque (0 before the first step) of joint iiwa_joint_6" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau[7]" valueReference="34" description="commanded torque (0 before the first step) of joint iiwa_joint_7" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_g[1]" valueReference="35" description="gravity torque g(q) of joint iiwa_joint_1" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_g[2]" valueReference="36" description="gravity torque g(q) of joint iiwa_joint_2" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_g[3]" valueReference="37" description="gravity torque g(q) of joint iiwa_joint_3" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_g[4]" valueReference="38" description="gravity torque g(q) of joint iiwa_joint_4" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_g[5]" valueReference="39" description="gravity torque g(q) of joint iiwa_joint_5" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_g[6]" valueReference="40" description="gravity torque g(q) of joint iiwa_joint_6" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_g[7]" valueReference="41" description="gravity torque g(q) of joint iiwa_joint_7" causality="output" variability="discrete" initial="exact">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="error_norm" valueReference="42" description="|q_d - q|" causality="output" variability="discrete" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="43" description="number of joints at their torque limit" causality="output" variability="discrete" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="input_fault" valueReference="44" description="an input is not finite or a joint angle is absurd; the last torque is held" causality="output" variability="discrete" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[1]" valueReference="45" description="stiffness of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0.0" max="100000000.0" start="800.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[2]" valueReference="46" description="stiffness of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0.0" max="100000000.0" start="800.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[3]" valueReference="47" description="stiffness of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0.0" max="100000000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[4]" valueReference="48" description="stiffness of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0.0" max="100000000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[5]" valueReference="49" description="stiffness of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0.0" max="100000000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[6]" valueReference="50" description="stiffness of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0.0" max="100000000.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp[7]" valueReference="51" description="stiffness of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0.0" max="100000000.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[1]" valueReference="52" description="damping of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[2]" valueReference="53" description="damping of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[3]" valueReference="54" description="damping of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[4]" valueReference="55" description="damping of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="25.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[5]" valueReference="56" description="damping of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[6]" valueReference="57" description="damping of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kd[7]" valueReference="58" description="damping of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[1]" valueReference="59" description="torque limit of joint iiwa_joint_1" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[2]" valueReference="60" description="torque limit of joint iiwa_joint_2" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[3]" valueReference="61" description="torque limit of joint iiwa_joint_3" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[4]" valueReference="62" description="torque limit of joint iiwa_joint_4" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[5]" valueReference="63" description="torque limit of joint iiwa_joint_5" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="110.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[6]" valueReference="64" description="torque limit of joint iiwa_joint_6" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_max[7]" valueReference="65" description="torque limit of joint iiwa_joint_7" causality="parameter" variability="fixed">
      <Real unit="N.m" min="0.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ts" valueReference="66" description="control period" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="67" description="gravity acceleration in the base frame [1]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="68" description="gravity acceleration in the base frame [2]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="69" description="gravity acceleration in the base frame [3]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="-9.81"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
  </ModelStructure>
</fmiModelDescription>
