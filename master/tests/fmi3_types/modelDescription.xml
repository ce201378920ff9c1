<?xml version="1.0" encoding="UTF-8"?>
<!-- A hand-written FMI 3.0 Co-Simulation FMU for the master's test of FMI 3.0's numeric types:
     every integer width and Float32 passed through (output = input), a Float32 array, a Float64
     sum of all inputs, a UInt64 constant beyond 2^53, a Binary output, and a byte read at
     instantiation from resources/data.txt under the resourcePath the importer gives. -->
<fmiModelDescription fmiVersion="3.0" modelName="Widths3" instantiationToken="{widths3-test-0001}" description="FMI 3.0 numeric types passed through" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Widths3" canHandleVariableCommunicationStepSize="true"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float32 name="f" valueReference="1" causality="input" start="0.5" unit="m"/>
    <Float32 name="g" valueReference="2" causality="output" unit="m" description="f and 2 f">
      <Dimension start="2"/>
    </Float32>
    <Int8 name="i8" valueReference="3" causality="input" start="0"/>
    <Int8 name="o_i8" valueReference="4" causality="output"/>
    <UInt8 name="u8" valueReference="5" causality="input" start="0"/>
    <UInt8 name="o_u8" valueReference="6" causality="output"/>
    <Int16 name="i16" valueReference="7" causality="input" start="0"/>
    <Int16 name="o_i16" valueReference="8" causality="output"/>
    <UInt16 name="u16" valueReference="9" causality="input" start="0"/>
    <UInt16 name="o_u16" valueReference="10" causality="output"/>
    <UInt32 name="u32" valueReference="11" causality="input" start="0"/>
    <UInt32 name="o_u32" valueReference="12" causality="output"/>
    <Int64 name="i64" valueReference="13" causality="input" start="0"/>
    <Int64 name="o_i64" valueReference="14" causality="output"/>
    <UInt64 name="u64" valueReference="15" causality="input" start="0"/>
    <UInt64 name="o_u64" valueReference="16" causality="output"/>
    <Binary name="blob" valueReference="17" causality="output"/>
    <Int32 name="resource_byte" valueReference="18" causality="output" variability="constant" start="90" description="the first byte of resources/data.txt"/>
    <Float64 name="sum" valueReference="19" causality="output" description="the sum of all inputs"/>
    <UInt64 name="big" valueReference="20" causality="output" description="2^64 - 1, beyond what a double holds exactly"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2"/>
    <Output valueReference="4"/>
    <Output valueReference="6"/>
    <Output valueReference="8"/>
    <Output valueReference="10"/>
    <Output valueReference="12"/>
    <Output valueReference="14"/>
    <Output valueReference="16"/>
    <Output valueReference="17"/>
    <Output valueReference="18"/>
    <Output valueReference="19"/>
    <Output valueReference="20"/>
  </ModelStructure>
</fmiModelDescription>
