<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Duffing" instantiationToken="{980523bf-c571-791c-bf16-7aae69971441}" description="Forced damped Duffing oscillator x'' + delta x' + alpha x + beta x^3 = F cos(phi), phi' = omega: the bistable reference of continuation sweeps" generationTool="drillcosim fmu_runtime 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Duffing" needsCompletedIntegratorStep="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <CoSimulation modelIdentifier="Duffing" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" hasEventMode="false" providesIntermediateUpdate="false" recommendedIntermediateInputSmoothness="1" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true"/>
  <UnitDefinitions>
    <Unit name="s"><BaseUnit s="1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, solver failures"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logEvents" description="Initialisation and mode changes"/>
    <Category name="logCalls" description="Every FMI function call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="100.0" tolerance="1e-8" stepSize="0.05"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="delta" valueReference="1" description="Damping delta (x'' + delta x' + ...). Default 0.1: a 5 % damping ratio, a wide bistable band" causality="parameter" variability="fixed" start="0.1" min="0.0" max="1000.0"/>
    <Float64 name="alpha" valueReference="2" description="Linear stiffness alpha (natural frequency sqrt(alpha)). Default 1" causality="parameter" variability="fixed" start="1.0" min="-1000.0" max="1000.0"/>
    <Float64 name="beta" valueReference="3" description="Cubic stiffness beta (&gt; 0 hardening). Default 1" causality="parameter" variability="fixed" start="1.0" min="-1000.0" max="1000.0"/>
    <Float64 name="F" valueReference="4" description="Forcing amplitude F. Default 0.5: bistable for omega in about 1.44-2.20 (harmonic balance)" causality="parameter" variability="fixed" start="0.5" min="0.0" max="1000.0"/>
    <Float64 name="omega" valueReference="5" description="Forcing frequency omega (rate of the phase state phi). Default 1.2: one periodic response" causality="input" variability="continuous" start="1.2"/>
    <Float64 name="x" valueReference="6" description="Displacement x" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="v" valueReference="7" description="Velocity dx/dt" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="phi" valueReference="8" description="Forcing phase phi (d phi/dt = omega): a state so that a continuation sweep carries it" causality="output" variability="continuous" initial="exact" start="0.0"/>
    <Float64 name="der(x)" valueReference="9" description="dx/dt" causality="local" variability="continuous" initial="calculated" derivative="6"/>
    <Float64 name="der(v)" valueReference="10" description="Acceleration d2x/dt2" causality="local" variability="continuous" initial="calculated" derivative="7"/>
    <Float64 name="der(phi)" valueReference="11" description="d phi/dt = omega" causality="local" variability="continuous" initial="calculated" derivative="8"/>
    <Float64 name="forcing" valueReference="12" description="Forcing F cos(phi)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="E" valueReference="13" description="Energy v^2/2 + alpha x^2/2 + beta x^4/4" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="der(omega)" valueReference="14" description="Time derivative of omega over the communication step (linear input interpolation; 0 holds the input)" causality="input" variability="continuous" start="0.0" derivative="5"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="6"/>
    <Output valueReference="7"/>
    <Output valueReference="8"/>
    <Output valueReference="12"/>
    <Output valueReference="13"/>
    <ContinuousStateDerivative valueReference="9"/>
    <ContinuousStateDerivative valueReference="10"/>
    <ContinuousStateDerivative valueReference="11"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
  </ModelStructure>
</fmiModelDescription>
