<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="MultiArmImpedance"
  guid="{60369d0f-a731-c0d1-5ffd-301e87d0fb83}"
  description="Cooperative impedance control of 2 arms rigidly holding one object (Caccavale &amp; Villani): object impedance, internal-force impedance and an inverse-dynamics inner loop per arm"
  author="tandem contributors"
  version="0.1.0"
  license="Apache-2.0"
  generationTool="tandem 0.1.0 (Rust FMI 2.0 layer)"
  generationDateAndTime="2026-12-22T14:39:28Z"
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
    <ScalarVariable name="arm1.joint_torque[1]" valueReference="20" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm1.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.joint_torque[2]" valueReference="21" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm1.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="N.m" start="-62.38754561312717"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.joint_torque[3]" valueReference="22" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm1.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="N.m" start="-0.4725868638242452"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.joint_torque[4]" valueReference="23" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm1.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="N.m" start="27.683911394416135"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.joint_torque[5]" valueReference="24" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm1.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="N.m" start="-0.6083866435489323"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.joint_torque[6]" valueReference="25" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm1.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="N.m" start="-3.0536567999999997"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.joint_torque[7]" valueReference="26" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm1.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[1]" valueReference="27" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[2]" valueReference="28" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[3]" valueReference="29" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_3" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[4]" valueReference="30" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_4" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[5]" valueReference="31" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_5" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[6]" valueReference="32" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_6" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[7]" valueReference="33" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_7" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position[1]" valueReference="34" description="control frame origin (flange) as measured, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position[2]" valueReference="35" description="control frame origin (flange) as measured, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position[3]" valueReference="36" description="control frame origin (flange) as measured, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.quaternion[1]" valueReference="37" description="control frame orientation as measured (w, x, y, z), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.quaternion[2]" valueReference="38" description="control frame orientation as measured (w, x, y, z), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.quaternion[3]" valueReference="39" description="control frame orientation as measured (w, x, y, z), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.quaternion[4]" valueReference="40" description="control frame orientation as measured (w, x, y, z), world [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.position[1]" valueReference="41" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.position[2]" valueReference="42" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.position[3]" valueReference="43" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.quaternion[1]" valueReference="44" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.quaternion[2]" valueReference="45" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.quaternion[3]" valueReference="46" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.reference.quaternion[4]" valueReference="47" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.force[1]" valueReference="48" description="h_k: filtered, bias-corrected force at the end-effector point, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.force[2]" valueReference="49" description="h_k: filtered, bias-corrected force at the end-effector point, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.force[3]" valueReference="50" description="h_k: filtered, bias-corrected force at the end-effector point, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.torque[1]" valueReference="51" description="h_k: moment about the end-effector point, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.torque[2]" valueReference="52" description="h_k: moment about the end-effector point, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.wrench.torque[3]" valueReference="53" description="h_k: moment about the end-effector point, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.force[1]" valueReference="54" description="f_Ik: internal part of h_k (eq. 6), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.force[2]" valueReference="55" description="f_Ik: internal part of h_k (eq. 6), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.force[3]" valueReference="56" description="f_Ik: internal part of h_k (eq. 6), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.torque[1]" valueReference="57" description="mu_Ik: internal part of h_k (eq. 6), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.torque[2]" valueReference="58" description="mu_Ik: internal part of h_k (eq. 6), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.torque[3]" valueReference="59" description="mu_Ik: internal part of h_k (eq. 6), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.force_norm" valueReference="60" description="|f_Ik|" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.internal.torque_norm" valueReference="61" description="|mu_Ik|" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position_error[1]" valueReference="62" description="p_kr - p_k, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position_error[2]" valueReference="63" description="p_kr - p_k, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.position_error[3]" valueReference="64" description="p_kr - p_k, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.orientation_error[1]" valueReference="65" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.orientation_error[2]" valueReference="66" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.orientation_error[3]" valueReference="67" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.manipulability" valueReference="68" description="sqrt(det(J J^T)) of the control frame Jacobian" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sigma_min" valueReference="69" description="smallest singular value of the control frame Jacobian (estimate)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[1]" valueReference="70" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[2]" valueReference="71" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[3]" valueReference="72" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_3" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[4]" valueReference="73" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_4" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[5]" valueReference="74" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_5" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[6]" valueReference="75" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_6" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.disturbance[7]" valueReference="76" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_7" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.near_singular" valueReference="77" description="sigma_min below singularity.sigma_threshold: damped least squares active" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm1.saturated" valueReference="78" description="a torque limit clipped the command at the last tick" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm1.rate_limited" valueReference="79" description="the torque-rate limit clipped the command at the last tick" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor_frozen" valueReference="80" description="the wrist wrench has been bit-identical for fault.frozen_periods ticks" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_xyz[1]" valueReference="81" description="base position in the world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="-0.85"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_xyz[2]" valueReference="82" description="base position in the world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_xyz[3]" valueReference="83" description="base position in the world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_rpy[1]" valueReference="84" description="base orientation in the world, roll-pitch-yaw (URDF convention) [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_rpy[2]" valueReference="85" description="base orientation in the world, roll-pitch-yaw (URDF convention) [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.base_rpy[3]" valueReference="86" description="base orientation in the world, roll-pitch-yaw (URDF convention) [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.grasp_rpy[1]" valueReference="87" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.grasp_rpy[2]" valueReference="88" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.grasp_rpy[3]" valueReference="89" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.stick[1]" valueReference="90" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.stick[2]" valueReference="91" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.stick[3]" valueReference="92" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.load_share" valueReference="93" description="share lambda_k of the object wrench this arm carries in W-dagger (eq. 5; shares are normalised, &gt; 0)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture_from_initial" valueReference="94" description="null-space rest posture = the joint angles at the first valid step (else the posture parameter)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[1]" valueReference="95" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_1" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[2]" valueReference="96" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_2" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[3]" valueReference="97" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_3" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[4]" valueReference="98" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_4" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[5]" valueReference="99" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_5" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[6]" valueReference="100" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_6" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.posture[7]" valueReference="101" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_7" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.negate" valueReference="102" description="flips the sign of arm1.ft.force and arm1.ft.torque: true reads them as the external wrench the environment applies to the robot, false (default) as the wrench the robot applies to the environment" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensing.source" valueReference="103" description="where h_k comes from: 0 the wrist sensor (arm1.ft.force, arm1.ft.torque), 1 the joint torque sensors (arm1.joint_torque, through an external-torque observer and J^T&apos;s damped least-squares inverse; the wrist inputs are then ignored)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[1]" valueReference="104" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[2]" valueReference="105" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[3]" valueReference="106" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[4]" valueReference="107" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[5]" valueReference="108" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="110.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[6]" valueReference="109" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.torque_limits[7]" valueReference="110" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[1]" valueReference="111" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[2]" valueReference="112" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[3]" valueReference="113" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[4]" valueReference="114" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[5]" valueReference="115" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[6]" valueReference="116" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_stiffness[7]" valueReference="117" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[1]" valueReference="118" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[2]" valueReference="119" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[3]" valueReference="120" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[4]" valueReference="121" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[5]" valueReference="122" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[6]" valueReference="123" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.null_damping[7]" valueReference="124" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_force[1]" valueReference="125" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_force[2]" valueReference="126" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_force[3]" valueReference="127" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_torque[1]" valueReference="128" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_torque[2]" valueReference="129" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.bias_torque[3]" valueReference="130" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.sensor.cutoff_hz" valueReference="131" description="first-order low-pass cutoff of the wrist wrench (&lt;= 0: no filter) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="Hz" min="-100000.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[1]" valueReference="132" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[2]" valueReference="133" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.588516631672409"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[3]" valueReference="134" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[4]" valueReference="135" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-1.533061181517803"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[5]" valueReference="136" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[6]" valueReference="137" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-0.5507814863952751"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[7]" valueReference="138" description="measured angle (starts at the home posture arms[k].q0) of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[1]" valueReference="139" description="measured velocity of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[2]" valueReference="140" description="measured velocity of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[3]" valueReference="141" description="measured velocity of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[4]" valueReference="142" description="measured velocity of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[5]" valueReference="143" description="measured velocity of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[6]" valueReference="144" description="measured velocity of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[7]" valueReference="145" description="measured velocity of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.force[1]" valueReference="146" description="wrist sensor force, sensor frame. Convention: the force the robot (flange) applies to the environment (object), as MultiArmPlant and MuJoCo report it; arm2.sensor.negate = true flips it to the external force the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [1]" causality="input" variability="continuous">
      <Real unit="N" start="-14.715"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.force[2]" valueReference="147" description="wrist sensor force, sensor frame. Convention: the force the robot (flange) applies to the environment (object), as MultiArmPlant and MuJoCo report it; arm2.sensor.negate = true flips it to the external force the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [2]" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.force[3]" valueReference="148" description="wrist sensor force, sensor frame. Convention: the force the robot (flange) applies to the environment (object), as MultiArmPlant and MuJoCo report it; arm2.sensor.negate = true flips it to the external force the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [3]" causality="input" variability="continuous">
      <Real unit="N" start="-5.913969314264023e-13"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.torque[1]" valueReference="149" description="wrist sensor moment about the sensor origin, sensor frame. Convention: the moment the robot (flange) applies to the environment (object); arm2.sensor.negate = true flips it to the external moment the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [1]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.torque[2]" valueReference="150" description="wrist sensor moment about the sensor origin, sensor frame. Convention: the moment the robot (flange) applies to the environment (object); arm2.sensor.negate = true flips it to the external moment the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [2]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.torque[3]" valueReference="151" description="wrist sensor moment about the sensor origin, sensor frame. Convention: the moment the robot (flange) applies to the environment (object); arm2.sensor.negate = true flips it to the external moment the environment applies to the robot; starts at the reading that holds the object at rest at the home posture [3]" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.joint_torque[1]" valueReference="152" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm2.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.joint_torque[2]" valueReference="153" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm2.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="N.m" start="-62.387545613127195"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.joint_torque[3]" valueReference="154" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm2.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="N.m" start="-0.4725868638242455"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.joint_torque[4]" valueReference="155" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm2.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="N.m" start="27.68391139441614"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.joint_torque[5]" valueReference="156" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm2.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="N.m" start="-0.6083866435489321"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.joint_torque[6]" valueReference="157" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm2.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="N.m" start="-3.0536568000000015"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.joint_torque[7]" valueReference="158" description="measured link-side joint torque (a joint torque sensor: motor torque minus gear friction), read only with arm2.sensing.source = 1; starts at the torque that holds the object at rest at the home posture of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[1]" valueReference="159" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[2]" valueReference="160" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[3]" valueReference="161" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_3" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[4]" valueReference="162" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_4" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[5]" valueReference="163" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_5" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[6]" valueReference="164" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_6" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[7]" valueReference="165" description="commanded torque (eq. 8, limited; always finite); at initialization the torque of the tick at t0 on the initial inputs of joint iiwa_joint_7" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position[1]" valueReference="166" description="control frame origin (flange) as measured, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position[2]" valueReference="167" description="control frame origin (flange) as measured, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position[3]" valueReference="168" description="control frame origin (flange) as measured, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.quaternion[1]" valueReference="169" description="control frame orientation as measured (w, x, y, z), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.quaternion[2]" valueReference="170" description="control frame orientation as measured (w, x, y, z), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.quaternion[3]" valueReference="171" description="control frame orientation as measured (w, x, y, z), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.quaternion[4]" valueReference="172" description="control frame orientation as measured (w, x, y, z), world [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.position[1]" valueReference="173" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.position[2]" valueReference="174" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.position[3]" valueReference="175" description="reference position p_kr tracked by the inner loop (eq. 25 or 28), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.quaternion[1]" valueReference="176" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.quaternion[2]" valueReference="177" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.quaternion[3]" valueReference="178" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.reference.quaternion[4]" valueReference="179" description="reference orientation Q_kr tracked by the inner loop (w, x, y, z), world [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.force[1]" valueReference="180" description="h_k: filtered, bias-corrected force at the end-effector point, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.force[2]" valueReference="181" description="h_k: filtered, bias-corrected force at the end-effector point, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.force[3]" valueReference="182" description="h_k: filtered, bias-corrected force at the end-effector point, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.torque[1]" valueReference="183" description="h_k: moment about the end-effector point, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.torque[2]" valueReference="184" description="h_k: moment about the end-effector point, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.wrench.torque[3]" valueReference="185" description="h_k: moment about the end-effector point, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.force[1]" valueReference="186" description="f_Ik: internal part of h_k (eq. 6), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.force[2]" valueReference="187" description="f_Ik: internal part of h_k (eq. 6), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.force[3]" valueReference="188" description="f_Ik: internal part of h_k (eq. 6), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.torque[1]" valueReference="189" description="mu_Ik: internal part of h_k (eq. 6), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.torque[2]" valueReference="190" description="mu_Ik: internal part of h_k (eq. 6), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.torque[3]" valueReference="191" description="mu_Ik: internal part of h_k (eq. 6), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.force_norm" valueReference="192" description="|f_Ik|" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.internal.torque_norm" valueReference="193" description="|mu_Ik|" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position_error[1]" valueReference="194" description="p_kr - p_k, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position_error[2]" valueReference="195" description="p_kr - p_k, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.position_error[3]" valueReference="196" description="p_kr - p_k, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.orientation_error[1]" valueReference="197" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.orientation_error[2]" valueReference="198" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.orientation_error[3]" valueReference="199" description="R_k eps_{kr,k} (about half the rotation vector from Sigma_k to Sigma_kr), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.manipulability" valueReference="200" description="sqrt(det(J J^T)) of the control frame Jacobian" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sigma_min" valueReference="201" description="smallest singular value of the control frame Jacobian (estimate)" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[1]" valueReference="202" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_1" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[2]" valueReference="203" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_2" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[3]" valueReference="204" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_3" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[4]" valueReference="205" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_4" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[5]" valueReference="206" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_5" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[6]" valueReference="207" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_6" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.disturbance[7]" valueReference="208" description="d-hat of eq. 8: the observer&apos;s estimate of the torque the model misses (model error, friction), added to the command; 0 with observer.bandwidth = 0 of joint iiwa_joint_7" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.near_singular" valueReference="209" description="sigma_min below singularity.sigma_threshold: damped least squares active" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm2.saturated" valueReference="210" description="a torque limit clipped the command at the last tick" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm2.rate_limited" valueReference="211" description="the torque-rate limit clipped the command at the last tick" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor_frozen" valueReference="212" description="the wrist wrench has been bit-identical for fault.frozen_periods ticks" causality="output" variability="discrete" initial="calculated">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_xyz[1]" valueReference="213" description="base position in the world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_xyz[2]" valueReference="214" description="base position in the world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_xyz[3]" valueReference="215" description="base position in the world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_rpy[1]" valueReference="216" description="base orientation in the world, roll-pitch-yaw (URDF convention) [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_rpy[2]" valueReference="217" description="base orientation in the world, roll-pitch-yaw (URDF convention) [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.base_rpy[3]" valueReference="218" description="base orientation in the world, roll-pitch-yaw (URDF convention) [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.grasp_rpy[1]" valueReference="219" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.grasp_rpy[2]" valueReference="220" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.grasp_rpy[3]" valueReference="221" description="object frame relative to the flange frame at the grasp, roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.stick[1]" valueReference="222" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.stick[2]" valueReference="223" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.stick[3]" valueReference="224" description="virtual stick: from the end-effector point to the object origin, object frame (eqs. 4, 7) [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.load_share" valueReference="225" description="share lambda_k of the object wrench this arm carries in W-dagger (eq. 5; shares are normalised, &gt; 0)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture_from_initial" valueReference="226" description="null-space rest posture = the joint angles at the first valid step (else the posture parameter)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[1]" valueReference="227" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_1" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[2]" valueReference="228" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_2" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[3]" valueReference="229" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_3" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[4]" valueReference="230" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_4" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[5]" valueReference="231" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_5" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[6]" valueReference="232" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_6" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.posture[7]" valueReference="233" description="null-space rest angle (used unless posture_from_initial) of joint iiwa_joint_7" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.negate" valueReference="234" description="flips the sign of arm2.ft.force and arm2.ft.torque: true reads them as the external wrench the environment applies to the robot, false (default) as the wrench the robot applies to the environment" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensing.source" valueReference="235" description="where h_k comes from: 0 the wrist sensor (arm2.ft.force, arm2.ft.torque), 1 the joint torque sensors (arm2.joint_torque, through an external-torque observer and J^T&apos;s damped least-squares inverse; the wrist inputs are then ignored)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[1]" valueReference="236" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[2]" valueReference="237" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="320.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[3]" valueReference="238" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[4]" valueReference="239" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="176.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[5]" valueReference="240" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="110.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[6]" valueReference="241" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.torque_limits[7]" valueReference="242" description="torque limit (&gt; 0; default the URDF effort) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="40.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[1]" valueReference="243" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[2]" valueReference="244" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[3]" valueReference="245" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[4]" valueReference="246" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[5]" valueReference="247" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[6]" valueReference="248" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_stiffness[7]" valueReference="249" description="null-space posture stiffness (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[1]" valueReference="250" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_1" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[2]" valueReference="251" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_2" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[3]" valueReference="252" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_3" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[4]" valueReference="253" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_4" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[5]" valueReference="254" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_5" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[6]" valueReference="255" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_6" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.null_damping[7]" valueReference="256" description="null-space joint damping (&gt;= 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) of joint iiwa_joint_7" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_force[1]" valueReference="257" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_force[2]" valueReference="258" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_force[3]" valueReference="259" description="wrist sensor force tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_torque[1]" valueReference="260" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_torque[2]" valueReference="261" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.bias_torque[3]" valueReference="262" description="wrist sensor moment tare subtracted from the raw reading, sensor frame - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.sensor.cutoff_hz" valueReference="263" description="first-order low-pass cutoff of the wrist wrench (&lt;= 0: no filter) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="Hz" min="-100000.0" max="100000.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.position[1]" valueReference="264" description="desired object position p_ed, world (used unless trajectory.use_builtin); starts at the object&apos;s home position [1]" causality="input" variability="continuous">
      <Real unit="m" start="-5.551115123125783e-17"/>
    </ScalarVariable>
    <ScalarVariable name="desired.position[2]" valueReference="265" description="desired object position p_ed, world (used unless trajectory.use_builtin); starts at the object&apos;s home position [2]" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.position[3]" valueReference="266" description="desired object position p_ed, world (used unless trajectory.use_builtin); starts at the object&apos;s home position [3]" causality="input" variability="continuous">
      <Real unit="m" start="0.5000000000000762"/>
    </ScalarVariable>
    <ScalarVariable name="desired.quaternion[1]" valueReference="267" description="desired object orientation Q_ed (w, x, y, z), world; normalised by the controller, either sign (norm must be in [0.5, 2]); starts at the object&apos;s home orientation [1]" causality="input" variability="continuous">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.quaternion[2]" valueReference="268" description="desired object orientation Q_ed (w, x, y, z), world; normalised by the controller, either sign (norm must be in [0.5, 2]); starts at the object&apos;s home orientation [2]" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.quaternion[3]" valueReference="269" description="desired object orientation Q_ed (w, x, y, z), world; normalised by the controller, either sign (norm must be in [0.5, 2]); starts at the object&apos;s home orientation [3]" causality="input" variability="continuous">
      <Real unit="1" start="2.017830347256222e-14"/>
    </ScalarVariable>
    <ScalarVariable name="desired.quaternion[4]" valueReference="270" description="desired object orientation Q_ed (w, x, y, z), world; normalised by the controller, either sign (norm must be in [0.5, 2]); starts at the object&apos;s home orientation [4]" causality="input" variability="continuous">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.velocity[1]" valueReference="271" description="desired object linear velocity, world [1]" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.velocity[2]" valueReference="272" description="desired object linear velocity, world [2]" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.velocity[3]" valueReference="273" description="desired object linear velocity, world [3]" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.omega[1]" valueReference="274" description="desired object angular velocity, world [1]" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.omega[2]" valueReference="275" description="desired object angular velocity, world [2]" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.omega[3]" valueReference="276" description="desired object angular velocity, world [3]" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.acceleration[1]" valueReference="277" description="desired object linear acceleration, world [1]" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.acceleration[2]" valueReference="278" description="desired object linear acceleration, world [2]" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.acceleration[3]" valueReference="279" description="desired object linear acceleration, world [3]" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.angular_acceleration[1]" valueReference="280" description="desired object angular acceleration, world [1]" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.angular_acceleration[2]" valueReference="281" description="desired object angular acceleration, world [2]" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="desired.angular_acceleration[3]" valueReference="282" description="desired object angular acceleration, world [3]" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.position[1]" valueReference="283" description="object origin from the arms&apos; kinematics (average over the arms of p_k + R_k s_k), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position[2]" valueReference="284" description="object origin from the arms&apos; kinematics (average over the arms of p_k + R_k s_k), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position[3]" valueReference="285" description="object origin from the arms&apos; kinematics (average over the arms of p_k + R_k s_k), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[1]" valueReference="286" description="object orientation from the arms&apos; kinematics (w, x, y, z), world, sign-continuous [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[2]" valueReference="287" description="object orientation from the arms&apos; kinematics (w, x, y, z), world, sign-continuous [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[3]" valueReference="288" description="object orientation from the arms&apos; kinematics (w, x, y, z), world, sign-continuous [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[4]" valueReference="289" description="object orientation from the arms&apos; kinematics (w, x, y, z), world, sign-continuous [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.velocity[1]" valueReference="290" description="object linear velocity from the arms&apos; kinematics, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.velocity[2]" valueReference="291" description="object linear velocity from the arms&apos; kinematics, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.velocity[3]" valueReference="292" description="object linear velocity from the arms&apos; kinematics, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.omega[1]" valueReference="293" description="object angular velocity from the arms&apos; kinematics, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.omega[2]" valueReference="294" description="object angular velocity from the arms&apos; kinematics, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.omega[3]" valueReference="295" description="object angular velocity from the arms&apos; kinematics, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.position[1]" valueReference="296" description="desired object position in use (input or built-in trajectory), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.position[2]" valueReference="297" description="desired object position in use (input or built-in trajectory), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.position[3]" valueReference="298" description="desired object position in use (input or built-in trajectory), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.quaternion[1]" valueReference="299" description="desired object orientation in use (w, x, y, z), world, sign-continuous [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.quaternion[2]" valueReference="300" description="desired object orientation in use (w, x, y, z), world, sign-continuous [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.quaternion[3]" valueReference="301" description="desired object orientation in use (w, x, y, z), world, sign-continuous [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.desired.quaternion[4]" valueReference="302" description="desired object orientation in use (w, x, y, z), world, sign-continuous [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.position[1]" valueReference="303" description="object reference p_er after the object impedance (eq. 24; = desired without it), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.position[2]" valueReference="304" description="object reference p_er after the object impedance (eq. 24; = desired without it), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.position[3]" valueReference="305" description="object reference p_er after the object impedance (eq. 24; = desired without it), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.quaternion[1]" valueReference="306" description="object reference Q_er after the object impedance (w, x, y, z), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.quaternion[2]" valueReference="307" description="object reference Q_er after the object impedance (w, x, y, z), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.quaternion[3]" valueReference="308" description="object reference Q_er after the object impedance (w, x, y, z), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.reference.quaternion[4]" valueReference="309" description="object reference Q_er after the object impedance (w, x, y, z), world [4]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.force[1]" valueReference="310" description="h_e = W h: force the arms apply to the object (eq. 4), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.force[2]" valueReference="311" description="h_e = W h: force the arms apply to the object (eq. 4), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.force[3]" valueReference="312" description="h_e = W h: force the arms apply to the object (eq. 4), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.torque[1]" valueReference="313" description="h_e = W h: moment the arms apply to the object about its origin, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.torque[2]" valueReference="314" description="h_e = W h: moment the arms apply to the object about its origin, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="object.wrench.torque[3]" valueReference="315" description="h_e = W h: moment the arms apply to the object about its origin, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position_error[1]" valueReference="316" description="p_ed - p_e (desired minus measured), world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position_error[2]" valueReference="317" description="p_ed - p_e (desired minus measured), world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position_error[3]" valueReference="318" description="p_ed - p_e (desired minus measured), world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.orientation_error[1]" valueReference="319" description="R_e eps_{ed,e}, world [1]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.orientation_error[2]" valueReference="320" description="R_e eps_{ed,e}, world [2]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.orientation_error[3]" valueReference="321" description="R_e eps_{ed,e}, world [3]" causality="output" variability="discrete" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.angle_error" valueReference="322" description="rotation angle between the desired and the measured object frames" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="323" description="status bits: 1 fault active, 2 non-finite joint state, 4 joint state out of range, 8 invalid wrench, 16 invalid trajectory, 32 near singular, 64 torque saturated, 128 rate limited, 256 sensor frozen, 512 numerical failure, 1024 recovering, 2048 bad input shape, 4096 an impedance displacement at impedance_limits, 8192 a numerical failure recurred on resuming: safe torque latched until reset" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="fault_phase" valueReference="324" description="fault policy phase: 0 normal, 1 hold the last torque, 2 ramp to the safe torque, 3 safe torque (gravity compensation and damping), 4 recovering" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="325" description="0 positional (eq. 12), 1 object impedance (eqs. 20-25), 2 internal-force impedance (eqs. 26-28), 3 both" causality="parameter" variability="fixed">
      <Integer min="0" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="control_period" valueReference="326" description="control period h: the control law runs at t0 + k h" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-6" max="1.0" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="327" description="gravity acceleration in the world [1]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="328" description="gravity acceleration in the world [2]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="329" description="gravity acceleration in the world [3]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.use_builtin" valueReference="330" description="follow the built-in quintic waypoint trajectory instead of the desired.* inputs (tunable)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start_time" valueReference="331" description="time at which the first waypoint segment starts" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start_measured" valueReference="332" description="start at the object pose the arms&apos; kinematics give at the first control step (else trajectory.start.xyz/rpy)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.xyz[1]" valueReference="333" description="start position of the trajectory, world (unless start_measured) [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.xyz[2]" valueReference="334" description="start position of the trajectory, world (unless start_measured) [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.xyz[3]" valueReference="335" description="start position of the trajectory, world (unless start_measured) [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.rpy[1]" valueReference="336" description="start orientation of the trajectory, roll-pitch-yaw, world (unless start_measured) [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.rpy[2]" valueReference="337" description="start orientation of the trajectory, roll-pitch-yaw, world (unless start_measured) [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.start.rpy[3]" valueReference="338" description="start orientation of the trajectory, roll-pitch-yaw, world (unless start_measured) [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.relative" valueReference="339" description="waypoints are offsets from the start pose (position added, rotation applied in the world frame)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.xyz[1]" valueReference="340" description="goal position of segment 1 (offset from the start if relative), world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.xyz[2]" valueReference="341" description="goal position of segment 1 (offset from the start if relative), world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="-0.05"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.xyz[3]" valueReference="342" description="goal position of segment 1 (offset from the start if relative), world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.rpy[1]" valueReference="343" description="goal orientation of segment 1 (rotation of the start if relative), roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.rpy[2]" valueReference="344" description="goal orientation of segment 1 (rotation of the start if relative), roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.rpy[3]" valueReference="345" description="goal orientation of segment 1 (rotation of the start if relative), roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint1.duration" valueReference="346" description="duration of quintic segment 1 (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.xyz[1]" valueReference="347" description="goal position of segment 2 (offset from the start if relative), world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.xyz[2]" valueReference="348" description="goal position of segment 2 (offset from the start if relative), world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.xyz[3]" valueReference="349" description="goal position of segment 2 (offset from the start if relative), world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.rpy[1]" valueReference="350" description="goal orientation of segment 2 (rotation of the start if relative), roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.rpy[2]" valueReference="351" description="goal orientation of segment 2 (rotation of the start if relative), roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.rpy[3]" valueReference="352" description="goal orientation of segment 2 (rotation of the start if relative), roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint2.duration" valueReference="353" description="duration of quintic segment 2 (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.xyz[1]" valueReference="354" description="goal position of segment 3 (offset from the start if relative), world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.xyz[2]" valueReference="355" description="goal position of segment 3 (offset from the start if relative), world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.xyz[3]" valueReference="356" description="goal position of segment 3 (offset from the start if relative), world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.rpy[1]" valueReference="357" description="goal orientation of segment 3 (rotation of the start if relative), roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.rpy[2]" valueReference="358" description="goal orientation of segment 3 (rotation of the start if relative), roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.rpy[3]" valueReference="359" description="goal orientation of segment 3 (rotation of the start if relative), roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint3.duration" valueReference="360" description="duration of quintic segment 3 (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.xyz[1]" valueReference="361" description="goal position of segment 4 (offset from the start if relative), world [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.xyz[2]" valueReference="362" description="goal position of segment 4 (offset from the start if relative), world [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.xyz[3]" valueReference="363" description="goal position of segment 4 (offset from the start if relative), world [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.rpy[1]" valueReference="364" description="goal orientation of segment 4 (rotation of the start if relative), roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.rpy[2]" valueReference="365" description="goal orientation of segment 4 (rotation of the start if relative), roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.rpy[3]" valueReference="366" description="goal orientation of segment 4 (rotation of the start if relative), roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory.waypoint4.duration" valueReference="367" description="duration of quintic segment 4 (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.hold_periods" valueReference="368" description="invalid inputs: periods the last torque is held" causality="parameter" variability="fixed">
      <Integer min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="fault.ramp_time" valueReference="369" description="duration of the ramp to the safe torque and of the blend back on recovery (&gt;= 0)" causality="parameter" variability="fixed">
      <Real unit="s" min="-1000000.0" max="1000000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fault.recovery_periods" valueReference="370" description="consecutive valid periods before control resumes (&gt;= 1)" causality="parameter" variability="fixed">
      <Integer min="0" max="1000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="fault.safe_damping" valueReference="371" description="joint damping of the safe torque (&gt;= 0)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.position_margin" valueReference="372" description="a joint angle this far outside its limits is absurd (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="fault.velocity_factor" valueReference="373" description="a joint speed above this multiple of the URDF limit is absurd (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.max_force" valueReference="374" description="a measured force above this norm is absurd (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.max_moment" valueReference="375" description="a measured moment above this norm is absurd (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="N.m" min="-1000000.0" max="1000000.0" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="fault.frozen_periods" valueReference="376" description="bit-identical wrench readings before a sensor counts as frozen (0: off)" causality="parameter" variability="fixed">
      <Integer min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="object.mass" valueReference="377" description="object mass m_e (&gt; 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[1,1]" valueReference="378" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.01125"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[1,2]" valueReference="379" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[1,3]" valueReference="380" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[2,1]" valueReference="381" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[2,2]" valueReference="382" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.028125"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[2,3]" valueReference="383" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[3,1]" valueReference="384" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[3,2]" valueReference="385" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.inertia[3,3]" valueReference="386" description="object inertia J_e about its origin (centre of mass), object frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.028125"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[1,1]" valueReference="387" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="900.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[1,2]" valueReference="388" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[1,3]" valueReference="389" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[2,1]" valueReference="390" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[2,2]" valueReference="391" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="900.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[2,3]" valueReference="392" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[3,1]" valueReference="393" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[3,2]" valueReference="394" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_pos[3,3]" valueReference="395" description="inner-loop position gain k_Pp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="900.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[1,1]" valueReference="396" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[1,2]" valueReference="397" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[1,3]" valueReference="398" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[2,1]" valueReference="399" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[2,2]" valueReference="400" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[2,3]" valueReference="401" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[3,1]" valueReference="402" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[3,2]" valueReference="403" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_pos[3,3]" valueReference="404" description="inner-loop velocity gain k_Vp (eq. 10), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[1,1]" valueReference="405" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="1800.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[1,2]" valueReference="406" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[1,3]" valueReference="407" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[2,1]" valueReference="408" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[2,2]" valueReference="409" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="1800.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[2,3]" valueReference="410" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[3,1]" valueReference="411" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[3,2]" valueReference="412" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kp_ori[3,3]" valueReference="413" description="inner-loop orientation gain k_Peps on eps = sin(theta/2) r (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="-10000000000.0" max="10000000000.0" start="1800.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[1,1]" valueReference="414" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[1,2]" valueReference="415" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[1,3]" valueReference="416" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[2,1]" valueReference="417" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[2,2]" valueReference="418" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[2,3]" valueReference="419" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[3,1]" valueReference="420" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[3,2]" valueReference="421" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="inner_loop.kv_ori[3,3]" valueReference="422" description="inner-loop angular velocity gain k_Veps (eq. 11), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1/s" min="-100000.0" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.sigma_threshold" valueReference="423" description="smallest singular value of J below which damped least squares starts (&gt; 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="singularity.max_damping" valueReference="424" description="damped-least-squares lambda^2 at sigma_min = 0, units of J M^-1 J^T (&gt; 0) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.alpha_p" valueReference="425" description="impedance mass alpha_p m_e (eq. 22); alpha_p &gt; 1 - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.alpha_eps" valueReference="426" description="impedance inertia alpha_eps J_e (eq. 23); alpha_eps &gt; 1 - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[1,1]" valueReference="427" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[1,2]" valueReference="428" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[1,3]" valueReference="429" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[2,1]" valueReference="430" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[2,2]" valueReference="431" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[2,3]" valueReference="432" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[3,1]" valueReference="433" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[3,2]" valueReference="434" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_p[3,3]" valueReference="435" description="object impedance damping D_pe (eq. 22), world (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.principal[1]" valueReference="436" description="object impedance stiffness K_pe (eq. 22): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.principal[2]" valueReference="437" description="object impedance stiffness K_pe (eq. 22): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.principal[3]" valueReference="438" description="object impedance stiffness K_pe (eq. 22): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[1,1]" valueReference="439" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[1,2]" valueReference="440" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[1,3]" valueReference="441" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[2,1]" valueReference="442" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[2,2]" valueReference="443" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[2,3]" valueReference="444" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[3,1]" valueReference="445" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[3,2]" valueReference="446" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_p.axes[3,3]" valueReference="447" description="object impedance stiffness K_pe (eq. 22): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[1,1]" valueReference="448" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="7.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[1,2]" valueReference="449" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[1,3]" valueReference="450" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[2,1]" valueReference="451" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[2,2]" valueReference="452" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="7.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[2,3]" valueReference="453" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[3,1]" valueReference="454" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[3,2]" valueReference="455" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.damping_eps[3,3]" valueReference="456" description="object impedance rotational damping D_epse (eq. 23), reference frame (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="7.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.principal[1]" valueReference="457" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.principal[2]" valueReference="458" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.principal[3]" valueReference="459" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="30.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[1,1]" valueReference="460" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[1,2]" valueReference="461" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[1,3]" valueReference="462" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[2,1]" valueReference="463" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[2,2]" valueReference="464" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[2,3]" valueReference="465" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[3,1]" valueReference="466" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[3,2]" valueReference="467" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object_impedance.stiffness_eps.axes[3,3]" valueReference="468" description="object impedance rotational stiffness K_epse (eqs. 16-18, 23): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[1,1]" valueReference="469" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[1,2]" valueReference="470" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[1,3]" valueReference="471" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[2,1]" valueReference="472" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[2,2]" valueReference="473" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[2,3]" valueReference="474" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[3,1]" valueReference="475" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[3,2]" valueReference="476" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_p[3,3]" valueReference="477" description="internal impedance mass M_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="kg" min="-100000.0" max="100000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[1,1]" valueReference="478" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[1,2]" valueReference="479" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[1,3]" valueReference="480" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[2,1]" valueReference="481" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[2,2]" valueReference="482" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[2,3]" valueReference="483" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[3,1]" valueReference="484" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[3,2]" valueReference="485" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_p[3,3]" valueReference="486" description="internal impedance damping D_pI (eq. 26) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="-100000000.0" max="100000000.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.principal[1]" valueReference="487" description="internal impedance stiffness K_pI (eq. 26): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.principal[2]" valueReference="488" description="internal impedance stiffness K_pI (eq. 26): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.principal[3]" valueReference="489" description="internal impedance stiffness K_pI (eq. 26): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N/m" min="-1000000000.0" max="1000000000.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[1,1]" valueReference="490" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[1,2]" valueReference="491" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[1,3]" valueReference="492" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[2,1]" valueReference="493" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[2,2]" valueReference="494" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[2,3]" valueReference="495" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[3,1]" valueReference="496" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[3,2]" valueReference="497" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_p.axes[3,3]" valueReference="498" description="internal impedance stiffness K_pI (eq. 26): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[1,1]" valueReference="499" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[1,2]" valueReference="500" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[1,3]" valueReference="501" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[2,1]" valueReference="502" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[2,2]" valueReference="503" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[2,3]" valueReference="504" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[3,1]" valueReference="505" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[3,2]" valueReference="506" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.mass_eps[3,3]" valueReference="507" description="internal impedance inertia M_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="kg.m2" min="-100000.0" max="100000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[1,1]" valueReference="508" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[1,2]" valueReference="509" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[1,3]" valueReference="510" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[2,1]" valueReference="511" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[2,2]" valueReference="512" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[2,3]" valueReference="513" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[3,1]" valueReference="514" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[3,2]" valueReference="515" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.damping_eps[3,3]" valueReference="516" description="internal impedance rotational damping D_epsI (eq. 27) (3x3, symmetric positive definite) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="-1000000.0" max="1000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.principal[1]" valueReference="517" description="internal impedance rotational stiffness K_epsI (eq. 27): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.principal[2]" valueReference="518" description="internal impedance rotational stiffness K_epsI (eq. 27): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.principal[3]" valueReference="519" description="internal impedance rotational stiffness K_epsI (eq. 27): principal stiffnesses gamma_1..3 (&gt; 0, eq. 17) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3]" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="-100000000.0" max="100000000.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[1,1]" valueReference="520" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[1,2]" valueReference="521" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[1,3]" valueReference="522" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [1,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[2,1]" valueReference="523" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[2,2]" valueReference="524" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[2,3]" valueReference="525" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [2,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[3,1]" valueReference="526" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,1]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[3,2]" valueReference="527" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,2]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="internal_impedance.stiffness_eps.axes[3,3]" valueReference="528" description="internal impedance rotational stiffness K_epsI (eq. 27): principal axes, row i = unit axis u_i (orthonormal, world frame) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error) [3,3]" causality="parameter" variability="tunable">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="limits.torque_rate" valueReference="529" description="torque-rate limit per joint (&gt; 0; inf = off) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="N.m/s" min="-1000000000.0" max="1000000000.0" start="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="limits.parameter_time_constant" valueReference="530" description="time constant of the first-order filter through which the gains and impedances (inner loop, object and internal impedance, null-space stiffness and damping) move to a value set while stepping, so that the torque does not jump; limits, switches, bias and posture take effect at once; 0 = immediate - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="s" min="0.0" max="60.0" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="observer.bandwidth" valueReference="531" description="bandwidth K_O of the disturbance observer that estimates eq. 8&apos;s d-hat (model error and joint friction; the measured wrench is excluded); 0 = off - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="1000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="impedance_limits.position" valueReference="532" description="largest |delta p| of the object and internal impedances&apos; displacement from the desired frame (&gt; 0, inf = no bound; status bit 4096 when it acts) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="m" min="0.0" max="1000.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="impedance_limits.velocity" valueReference="533" description="largest |d/dt delta p| of the object and internal impedances&apos; displacement from the desired frame (&gt; 0, inf = no bound; status bit 4096 when it acts) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="m/s" min="0.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="impedance_limits.angle" valueReference="534" description="largest rotation angle of the object and internal impedances&apos; displacement from the desired frame (&gt; 0, inf = no bound; status bit 4096 when it acts) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="rad" displayUnit="deg" min="0.0" max="1000.0" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="impedance_limits.angular_velocity" valueReference="535" description="largest |delta omega| of the object and internal impedances&apos; displacement from the desired frame (&gt; 0, inf = no bound; status bit 4096 when it acts) - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Real unit="rad/s" displayUnit="deg/s" min="0.0" max="1000.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensing.wrench_compensation" valueReference="536" description="add J^T h (the measured wrench) in eq. 8 - tunable: a value the controller rejects leaves every parameter as it was (fmi2Error)" causality="parameter" variability="tunable">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="sensing.joint_torque_bandwidth" valueReference="537" description="bandwidth K_W of the external-torque observer of the arms with sensing.source = 1" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="deg/s" min="0.001" max="1000.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensing.joint_torque_tare" valueReference="538" description="an arm with sensing.source = 1 takes its first joint torques as those that hold the object at rest (tares the link-model error at the start posture)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="sensing.internal_compensation" valueReference="539" description="part of h_k compensated in eq. 8: 0 always the whole wrench, 1 never the internal part h_Ik (only h_Mk = h_k - h_Ik), 2 the whole wrench only with the internal-force impedance (modes 2, 3); compensating h_Ik without the internal impedance leaves the internal force unbounded" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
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
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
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
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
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
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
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
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
