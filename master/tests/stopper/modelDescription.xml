<?xml version="1.0" encoding="UTF-8"?>
<!-- Hand-written for stopper.c: a third-party style FMU that ends the simulation itself
     (master/tests/fmu_requests_stop.rs). Value references per type: Real 0..2, Integer 0..2, Boolean 0..1, String 0..1. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Stopper"
  guid="{3f1d2c4b-7a58-4e0f-9b6c-2d8e1a5f7c30}"
  description="x' = rate; at stop_at the FMU terminates, discards, pends or fails (behaviour)"
  generationTool="hand-written"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="Stopper"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    canGetAndSetFMUstate="false"
    canSerializeFMUstate="false"/>
  <UnitDefinitions>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.1"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact" description="x = rate t">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rate" valueReference="1" causality="parameter" variability="fixed" description="dx/dt">
      <Real start="1" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="stop_at" valueReference="2" causality="parameter" variability="fixed" description="time at which behaviour strikes">
      <Real start="9.05" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="behaviour" valueReference="0" causality="parameter" variability="fixed" description="0 terminate, 1 discard, 2 pending, 3 error">
      <Integer start="0" min="0" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="count" valueReference="1" causality="output" variability="discrete" initial="calculated" description="steps completed + base">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="base" valueReference="2" causality="input" variability="discrete" description="added to count">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="done" valueReference="0" causality="output" variability="discrete" initial="calculated" description="the FMU has asked to terminate (while armed)">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="armed" valueReference="1" causality="input" variability="discrete" description="done is reported only while armed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="0" causality="input" variability="discrete" description="text that message starts with">
      <String start="none"/>
    </ScalarVariable>
    <ScalarVariable name="message" valueReference="1" causality="output" variability="discrete" initial="calculated" description="label, a space and count">
      <String/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1"/>
      <Unknown index="5"/>
      <Unknown index="7"/>
      <Unknown index="10"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="7"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
