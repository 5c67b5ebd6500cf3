<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="MultiArmPlant"
  guid="{3718e1ff-4a9f-ccb2-2fb9-27252036a849}"
  description="2 arms grasping one rigid object through stiff spring-dampers, with a compliant plate"
  author="tandem contributors"
  version="0.1.0"
  license="Apache-2.0"
  generationTool="tandem 0.1.0 (Rust FMI 2.0 layer)"
  generationDateAndTime="2026-12-22T13:42:23Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="MultiArmPlant"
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="arm1.tau[1]" valueReference="0" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[2]" valueReference="1" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="N.m" start="-62.38754561312717"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[3]" valueReference="2" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="N.m" start="-0.4725868638242452"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[4]" valueReference="3" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="N.m" start="27.683911394416135"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[5]" valueReference="4" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="N.m" start="-0.6083866435489323"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[6]" valueReference="5" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="N.m" start="-3.0536568000000006"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.tau[7]" valueReference="6" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[1]" valueReference="7" description="angle of joint iiwa_joint_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[2]" valueReference="8" description="angle of joint iiwa_joint_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[3]" valueReference="9" description="angle of joint iiwa_joint_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[4]" valueReference="10" description="angle of joint iiwa_joint_4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[5]" valueReference="11" description="angle of joint iiwa_joint_5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[6]" valueReference="12" description="angle of joint iiwa_joint_6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q[7]" valueReference="13" description="angle of joint iiwa_joint_7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[1]" valueReference="14" description="velocity of joint iiwa_joint_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[2]" valueReference="15" description="velocity of joint iiwa_joint_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[3]" valueReference="16" description="velocity of joint iiwa_joint_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[4]" valueReference="17" description="velocity of joint iiwa_joint_4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[5]" valueReference="18" description="velocity of joint iiwa_joint_5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[6]" valueReference="19" description="velocity of joint iiwa_joint_6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.dq[7]" valueReference="20" description="velocity of joint iiwa_joint_7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.force[1]" valueReference="21" description="wrist force sensor: force of the flange on the object (of the object on the flange with sensor_negate), sensor frame [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.force[2]" valueReference="22" description="wrist force sensor: force of the flange on the object (of the object on the flange with sensor_negate), sensor frame [2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.force[3]" valueReference="23" description="wrist force sensor: force of the flange on the object (of the object on the flange with sensor_negate), sensor frame [3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.torque[1]" valueReference="24" description="wrist torque sensor: moment of the flange on the object about the sensor origin, sensor frame [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.torque[2]" valueReference="25" description="wrist torque sensor: moment of the flange on the object about the sensor origin, sensor frame [2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.ft.torque[3]" valueReference="26" description="wrist torque sensor: moment of the flange on the object about the sensor origin, sensor frame [3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q0[1]" valueReference="27" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_1" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.96705972839" max="2.96705972839" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q0[2]" valueReference="28" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_2" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.09439510239" max="2.09439510239" start="0.5885166316724085"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q0[3]" valueReference="29" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_3" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.96705972839" max="2.96705972839" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q0[4]" valueReference="30" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_4" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.09439510239" max="2.09439510239" start="-1.533061181517803"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q0[5]" valueReference="31" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_5" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.96705972839" max="2.96705972839" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q0[6]" valueReference="32" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_6" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.09439510239" max="2.09439510239" start="-0.5507814863952746"/>
    </ScalarVariable>
    <ScalarVariable name="arm1.q0[7]" valueReference="33" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_7" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.05432619099" max="3.05432619099" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[1]" valueReference="34" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_1" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[2]" valueReference="35" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_2" causality="input" variability="continuous">
      <Real unit="N.m" start="-62.387545613127195"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[3]" valueReference="36" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_3" causality="input" variability="continuous">
      <Real unit="N.m" start="-0.4725868638242455"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[4]" valueReference="37" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_4" causality="input" variability="continuous">
      <Real unit="N.m" start="27.68391139441614"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[5]" valueReference="38" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_5" causality="input" variability="continuous">
      <Real unit="N.m" start="-0.6083866435489321"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[6]" valueReference="39" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_6" causality="input" variability="continuous">
      <Real unit="N.m" start="-3.0536568000000006"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.tau[7]" valueReference="40" description="applied torque (starts at the torque that holds the object at rest at q0) of joint iiwa_joint_7" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[1]" valueReference="41" description="angle of joint iiwa_joint_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[2]" valueReference="42" description="angle of joint iiwa_joint_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[3]" valueReference="43" description="angle of joint iiwa_joint_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[4]" valueReference="44" description="angle of joint iiwa_joint_4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[5]" valueReference="45" description="angle of joint iiwa_joint_5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[6]" valueReference="46" description="angle of joint iiwa_joint_6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q[7]" valueReference="47" description="angle of joint iiwa_joint_7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[1]" valueReference="48" description="velocity of joint iiwa_joint_1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[2]" valueReference="49" description="velocity of joint iiwa_joint_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[3]" valueReference="50" description="velocity of joint iiwa_joint_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[4]" valueReference="51" description="velocity of joint iiwa_joint_4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[5]" valueReference="52" description="velocity of joint iiwa_joint_5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[6]" valueReference="53" description="velocity of joint iiwa_joint_6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.dq[7]" valueReference="54" description="velocity of joint iiwa_joint_7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.force[1]" valueReference="55" description="wrist force sensor: force of the flange on the object (of the object on the flange with sensor_negate), sensor frame [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.force[2]" valueReference="56" description="wrist force sensor: force of the flange on the object (of the object on the flange with sensor_negate), sensor frame [2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.force[3]" valueReference="57" description="wrist force sensor: force of the flange on the object (of the object on the flange with sensor_negate), sensor frame [3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.torque[1]" valueReference="58" description="wrist torque sensor: moment of the flange on the object about the sensor origin, sensor frame [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.torque[2]" valueReference="59" description="wrist torque sensor: moment of the flange on the object about the sensor origin, sensor frame [2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.ft.torque[3]" valueReference="60" description="wrist torque sensor: moment of the flange on the object about the sensor origin, sensor frame [3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q0[1]" valueReference="61" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_1" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.96705972839" max="2.96705972839" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q0[2]" valueReference="62" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_2" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.09439510239" max="2.09439510239" start="0.588516631672409"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q0[3]" valueReference="63" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_3" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.96705972839" max="2.96705972839" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q0[4]" valueReference="64" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_4" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.09439510239" max="2.09439510239" start="-1.533061181517803"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q0[5]" valueReference="65" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_5" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.96705972839" max="2.96705972839" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q0[6]" valueReference="66" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_6" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-2.09439510239" max="2.09439510239" start="-0.5507814863952751"/>
    </ScalarVariable>
    <ScalarVariable name="arm2.q0[7]" valueReference="67" description="initial angle (the grasp starts unstrained at it, or preloaded with grasp.preload) of joint iiwa_joint_7" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-3.05432619099" max="3.05432619099" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.mass" valueReference="68" description="object mass (at least 1 g)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.001" max="100000.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.xyz0[1]" valueReference="69" description="initial object position [1]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.xyz0[2]" valueReference="70" description="initial object position [2]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.xyz0[3]" valueReference="71" description="initial object position [3]" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000.0" max="1000.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="object.rpy0[1]" valueReference="72" description="initial object orientation, roll-pitch-yaw [1]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.rpy0[2]" valueReference="73" description="initial object orientation, roll-pitch-yaw [2]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="object.rpy0[3]" valueReference="74" description="initial object orientation, roll-pitch-yaw [3]" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-1000.0" max="1000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="grasp.stiffness" valueReference="75" description="translational stiffness of each grasp (at least 1 N/m: the preload sag f/k stays finite)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1.0" max="1000000000.0" start="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="grasp.damping" valueReference="76" description="translational damping of each grasp" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="100000000.0" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="grasp.angular_stiffness" valueReference="77" description="rotational stiffness of each grasp (at least 0.01 N.m/rad)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="0.01" max="100000000.0" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="grasp.angular_damping" valueReference="78" description="rotational damping of each grasp" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0.0" max="1000000.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_substep" valueReference="79" description="largest integration substep (semi-implicit Euler)" causality="parameter" variability="fixed">
      <Real unit="s" min="1e-7" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[1]" valueReference="80" description="gravity acceleration in the world [1]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[2]" valueReference="81" description="gravity acceleration in the world [2]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity[3]" valueReference="82" description="gravity acceleration in the world [3]" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100.0" max="100.0" start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="object.position[1]" valueReference="83" description="object centre of mass, world [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position[2]" valueReference="84" description="object centre of mass, world [2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.position[3]" valueReference="85" description="object centre of mass, world [3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[1]" valueReference="86" description="object orientation, unit quaternion (w, x, y, z), w &gt;= 0 [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[2]" valueReference="87" description="object orientation, unit quaternion (w, x, y, z), w &gt;= 0 [2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[3]" valueReference="88" description="object orientation, unit quaternion (w, x, y, z), w &gt;= 0 [3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.quaternion[4]" valueReference="89" description="object orientation, unit quaternion (w, x, y, z), w &gt;= 0 [4]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="object.velocity[1]" valueReference="90" description="object centre-of-mass velocity, world [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.velocity[2]" valueReference="91" description="object centre-of-mass velocity, world [2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.velocity[3]" valueReference="92" description="object centre-of-mass velocity, world [3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.omega[1]" valueReference="93" description="object angular velocity, world [1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.omega[2]" valueReference="94" description="object angular velocity, world [2]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="object.omega[3]" valueReference="95" description="object angular velocity, world [3]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="plate.x" valueReference="96" description="plate slide displacement along its direction (0 without a plate)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="plate.contact_force" valueReference="97" description="total normal force of the object on the plate" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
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
      <Unknown index="98" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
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
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
