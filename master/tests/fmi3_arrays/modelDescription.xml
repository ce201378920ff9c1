<?xml version="1.0" encoding="UTF-8"?>
<!-- A hand-written FMI 3.0 Co-Simulation FMU for the master's FMI 3.0 import test: arrays sized
     by a structural parameter, Int32 and Boolean outputs. x' = k .* (u + w) per element (exact
     over a step with held inputs), y = x; n (UInt64, 1 ... 16) set in configuration mode. -->
<fmiModelDescription fmiVersion="3.0" modelName="Arrays3" instantiationToken="{arrays3-test-0001}" description="x' = k .* (u + w) on n elements (n a structural parameter, 3 by default)" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Arrays3" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <UInt64 name="n" valueReference="6" causality="structuralParameter" variability="fixed" start="3" min="1" max="16" description="elements of u, k, y"/>
    <Float64 name="u" valueReference="1" causality="input" start="0 0 0" unit="m">
      <Dimension valueReference="6"/>
    </Float64>
    <Float64 name="k" valueReference="2" causality="parameter" variability="fixed" start="1 2 3">
      <Dimension valueReference="6"/>
    </Float64>
    <Float64 name="y" valueReference="3" causality="output" unit="m">
      <Dimension valueReference="6"/>
    </Float64>
    <Int32 name="steps" valueReference="4" causality="output" variability="discrete"/>
    <Boolean name="positive" valueReference="5" causality="output" variability="discrete"/>
    <Float64 name="sum" valueReference="7" causality="output"/>
    <Float64 name="w" valueReference="8" causality="input" start="0" unit="m" description="added to every element of u"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3"/>
    <Output valueReference="4"/>
    <Output valueReference="5"/>
    <Output valueReference="7"/>
  </ModelStructure>
</fmiModelDescription>
