<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Duffing" guid="{4a17b3bf-d429-c67b-c542-9fc3dda065e8}" description="Forced damped Duffing oscillator x'' + delta x' + alpha x + beta x^3 = F cos(phi), phi' = omega: the bistable reference of continuation sweeps" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Duffing" completedIntegratorStepNotNeeded="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Duffing" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="100.0" tolerance="1e-8" stepSize="0.05"/>
  <ModelVariables>
    <!-- index 1 --><ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent"><Real unit="s"/></ScalarVariable>
    <!-- index 2 --><ScalarVariable name="delta" valueReference="1" description="Damping delta (x'' + delta x' + ...). Default 0.1: a 5 % damping ratio, a wide bistable band" causality="parameter" variability="fixed"><Real start="0.1" min="0.0" max="1000.0"/></ScalarVariable>
    <!-- index 3 --><ScalarVariable name="alpha" valueReference="2" description="Linear stiffness alpha (natural frequency sqrt(alpha)). Default 1" causality="parameter" variability="fixed"><Real start="1.0" min="-1000.0" max="1000.0"/></ScalarVariable>
    <!-- index 4 --><ScalarVariable name="beta" valueReference="3" description="Cubic stiffness beta (&gt; 0 hardening). Default 1" causality="parameter" variability="fixed"><Real start="1.0" min="-1000.0" max="1000.0"/></ScalarVariable>
    <!-- index 5 --><ScalarVariable name="F" valueReference="4" description="Forcing amplitude F. Default 0.5: bistable for omega in about 1.44-2.20 (harmonic balance)" causality="parameter" variability="fixed"><Real start="0.5" min="0.0" max="1000.0"/></ScalarVariable>
    <!-- index 6 --><ScalarVariable name="omega" valueReference="5" description="Forcing frequency omega (rate of the phase state phi). Default 1.2: one periodic response" causality="input" variability="continuous"><Real start="1.2"/></ScalarVariable>
    <!-- index 7 --><ScalarVariable name="x" valueReference="6" description="Displacement x" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <!-- index 8 --><ScalarVariable name="v" valueReference="7" description="Velocity dx/dt" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <!-- index 9 --><ScalarVariable name="phi" valueReference="8" description="Forcing phase phi (d phi/dt = omega): a state so that a continuation sweep carries it" causality="output" variability="continuous" initial="exact"><Real start="0.0"/></ScalarVariable>
    <!-- index 10 --><ScalarVariable name="der(x)" valueReference="9" description="dx/dt" causality="local" variability="continuous" initial="calculated"><Real derivative="7"/></ScalarVariable>
    <!-- index 11 --><ScalarVariable name="der(v)" valueReference="10" description="Acceleration d2x/dt2" causality="local" variability="continuous" initial="calculated"><Real derivative="8"/></ScalarVariable>
    <!-- index 12 --><ScalarVariable name="der(phi)" valueReference="11" description="d phi/dt = omega" causality="local" variability="continuous" initial="calculated"><Real derivative="9"/></ScalarVariable>
    <!-- index 13 --><ScalarVariable name="forcing" valueReference="12" description="Forcing F cos(phi)" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <!-- index 14 --><ScalarVariable name="E" valueReference="13" description="Energy v^2/2 + alpha x^2/2 + beta x^4/4" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
    </Outputs>
    <Derivatives>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
