<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written for delayed/delayed.c (interpolates inputs to order 2): dx/dt = u, a = w t, for the delay-accuracy
     tests (master/tests/delay_accuracy.rs). Real value references 0..6. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="DelayedInterp"
  guid="{b5d9f3e2-6a1c-4e7b-8d20-9c4a1f6e3b57}"
  description="dx/dt = u; a = w t (interpolates inputs to order 2)"
  generationTool="hand-written"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="DelayedInterp"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="2"
    canGetAndSetFMUstate="false"
    canSerializeFMUstate="false"/>
  <UnitDefinitions>
    <Unit name="rad"/>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="1e-3"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="calculated" description="the integrated input">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="dx" valueReference="1" causality="output" variability="continuous" initial="calculated" description="der(x) = u">
      <Real derivative="1"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="2" causality="output" variability="continuous" initial="calculated" description="angle w t">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="da" valueReference="3" causality="output" variability="continuous" initial="calculated" description="der(a) = w">
      <Real unit="rad/s" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="4" causality="input" variability="continuous" description="the rate of x">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="5" causality="parameter" variability="fixed" description="x at the start">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="6" causality="parameter" variability="fixed" description="angular speed">
      <Real start="1" unit="rad/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
