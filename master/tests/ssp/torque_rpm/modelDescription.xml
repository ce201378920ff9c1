<?xml version="1.0" encoding="UTF-8"?>
<!-- master/tests/third_party's TorqueSource (the same C, built from ../../third_party/torque_source.c)
     with its input w declared in rpm: a fixture for the SSP unit conversion of a connection
     (master/tests/ssp.rs). The model takes the number it is given; the test checks only that
     the master hands it omega converted from rad/s to rpm. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="TorqueSource"
  guid="{6a0c55e2-3f4b-4c1e-9d0a-7b2f3e1c9a41}"
  description="Rotary load with a first-order torque lag: dT/dt = (-c*w - T)/tau (RK4, n_sub substeps per step)"
  author="drillcosim tests"
  version="1.0"
  generationTool="hand-written"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="TorqueSource"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="false"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="false"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rpm">
      <BaseUnit s="-1" rad="1" factor="0.10471975511965977"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Refused calls and failures"/>
    <Category name="logCalls" description="Every FMI function call (with loggingOn)"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>

  <ModelVariables>
    <!-- 1 -->
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"
                    description="Simulation time">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- 2 -->
    <ScalarVariable name="w" valueReference="1" causality="input" variability="continuous"
                    description="Speed of the driving shaft">
      <Real unit="rpm" start="0"/>
    </ScalarVariable>
    <!-- 3 -->
    <ScalarVariable name="T" valueReference="2" causality="output" variability="continuous"
                    initial="calculated"
                    description="Load torque on the shaft (the lag state; T0 at the start)">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- 4 -->
    <ScalarVariable name="P" valueReference="3" causality="output" variability="continuous"
                    initial="calculated" description="Power of the load torque on the shaft, T*w">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- 5 -->
    <ScalarVariable name="c" valueReference="4" causality="parameter" variability="fixed"
                    initial="exact" description="Viscous coefficient of the load">
      <Real unit="N.m.s/rad" start="0.5" min="0"/>
    </ScalarVariable>
    <!-- 6 -->
    <ScalarVariable name="tau" valueReference="5" causality="parameter" variability="fixed"
                    initial="exact" description="Time constant of the torque lag">
      <Real unit="s" start="0.05" min="1e-9"/>
    </ScalarVariable>
    <!-- 7 -->
    <ScalarVariable name="T0" valueReference="6" causality="parameter" variability="fixed"
                    initial="exact" description="Initial torque">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- 8 -->
    <ScalarVariable name="n_sub" valueReference="0" causality="parameter" variability="fixed"
                    initial="exact" description="RK4 substeps per communication step">
      <Integer start="8" min="1" max="10000"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies="2" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="7" dependenciesKind="dependent"/>
      <Unknown index="4" dependencies="2 7" dependenciesKind="dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
